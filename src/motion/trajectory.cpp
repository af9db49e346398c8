#include <wrench_balancing/motion/trajectory.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::motion {

JointLimits JointLimits::from_chain(const ArmChain& chain, double time_to_full_speed) {
  if (!(time_to_full_speed > 0.0) || !std::isfinite(time_to_full_speed)) {
    throw_invalid_argument("JointLimits::from_chain", "time_to_full_speed", time_to_full_speed,
                           "must be positive and finite");
  }
  JointLimits l;
  l.lower = chain.lower_limits();
  l.upper = chain.upper_limits();
  l.max_velocity = chain.max_velocities();
  l.max_acceleration = chain.max_velocities() / time_to_full_speed;
  return l;
}

void JointLimits::validate() const {
  const Eigen::Index n = lower.size();
  if (n < 1 || upper.size() != n || max_velocity.size() != n || max_acceleration.size() != n) {
    throw_invalid_argument("JointLimits", "size", n,
                           "lower, upper, max_velocity and max_acceleration need one value per "
                           "joint (at least one), all the same size");
  }
  for (int i = 0; i < n; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    if (!(lower[i] < upper[i]) || !std::isfinite(lower[i]) || !std::isfinite(upper[i])) {
      throw_invalid_argument("JointLimits", "lower" + idx, lower[i],
                             "must be finite and below upper");
    }
    if (!(max_velocity[i] > 0.0) || !std::isfinite(max_velocity[i])) {
      throw_invalid_argument("JointLimits", "max_velocity" + idx, max_velocity[i],
                             "must be positive and finite");
    }
    if (!(max_acceleration[i] > 0.0) || !std::isfinite(max_acceleration[i])) {
      throw_invalid_argument("JointLimits", "max_acceleration" + idx, max_acceleration[i],
                             "must be positive and finite");
    }
  }
}

void TimingOptions::validate() const {
  if (!(check_period > 0.0) || !std::isfinite(check_period)) {
    throw_invalid_argument("TimingOptions", "check_period", check_period,
                           "must be positive and finite");
  }
  if (max_refinements < 0) {
    throw_invalid_argument("TimingOptions", "max_refinements", max_refinements, "must be >= 0");
  }
  if (!(max_sliding_speed > 0.0) || !std::isfinite(max_sliding_speed)) {
    throw_invalid_argument("TimingOptions", "max_sliding_speed", max_sliding_speed,
                           "must be positive and finite");
  }
  if (!(pad_radius >= 0.0) || !std::isfinite(pad_radius)) {
    throw_invalid_argument("TimingOptions", "pad_radius", pad_radius,
                           "must be non-negative and finite");
  }
  if (!(limit_margin > 0.0) || !(limit_margin <= 1.0)) {
    throw_invalid_argument("TimingOptions", "limit_margin", limit_margin, "must be in (0, 1]");
  }
  if (grid_per_segment < 1 || grid_per_segment > 1000) {
    throw_invalid_argument("TimingOptions", "grid_per_segment", grid_per_segment,
                           "must be in [1, 1000]");
  }
}

JointState JointTrajectory::sample(double t) const noexcept {
  JointState st;
  if (y_.empty()) return st;
  st.t = t;
  if (t_.size() < 2) {
    st.q = y_.front();
    st.qd = st.qdd = JointVector::Zero(st.q.size());
    return st;
  }
  t = std::clamp(t, 0.0, t_.back());
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - t_.begin()) - 1));
  if (k >= t_.size() - 1) k = t_.size() - 2;
  const double tau = t - t_[k];
  const double delta = 1.0 / m_;
  const double sd0 = std::sqrt(std::max(x_[k], 0.0));
  double s = static_cast<double>(k) * delta + sd0 * tau + 0.5 * u_[k] * tau * tau;
  s = std::clamp(s, static_cast<double>(k) * delta, static_cast<double>(k + 1) * delta);
  const double sd = std::max(0.0, sd0 + u_[k] * tau);
  JointVector d1;
  JointVector d2;
  st.q = eval(s, d1, d2);
  st.qd = d1 * sd;
  st.qdd = d2 * sd * sd + d1 * u_[k];
  st.sliding_speed = slide_rate(s) * sd;
  return st;
}

std::vector<JointState> JointTrajectory::sample_uniform(double period) const {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw_invalid_argument("JointTrajectory::sample_uniform", "period", period,
                           "must be positive and finite");
  }
  std::vector<JointState> out;
  const double T = duration();
  const auto n = static_cast<std::size_t>(std::floor(T / period));
  out.reserve(n + 2);
  for (std::size_t i = 0; i <= n; ++i) out.push_back(sample(static_cast<double>(i) * period));
  if (out.back().t < T) out.push_back(sample(T));
  return out;
}

