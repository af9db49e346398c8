#pragma once
/// @file
/// Time parameterisation of a joint-space path through IK waypoints.
///
/// The waypoints q_0 .. q_n are joined by a C2 natural cubic spline q(s), s in [0, n] (waypoint
/// i at s = i), so the robot passes through every waypoint without stopping. The timing s(t) is
/// then made time-optimal under the limits with a TOPP-RA style scheme on a grid of the path
/// parameter (Pham & Pham 2018): per grid point, the state x = sdot^2 is bounded by
///   per-joint velocity      |q'_j(s)| sdot <= v_j,
///   contact sliding speed   |dc/ds| sdot <= v_slide   (c = sliding length along the tray),
///   per-joint acceleration  |q'_j(s) sddot + q''_j(s) sdot^2| <= a_j,
/// a backward pass computes the largest states from which the robot can still stop at the end,
/// and a forward pass accelerates as hard as the limits allow (piecewise-constant sddot).
/// On a straight joint-space segment this is exactly the synchronised trapezoidal profile
/// (every joint reaches its cruise at the same time, the limiting joint at its own limit); along
/// a curved path it is the trapezoid's time-optimal generalisation ("trapezoidal integration" in
/// the paper's Section III-C-3). Planning uses limits scaled by TimingOptions::limit_margin;
/// check_trajectory() then verifies every sample against the unscaled limits, and a sample over
/// a velocity or acceleration limit (collocation error between grid points) triggers a re-plan
/// with a tighter margin.

#include <algorithm>
#include <cstddef>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/motion/kinematic_chain.hpp>

namespace wrench_balancing::motion {

/// Joint position, velocity and acceleration limits of one arm (rad, rad/s, rad/s^2).
/// One value per joint in each vector; `uniform(n, ...)` or `from_chain()` make a full set.
struct JointLimits {
  JointVector lower;
  JointVector upper;
  JointVector max_velocity;
  JointVector max_acceleration;

  /// The same limits for each of n joints: [-range, range], velocity and acceleration.
  static JointLimits uniform(int n, double range = kPi, double velocity = kPi,
                             double acceleration = kPi) {
    return {JointVector::Constant(n, -range), JointVector::Constant(n, range),
            JointVector::Constant(n, velocity), JointVector::Constant(n, acceleration)};
  }

  /// The chain's position and velocity limits; acceleration = max_velocity / time_to_full_speed
  /// (the YuMi publishes no acceleration limits: the controller's configuration sets them).
  static JointLimits from_chain(const ArmChain& chain, double time_to_full_speed = 0.5);

  /// Throws std::invalid_argument naming the bad field (including vectors of different sizes).
  void validate() const;
};

/// Options of time_parameterize().
struct TimingOptions {
  /// Largest speed of the finger pads along the tray [m/s]. 5 cm/s keeps the slide quasi-static
  /// (the tray's inertial and the pads' rate-dependent friction forces stay far below the
  /// holding arm's grip), lets a 0.2 m slide take about 4 s (a balancing run stays under 10 s,
  /// docs/performance.md), and keeps the camera's tray tracking in step.
  double max_sliding_speed = 0.05;
  /// Lever of the pads' rub when the approach angle turns [m] (sliding length += r |dtheta|).
  double pad_radius = 0.01;
  /// Fraction of the velocity/acceleration limits used when planning (the rest absorbs the
  /// collocation error between grid points; check_trajectory() verifies the full limits).
  double limit_margin = 0.95;
  int grid_per_segment = 4;     ///< path-parameter grid points per waypoint interval
  double check_period = 0.004;  ///< verification sampling period [s] (EGM's 4 ms)
  /// When a sample exceeds a velocity or acceleration limit (collocation error between grid
  /// points), re-plan with the margin scaled by 0.99 / (worst ratio), at most this many times.
  int max_refinements = 4;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// One sample of a joint trajectory.
struct JointState {
  double t = 0.0;              ///< time from the trajectory's start [s]
  JointVector q;               ///< [rad], one per joint
  JointVector qd;              ///< [rad/s]
  JointVector qdd;             ///< [rad/s^2]
  double sliding_speed = 0.0;  ///< speed of the contact along the tray [m/s]
};

/// A timed joint path: spline q(s) through the waypoints and the timing s(t). Starts and ends
/// at rest. Sample with sample(t) (allocation-free) or sample_uniform(period).
class JointTrajectory {
 public:
  JointTrajectory() = default;

