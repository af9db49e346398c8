#pragma once
/// @file
/// The cost of Problem 1, eq. (10), and the wrench form of eq. (8), with analytic gradients.
/// Grasp points p1, p2 lie in the tray plane (z = 0 of the tray frame T) [m]; p_com may carry a
/// z component (it then adds a constant to ||r_a||^2). Header-only, noexcept, no allocation.
///
/// Useful identities (from eq. 1, 3, 5): r'_1 + r'_2 = 1, so r'_1 - r'_2 = 2 r'_1 - 1, and
/// r_a = r1 - r'_1 p_r is the component of r1 orthogonal to the grasp line, hence
/// ||r_a||^2 = ||r1||^2 - (r1 . p_r)^2 / ||p_r||^2.

#include <algorithm>
#include <cmath>
#include <string_view>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::optimization {

/// Which distance cost c(p_r) Problem 1 uses (eq. 11).
enum class DistancePenalty {
  /// Default, C^1: c = (d_min - ||p_r||)^2 when ||p_r|| < d_min, else 0 (our reading of eq. 11).
  kSmooth,
  /// eq. (11) as printed: c = ||p_r - d_min 1||^2 (1 in R^3) when ||p_r||^2 <= d_min, else 0.
  /// Compares m^2 with m and jumps at ||p_r||^2 = d_min; kept for reproduction only.
  kPaper,
};

/// Which balancing term Problem 1 minimises.
enum class CostForm {
  /// eq. (10): alpha (r'_1 - r'_2)^2 + beta ||r_a||^2 + gamma c(p_r)  (alpha [-], beta [1/m^2]).
  kGeometric,
  /// eq. (8) + gamma c(p_r): alpha ||f_e||^2 + beta ||tau_e||^2 with f_e, tau_e of eq. (9)
  /// (alpha [1/N^2], beta [1/(N m)^2]); needs a non-zero f_com.
  kWrench,
};

constexpr std::string_view to_string(DistancePenalty p) noexcept {
  return p == DistancePenalty::kSmooth ? "smooth" : "paper";
}
constexpr std::string_view to_string(CostForm f) noexcept {
  return f == CostForm::kGeometric ? "geometric" : "wrench";
}

/// Weights of Problem 1. Defaults: the paper's experiments (gamma = 1000, d_min = 0.15 m) with
/// both balancing terms on (alpha = 10 of the force experiments, beta = 100 of the torque ones).
struct BalancingWeights {
  double alpha = 10.0;    ///< weight of the force term (r'_1 - r'_2)^2 or ||f_e||^2
  double beta = 100.0;    ///< weight of the torque term ||r_a||^2 or ||tau_e||^2
  double gamma = 1000.0;  ///< weight of the distance cost c(p_r), eq. (11)
  double d_min = 0.15;    ///< grasps closer than this are penalised [m]
  DistancePenalty penalty = DistancePenalty::kSmooth;
  CostForm form = CostForm::kGeometric;

  /// Throws std::invalid_argument naming the bad field: negative or non-finite weights,
  /// alpha = beta = 0 (nothing to balance), negative or non-finite d_min.
  void validate(const std::string& where = "BalancingWeights") const {
    auto non_negative = [&where](const char* field, double v) {
      if (!(v >= 0.0) || !std::isfinite(v)) {
        throw_invalid_argument(where, field, v, "must be non-negative and finite");
      }
    };
    non_negative("alpha", alpha);
    non_negative("beta", beta);
    non_negative("gamma", gamma);
    non_negative("d_min", d_min);
    if (alpha == 0.0 && beta == 0.0) {
      throw_invalid_argument(
          where, "alpha + beta", 0.0,
          "at least one of alpha and beta must be positive (nothing to balance)");
    }
  }
};

