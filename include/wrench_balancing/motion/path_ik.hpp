#pragma once
/// @file
/// IK along a sequence of TCP poses: every solution is warm-started from the previous one,
/// checked for a joint jump (a jump triggers restarts near the previous solution; if none is
/// close enough the path fails with a clear reason) and verified by forward kinematics.

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

#include <wrench_balancing/motion/ik.hpp>

namespace wrench_balancing::motion {

/// Why a path IK failed.
enum class PathIkFailure {
  kNone,          ///< solved
  kUnreachable,   ///< no IK solution for a pose within the budget
  kJump,          ///< every solution found jumps more than max_joint_jump from the previous one
  kVerification,  ///< a solution failed the FK / joint-limit check (should never happen)
};

/// Stable lower-case name of a PathIkFailure.
constexpr std::string_view to_string(PathIkFailure f) noexcept {
  switch (f) {
    case PathIkFailure::kNone:
      return "none";
    case PathIkFailure::kUnreachable:
      return "unreachable";
    case PathIkFailure::kJump:
      return "jump";
    case PathIkFailure::kVerification:
      return "verification";
  }
  return "unknown";
}

/// Options of solve_path_ik.
struct PathIkOptions {
  double max_joint_jump = 0.2;  ///< largest allowed |q_k - q_{k-1}| of any joint [rad]
  int jump_retries = 20;        ///< restarts near the previous solution after a jump
  double retry_radius = 0.5;    ///< random seed perturbation for those restarts [rad]
  std::uint32_t seed = 7;       ///< random seed of the retries
  void validate() const {
    if (!(max_joint_jump > 0.0) || !std::isfinite(max_joint_jump)) {
      throw_invalid_argument("PathIkOptions", "max_joint_jump", max_joint_jump,
                             "must be positive and finite");
    }
    if (jump_retries < 0) {
      throw_invalid_argument("PathIkOptions", "jump_retries", jump_retries, "must be >= 0");
    }
    if (!(retry_radius > 0.0) || !std::isfinite(retry_radius)) {
      throw_invalid_argument("PathIkOptions", "retry_radius", retry_radius,
                             "must be positive and finite");
    }
  }
};

/// Counters of a path IK run.
struct PathIkStats {
  int solves = 0;                   ///< IK calls
  int iterations = 0;               ///< Newton iterations over all calls
  int jump_retries = 0;             ///< restarts triggered by a jump
  double max_jump = 0.0;            ///< largest consecutive joint change in the result [rad]
  double max_position_error = 0.0;  ///< FK-verified [m]
  double max_rotation_error = 0.0;  ///< FK-verified [rad]
};

/// Joint solutions of a pose sequence. q is meaningful only when status == kOk.
struct PathIkResult {
  Status status = Status::kNoSolution;
  PathIkFailure failure = PathIkFailure::kNone;
  std::size_t failed_index = 0;  ///< the pose that failed (when status != kOk)
  std::vector<JointVector> q;    ///< one joint vector per pose [rad]
  PathIkStats stats;
};

/// Largest absolute joint difference max_i |a_i - b_i| [rad].
inline double max_joint_difference(const JointVector& a, const JointVector& b) noexcept {
  return (a - b).cwiseAbs().maxCoeff();
}

/// Solves IK for every pose in order; the first is seeded by q_start and must lie within
/// max_joint_jump of it only if `first_near_start` (the arm already holds the first pose).
inline PathIkResult solve_path_ik(const IkSolver& solver, const std::vector<RigidTransform>& poses,
                                  const JointVector& q_start, const PathIkOptions& options = {},
                                  bool first_near_start = false) {
  options.validate();
  PathIkResult result;
  if (poses.empty()) throw_invalid_argument("solve_path_ik", "poses", "empty", "is required");
  if (!q_start.allFinite()) {
    throw_invalid_argument("solve_path_ik", "q_start", "non-finite", "must be finite");
  }
  result.q.reserve(poses.size());
  const double tol = solver.options().tolerance;
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> u(-options.retry_radius, options.retry_radius);
  JointVector q_prev = q_start;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const bool check_jump = k > 0 || first_near_start;
    IkResult r = solver.solve(poses[k], q_prev);
    ++result.stats.solves;
    result.stats.iterations += r.iterations;
    bool jumped = r.status == Status::kOk && check_jump &&
                  max_joint_difference(r.q, q_prev) > options.max_joint_jump;
    if (r.status != Status::kOk && !check_jump) {
      result.status = r.status;
      result.failure = PathIkFailure::kUnreachable;
      result.failed_index = k;
      return result;
    }
    if (check_jump && (jumped || r.status != Status::kOk)) {
      // Restart from seeds scattered around the previous solution; keep the closest solution.
      IkResult best = r;
      double best_jump = r.status == Status::kOk ? max_joint_difference(r.q, q_prev)
                                                 : std::numeric_limits<double>::infinity();
      for (int t = 0; t < options.jump_retries && best_jump > options.max_joint_jump; ++t) {
        JointVector seed = q_prev;
        for (int i = 0; i < kYumiJoints; ++i) seed[i] += u(rng);
        const IkResult rr = solver.solve(poses[k], solver.chain().clamp(seed), q_prev);
        ++result.stats.solves;
        ++result.stats.jump_retries;
        result.stats.iterations += rr.iterations;
        if (rr.status != Status::kOk) continue;
        const double jump = max_joint_difference(rr.q, q_prev);
        if (jump < best_jump) {
          best_jump = jump;
          best = rr;
        }
      }
      if (best.status != Status::kOk) {
        result.status = best.status;
        result.failure = PathIkFailure::kUnreachable;
        result.failed_index = k;
        return result;
      }
      if (best_jump > options.max_joint_jump) {
        result.status = Status::kInfeasible;
        result.failure = PathIkFailure::kJump;
        result.failed_index = k;
        result.stats.max_jump = std::max(result.stats.max_jump, best_jump);
        return result;
      }
      r = best;
    }
    // Independent check: FK of the solution and the joint limits.
    const Vector6 e = pose_error(poses[k], solver.chain().tip_pose(r.q));
    const double e_p = e.head<3>().norm();
    const double e_r = e.tail<3>().norm();
    if (!(e_p <= tol) || !(e_r <= tol) || !solver.chain().within_limits(r.q)) {
      result.status = Status::kInternalError;
      result.failure = PathIkFailure::kVerification;
      result.failed_index = k;
      return result;
    }
    result.stats.max_position_error = std::max(result.stats.max_position_error, e_p);
    result.stats.max_rotation_error = std::max(result.stats.max_rotation_error, e_r);
    if (k > 0) {
      result.stats.max_jump = std::max(result.stats.max_jump, max_joint_difference(r.q, q_prev));
    }
    result.q.push_back(r.q);
    q_prev = r.q;
  }
  result.status = Status::kOk;
  return result;
}

}  // namespace wrench_balancing::motion