JointVector JointTrajectory::eval(double s, JointVector& d1, JointVector& d2) const noexcept {
  const std::size_t n = y_.size() - 1;
  if (n == 0) {
    d1.setZero(y_[0].size());
    d2.setZero(y_[0].size());
    return y_[0];
  }
  const double sc = std::clamp(s, 0.0, static_cast<double>(n));
  std::size_t i = static_cast<std::size_t>(std::floor(sc));
  if (i >= n) i = n - 1;
  const double a = sc - static_cast<double>(i);
  const double b = 1.0 - a;
  const JointVector& y0 = y_[i];
  const JointVector& y1 = y_[i + 1];
  const JointVector& M0 = M_[i];
  const JointVector& M1 = M_[i + 1];
  d1 = y1 - y0 + ((3.0 * a * a - 1.0) * M1 - (3.0 * b * b - 1.0) * M0) / 6.0;
  d2 = b * M0 + a * M1;
  return b * y0 + a * y1 + ((b * b * b - b) * M0 + (a * a * a - a) * M1) / 6.0;
}

double JointTrajectory::slide_rate(double s) const noexcept {
  if (L_.empty()) return 0.0;
  const std::size_t n = L_.size();
  std::size_t i = static_cast<std::size_t>(std::floor(std::max(s, 0.0)));
  if (i >= n) i = n - 1;
  return L_[i];
}

/// Builds JointTrajectory objects (the TOPP-RA passes).
struct TrajectoryBuilder {
  struct Bounds {
    double lo;
    double hi;
  };