  /// Total duration [s].
  double duration() const noexcept { return t_.empty() ? 0.0 : t_.back(); }
  /// The waypoints the trajectory passes through [rad].
  const std::vector<JointVector>& waypoints() const noexcept { return y_; }
  bool empty() const noexcept { return y_.empty(); }

  /// Time at which waypoint i is passed [s].
  double waypoint_time(std::size_t i) const noexcept {
    if (t_.empty()) return 0.0;
    const std::size_t k = std::min(i * static_cast<std::size_t>(m_), t_.size() - 1);
    return t_[k];
  }

  /// State at time t [s], clamped to [0, duration()].
  JointState sample(double t) const noexcept;

  /// Samples every `period` seconds from 0, plus the final instant.
  std::vector<JointState> sample_uniform(double period) const;

 private:
  friend struct TrajectoryBuilder;  // the TOPP-RA passes (src/motion/trajectory.cpp)

  // Spline value q(s) and its derivatives q'(s), q''(s) (knots at integers, natural ends).
  JointVector eval(double s, JointVector& d1, JointVector& d2) const noexcept;

  // |dc/ds|: sliding length per unit path parameter on the interval containing s.
  double slide_rate(double s) const noexcept;

  std::vector<JointVector> y_;  // waypoints
  std::vector<JointVector> M_;  // spline second derivatives at the knots
  std::vector<double> L_;       // sliding length of each waypoint interval [m]
  int m_ = 1;                   // grid points per interval
  std::vector<double> t_;       // time at each grid point [s]
  std::vector<double> x_;       // sdot^2 at each grid point
  std::vector<double> u_;       // sddot on each grid interval
};

/// Outcome of check_trajectory(): the worst sample against each limit (ratios <= 1 are within).
struct TrajectoryCheck {
  Status status = Status::kOk;  ///< kOk or kLimitViolation
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(status); }
  std::size_t samples = 0;              ///< samples checked
  double max_velocity_ratio = 0.0;      ///< max over samples and joints of |qd_j| / v_j
  double max_acceleration_ratio = 0.0;  ///< max of |qdd_j| / a_j
  double max_sliding_ratio = 0.0;       ///< max of sliding speed / max_sliding_speed
  double min_position_margin = 0.0;     ///< smallest distance to a position limit [rad] (< 0: out)
  JointVector peak_velocity;            ///< per joint max |qd| [rad/s]
  double first_violation_time = -1.0;   ///< [s], -1 when none
};

/// Samples the trajectory every `period` seconds (and at its end) and checks every sample against
/// the position, velocity and acceleration limits and the sliding speed. Boundary samples at the
/// grid switches are included because sample() is exact there.
TrajectoryCheck check_trajectory(const JointTrajectory& trajectory, const JointLimits& limits,
                                 double max_sliding_speed, double period = 0.004);

/// Result of time_parameterize(). trajectory is meaningful only when status == kOk.
struct TimingResult {
  Status status = Status::kInvalidInput;  ///< kOk, kLimitViolation (a sample), kInfeasible
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(status); }
  JointTrajectory trajectory;
  TrajectoryCheck check;      ///< every-sample verification against the full limits
  double limit_margin = 0.0;  ///< the margin finally planned with
  int refinements = 0;        ///< re-plans with a tighter margin after a failed check
};

/// Times a joint path. sliding_lengths[i] is the contact's sliding length between waypoints i
/// and i + 1 [m] (empty: no sliding-speed limit, e.g. a free-space move).
/// Throws std::invalid_argument for bad sizes, non-finite waypoints or bad options.
TimingResult time_parameterize(const std::vector<JointVector>& waypoints,
                               const std::vector<double>& sliding_lengths,
                               const JointLimits& limits, const TimingOptions& options = {});

}  // namespace wrench_balancing::motion