/// The weights Problem 1 is solved with when a torque tie-break is asked for. With beta = 0
/// (force balancing only) Problem 1 has a whole family of optimal grasps (any pair with the COM
/// halfway along the grasp line); a tie-break > 0 picks the one with a low torque by solving with
/// beta = tie_break * alpha instead. 0 solves the paper's problem exactly. Beyond the paper; the
/// paper notes that its successful force-balancing runs were those that also lowered the torque.
inline BalancingWeights with_torque_tie_break(BalancingWeights w, double tie_break) {
  if (w.beta == 0.0 && tie_break > 0.0) w.beta = tie_break * w.alpha;
  return w;
}

/// The mirror case. With alpha = 0 (torque balancing only) every grasp pair whose line passes
/// through the COM is optimal, and which one SLSQP returns depends on sub-millimetre changes of
/// the estimate: some of those pairs put most of the load on one arm (the planner then refuses
/// them). A tie-break > 0 solves with alpha = tie_break * beta, which picks the evenest split
/// among them. Mind the units: eq. (10) weighs ||f_e||^2 [N^2] against ||r_a||^2 [m^2], so a
/// tie-break of 1e-5 already decides. 0 solves the paper's problem exactly. Beyond the paper.
inline BalancingWeights with_force_tie_break(BalancingWeights w, double tie_break) {
  if (w.alpha == 0.0 && tie_break > 0.0) w.alpha = tie_break * w.beta;
  return w;
}

/// Both tie-breaks (at most one applies: each needs its own weight to be 0).
inline BalancingWeights with_tie_breaks(BalancingWeights w, double torque_tie_break,
                                        double force_tie_break) {
  return with_force_tie_break(with_torque_tie_break(w, torque_tie_break), force_tie_break);
}

/// The three terms of the cost at one configuration (already weighted).
struct BalancingCostTerms {
  double force = 0.0;     ///< alpha (r'_1 - r'_2)^2, or alpha ||f_e||^2 in the wrench form
  double torque = 0.0;    ///< beta ||r_a||^2, or beta ||tau_e||^2 in the wrench form
  double distance = 0.0;  ///< gamma c(p_r), eq. (11)
  double total() const noexcept { return force + torque + distance; }
};

/// The objective of Problem 1 for a fixed load (p_com, f_com in T).
class BalancingCost {
 public:
  /// Squared grasp distance below which eq. (3) is treated as degenerate and ||p_r||^2 is floored
  /// (keeps the cost finite when both grasps meet; the distance cost pushes them apart) [m^2].
  static constexpr double kMinSquaredDistance = 1e-12;

  /// @param p_com load COM projected on the tray surface, in T [m]
  /// @param f_com force the load exerts at p_com, in T [N] (used by the wrench form only)
  BalancingCost(const Vector3& p_com, const Vector3& f_com, const BalancingWeights& weights)
      : p_com_(p_com), f_com_(f_com), weights_(weights) {
    if (!p_com.allFinite()) {
      throw_invalid_argument("BalancingCost", "p_com",
                             "[" + std::to_string(p_com.x()) + ", " + std::to_string(p_com.y()) +
                                 ", " + std::to_string(p_com.z()) + "]",
                             "must be finite");
    }
    if (!f_com.allFinite()) {
      throw_invalid_argument("BalancingCost", "f_com", "NaN/Inf", "must be finite");
    }
    weights.validate();
    if (weights.form == CostForm::kWrench) {
      if (!(f_com.squaredNorm() > 0.0)) {
        throw_invalid_argument("BalancingCost", "f_com", 0.0,
                               "the wrench form of eq. (8) needs a non-zero load force");
      }
      wrench_form_ = true;
      alpha_eff_ = weights.alpha * f_com.squaredNorm();  // ||f_e||^2 = (r'_1 - r'_2)^2 ||f_com||^2
      metric_ = f_com.squaredNorm() * Matrix3::Identity() - f_com * f_com.transpose();
    } else {
      alpha_eff_ = weights.alpha;
      metric_.setIdentity();
    }
  }