  // Feasible sddot interval on grid interval [k, k+1] entered at state x: |a u + b x| <= A at
  // both ends (at the far end the state is x + 2 delta u), and x + 2 delta u >= 0.
  static Bounds accel_bounds(const JointVector& a0, const JointVector& b0, const JointVector& a1,
                             const JointVector& b1, const JointVector& A, double x,
                             double delta) noexcept {
    Bounds r{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const auto add = [&r](double coeff, double offset, double limit) {
      // limit >= |coeff u + offset|
      if (std::abs(coeff) > 1e-12) {
        double l = (-limit - offset) / coeff;
        double h = (limit - offset) / coeff;
        if (l > h) std::swap(l, h);
        r.lo = std::max(r.lo, l);
        r.hi = std::min(r.hi, h);
      } else if (std::abs(offset) > limit) {
        r.lo = 1.0;
        r.hi = -1.0;
      }
    };
    for (int j = 0; j < A.size(); ++j) {
      add(a0[j], b0[j] * x, A[j]);
      add(a1[j] + 2.0 * delta * b1[j], b1[j] * x, A[j]);
    }
    r.lo = std::max(r.lo, -x / (2.0 * delta));
    return r;
  }

  // The largest state x in [0, x_max] at which accel_bounds(a0, b0, a1, b1, A, x, delta) is
  // not empty and, when `next` is given, its lo also reaches no higher than *next at the far end
  // (x + 2 delta lo <= *next: the backward pass). Each bound on u is a line p + q x: lower lines
  // (u >= p + q x) and upper lines (u <= p + q x). Their max is convex and their min concave in
  // x, so the states that leave u an interval form [0, x*], and x* is where the highest lower
  // line meets the lowest upper one (where bisection took 60 halvings of the same test).
  static double largest_state(const JointVector& a0, const JointVector& b0, const JointVector& a1,
                              const JointVector& b1, const JointVector& A, double delta,
                              double x_max, const double* next = nullptr) noexcept {
    struct Line {
      double p, q;
    };
    std::array<Line, 2 * kMaxArmJoints + 1> lower{}, upper{};
    std::size_t n_lower = 0, n_upper = 0;
    double x_cap = x_max;
    const auto add = [&](double coeff, double slope, double limit) {
      // limit >= |coeff u + slope x|, as accel_bounds' add
      if (std::abs(coeff) > 1e-12) {
        const double q = -slope / coeff;
        const double p = limit / std::abs(coeff);
        lower[n_lower++] = {-p, q};
        upper[n_upper++] = {p, q};
      } else if (slope != 0.0) {
        x_cap = std::min(x_cap, limit / std::abs(slope));
      }
    };
    for (int j = 0; j < A.size(); ++j) {
      add(a0[j], b0[j], A[j]);
      add(a1[j] + 2.0 * delta * b1[j], b1[j], A[j]);
    }
    lower[n_lower++] = {0.0, -1.0 / (2.0 * delta)};  // x + 2 delta u >= 0
    if (next != nullptr) {
      upper[n_upper++] = {(*next * (1.0 + 1e-12) + 1e-15) / (2.0 * delta), -1.0 / (2.0 * delta)};
    }
    // Newton's method on the concave gap g(x) = min upper - max lower from x_cap down: the two
    // lines active at x bound g from above, so their crossing lies in [x*, x); each step moves
    // to another piece of g, so a few steps end it.
    double x = x_cap;
    for (std::size_t step = 0; step <= n_lower + n_upper; ++step) {
      const Line* l = &lower[0];
      const Line* h = &upper[0];
      for (std::size_t i = 1; i < n_lower; ++i) {
        if (lower[i].p + lower[i].q * x > l->p + l->q * x) l = &lower[i];
      }
      for (std::size_t j = 1; j < n_upper; ++j) {
        if (upper[j].p + upper[j].q * x < h->p + h->q * x) h = &upper[j];
      }
      if (h->p + h->q * x >= l->p + l->q * x) return x;
      // Not closing towards smaller x: empty at every state in [0, x].
      if (!(l->q > h->q)) return 0.0;
      const double crossing = (h->p - l->p) / (l->q - h->q);
      if (!(crossing > 0.0)) return 0.0;
      if (!(crossing < x)) return crossing;  // rounding: the crossing itself
      x = crossing;
    }
    return x;
  }

  static JointTrajectory build(const std::vector<JointVector>& q,
                               const std::vector<double>& sliding_lengths, const JointLimits& lim,
                               const TimingOptions& opt, Status& status) {
    JointTrajectory tr;
    tr.y_ = q;
    const std::size_t n = q.size() - 1;
    tr.L_ = sliding_lengths;
    tr.m_ = opt.grid_per_segment;
    const Eigen::Index joints = q.front().size();
    tr.M_.assign(q.size(), JointVector::Zero(joints));
    if (n == 0) {
      tr.t_ = {0.0};
      tr.x_ = {0.0};
      tr.u_ = {0.0};
      status = Status::kOk;
      return tr;
    }
    // Natural cubic spline, unit knot spacing: M_{i-1} + 4 M_i + M_{i+1} = 6 (second difference).
    if (n >= 2) {
      std::vector<double> c(n, 0.0);
      std::vector<JointVector> d(n, JointVector::Zero(joints));
      for (std::size_t i = 1; i < n; ++i) {
        const JointVector rhs = 6.0 * (q[i + 1] - 2.0 * q[i] + q[i - 1]);
        const double denom = 4.0 - (i > 1 ? c[i - 1] : 0.0);
        c[i] = 1.0 / denom;
        d[i] = (rhs - (i > 1 ? d[i - 1] : JointVector::Zero(joints))) / denom;
      }
      tr.M_[n - 1] = d[n - 1];
      for (std::size_t i = n - 1; i-- > 1;) tr.M_[i] = d[i] - c[i] * tr.M_[i + 1];
    }
    const std::size_t K = n * static_cast<std::size_t>(tr.m_);
    const double delta = 1.0 / tr.m_;
    const JointVector V = lim.max_velocity * opt.limit_margin;
    const JointVector A = lim.max_acceleration * opt.limit_margin;
    const double big = 1e12;
    std::vector<JointVector> a(K + 1);
    std::vector<JointVector> b(K + 1);
    std::vector<double> mvc(K + 1);
    for (std::size_t k = 0; k <= K; ++k) tr.eval(static_cast<double>(k) * delta, a[k], b[k]);
    for (std::size_t k = 0; k <= K; ++k) {
      const double s = static_cast<double>(k) * delta;
      double x_max = big;
      for (int j = 0; j < V.size(); ++j) {
        const double aj = std::abs(a[k][j]);
        if (aj > 1e-12) x_max = std::min(x_max, (V[j] / aj) * (V[j] / aj));
      }
      // Sliding speed: the largest rate of the intervals meeting at s (both at a knot).
      double L = tr.slide_rate(s);
      if (k % static_cast<std::size_t>(tr.m_) == 0 && k > 0) {
        L = std::max(L, tr.slide_rate(s - 0.5));
      }
      if (L > 1e-15)
        x_max = std::min(x_max, (opt.max_sliding_speed / L) * (opt.max_sliding_speed / L));
      // Acceleration-feasible states form an interval [0, x*].
      const std::size_t k1 = std::min(k + 1, K);
      mvc[k] = largest_state(a[k], b[k], a[k1], b[k1], A, delta, x_max);
    }
    // Backward pass: largest controllable state (able to stop at the end).
    std::vector<double> xb(K + 1);
    xb[K] = 0.0;
    for (std::size_t k = K; k-- > 0;) {
      xb[k] = largest_state(a[k], b[k], a[k + 1], b[k + 1], A, delta, mvc[k], &xb[k + 1]);
    }
    // Forward pass: as fast as the limits and the controllable set allow.
    tr.x_.assign(K + 1, 0.0);
    tr.u_.assign(K + 1, 0.0);
    tr.t_.assign(K + 1, 0.0);
    for (std::size_t k = 0; k < K; ++k) {
      const double xk = tr.x_[k];
      const Bounds r = accel_bounds(a[k], b[k], a[k + 1], b[k + 1], A, xk, delta);
      double x_next = xk + 2.0 * delta * r.hi;
      x_next = std::clamp(x_next, 0.0, xb[k + 1]);
      tr.u_[k] = (x_next - xk) / (2.0 * delta);
      tr.x_[k + 1] = x_next;
      const double denom = std::sqrt(xk) + std::sqrt(x_next);
      if (!(denom > 0.0)) {
        status = Status::kInfeasible;  // stuck at rest: the limits allow no motion
        return tr;
      }
      tr.t_[k + 1] = tr.t_[k] + 2.0 * delta / denom;
    }
    status = Status::kOk;
    return tr;
  }
};

TrajectoryCheck check_trajectory(const JointTrajectory& trajectory, const JointLimits& limits,
                                 double max_sliding_speed, double period) {
  limits.validate();
  if (!(max_sliding_speed > 0.0)) {
    throw_invalid_argument("check_trajectory", "max_sliding_speed", max_sliding_speed,
                           "must be positive");
  }
  TrajectoryCheck c;
  c.min_position_margin = std::numeric_limits<double>::infinity();
  c.peak_velocity = JointVector::Zero(limits.lower.size());
  const auto samples = trajectory.sample_uniform(period);
  for (const JointState& s : samples) {
    ++c.samples;
    const double vr = (s.qd.cwiseAbs().array() / limits.max_velocity.array()).maxCoeff();
    const double ar = (s.qdd.cwiseAbs().array() / limits.max_acceleration.array()).maxCoeff();
    const double sr = s.sliding_speed / max_sliding_speed;
    const double pm = std::min((s.q - limits.lower).minCoeff(), (limits.upper - s.q).minCoeff());
    c.peak_velocity = c.peak_velocity.cwiseMax(s.qd.cwiseAbs());
    c.max_velocity_ratio = std::max(c.max_velocity_ratio, vr);
    c.max_acceleration_ratio = std::max(c.max_acceleration_ratio, ar);
    c.max_sliding_ratio = std::max(c.max_sliding_ratio, sr);
    c.min_position_margin = std::min(c.min_position_margin, pm);
    const double slack = 1.0 + 1e-9;  // rounding only
    const bool bad = vr > slack || ar > slack || sr > slack || pm < 0.0 || !s.q.allFinite();
    if (bad && c.ok()) {
      c.status = Status::kLimitViolation;
      c.first_violation_time = s.t;
    }
  }
  return c;
}

TimingResult time_parameterize(const std::vector<JointVector>& waypoints,
                               const std::vector<double>& sliding_lengths,
                               const JointLimits& limits, const TimingOptions& options) {
  limits.validate();
  options.validate();
  if (waypoints.empty()) {
    throw_invalid_argument("time_parameterize", "waypoints", "empty", "is required");
  }
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (waypoints[i].size() != limits.lower.size()) {
      throw_invalid_argument("time_parameterize", "waypoints[" + std::to_string(i) + "].size()",
                             waypoints[i].size(),
                             "must be the number of joints of the limits (" +
                                 std::to_string(limits.lower.size()) + ")");
    }
    if (!waypoints[i].allFinite()) {
      throw_invalid_argument("time_parameterize", "waypoints[" + std::to_string(i) + "]",
                             "non-finite", "must be finite");
    }
  }
  if (!sliding_lengths.empty() && sliding_lengths.size() + 1 != waypoints.size()) {
    throw_invalid_argument("time_parameterize", "sliding_lengths.size()", sliding_lengths.size(),
                           "must be waypoints.size() - 1 or 0");
  }
  for (std::size_t i = 0; i < sliding_lengths.size(); ++i) {
    if (!(sliding_lengths[i] >= 0.0) || !std::isfinite(sliding_lengths[i])) {
      throw_invalid_argument("time_parameterize", "sliding_lengths[" + std::to_string(i) + "]",
                             sliding_lengths[i], "must be non-negative and finite");
    }
  }
  TimingResult result;
  TimingOptions o = options;
  for (int attempt = 0;; ++attempt) {
    result.trajectory =
        TrajectoryBuilder::build(waypoints, sliding_lengths, limits, o, result.status);
    result.limit_margin = o.limit_margin;
    result.refinements = attempt;
    if (!result.ok()) return result;
    result.check = check_trajectory(result.trajectory, limits, o.max_sliding_speed, o.check_period);
    if (result.check.ok()) return result;
    const double worst =
        std::max(result.check.max_velocity_ratio, result.check.max_acceleration_ratio);
    const bool retimable = worst > 1.0 && result.check.min_position_margin >= 0.0;
    if (!retimable || attempt >= options.max_refinements) {
      result.status = result.check.status;
      return result;
    }
    o.limit_margin *= 0.99 / worst;
  }
}

}  // namespace wrench_balancing::motion