  const BalancingWeights& weights() const noexcept { return weights_; }
  const Vector3& p_com() const noexcept { return p_com_; }
  const Vector3& f_com() const noexcept { return f_com_; }

  /// Cost at (p1, p2) [tray plane, m]; fills the gradients d cost / d p_i when not null.
  double operator()(const Vector2& p1, const Vector2& p2, Vector2* grad1 = nullptr,
                    Vector2* grad2 = nullptr) const noexcept {
    return evaluate(p1, p2, grad1, grad2).total();
  }

  /// The weighted terms at (p1, p2); fills the gradients of their sum when not null.
  BalancingCostTerms evaluate(const Vector2& p1, const Vector2& p2, Vector2* grad1 = nullptr,
                              Vector2* grad2 = nullptr) const noexcept {
    const Vector3 P1(p1.x(), p1.y(), 0.0), P2(p2.x(), p2.y(), 0.0);
    const Vector3 d = P2 - P1;  // p_r
    const double s_raw = d.squaredNorm();
    const double s = std::max(s_raw, kMinSquaredDistance);
    const Vector3 u = p_com_ - P1;   // r1, eq. (1)
    const double t = u.dot(d) / s;   // r'_1, eq. (3)
    const double e = 2.0 * t - 1.0;  // r'_1 - r'_2 (r'_2 = 1 - r'_1)
    const Vector3 r_a = u - t * d;   // eq. (5)
    // ||tau_e||^2 = r_a^T M r_a with M = ||f||^2 I - f f^T (tau_e = r_a x f_com); M = I in eq. 10
    const Vector3 m = wrench_form_ ? Vector3(metric_ * r_a) : r_a;
    BalancingCostTerms terms;
    terms.force = alpha_eff_ * e * e;
    terms.torque = weights_.beta * r_a.dot(m);
    Vector3 dc_dd = Vector3::Zero();  // d c / d p_r
    terms.distance = weights_.gamma * distance_cost(d, s_raw, grad1 != nullptr ? &dc_dd : nullptr);
    if (grad1 != nullptr && grad2 != nullptr) {
      const Vector3 dt1 = (2.0 * t * d - d - u) / s;  // d r'_1 / d p1
      const Vector3 dt2 = (u - 2.0 * t * d) / s;      // d r'_1 / d p2
      const double dm = d.dot(m);
      const Vector3 g1 = 4.0 * alpha_eff_ * e * dt1 +
                         2.0 * weights_.beta * (-(1.0 - t) * m - dm * dt1) - weights_.gamma * dc_dd;
      const Vector3 g2 = 4.0 * alpha_eff_ * e * dt2 + 2.0 * weights_.beta * (-t * m - dm * dt2) +
                         weights_.gamma * dc_dd;
      *grad1 = g1.head<2>();
      *grad2 = g2.head<2>();
    }
    return terms;
  }

  /// c(p_r) of eq. (11) in the chosen reading (unweighted); fills d c / d p_r when not null.
  double distance_cost(const Vector3& p_r, double p_r_squared, Vector3* grad) const noexcept {
    const double d_min = weights_.d_min;
    if (weights_.penalty == DistancePenalty::kPaper) {
      if (p_r_squared > d_min) return 0.0;  // eq. (11): compares ||p_r||^2 with d_min
      const Vector3 v = p_r - d_min * Vector3::Ones();
      if (grad != nullptr) *grad = 2.0 * v;
      return v.squaredNorm();
    }
    const double n = std::sqrt(p_r_squared);
    if (n >= d_min) return 0.0;
    const double gap = d_min - n;
    if (grad != nullptr && n > 0.0) *grad = -2.0 * gap * p_r / n;
    return gap * gap;
  }

 private:
  Vector3 p_com_;
  Vector3 f_com_;
  BalancingWeights weights_;
  double alpha_eff_ = 0.0;
  bool wrench_form_ = false;
  Matrix3 metric_ = Matrix3::Identity();
};

}  // namespace wrench_balancing::optimization
