#pragma once
/// @file
/// The motion layer's entry point: one gripper's contact path on the tray (from the DMG) ->
/// interpolated contacts -> TCP poses in the robot base -> IK along the path -> a timed joint
/// trajectory checked against every limit (Section III-C-3 of the paper).

#include <string>
#include <vector>

#include <wrench_balancing/motion/contact_poses.hpp>
#include <wrench_balancing/motion/ik.hpp>
#include <wrench_balancing/motion/path_ik.hpp>
#include <wrench_balancing/motion/trajectory.hpp>
#include <wrench_balancing/motion/yumi_model.hpp>

namespace wrench_balancing::motion {

/// Default tray pose X_BT of the paper's cell: T's x axis along the base's +y (the tray's -x
/// side, held by arm 1, is toward the robot's right), T's y along the base's -x (toward the
/// robot), z up; the top surface's centre 0.35 m in front of yumi_body's origin and 0.30 m above
/// it. Chosen by sampling edge grasps with the IK (docs/motion.md, "Default tray pose").
inline RigidTransform default_tray_pose() {
  RigidTransform X_BT = RigidTransform::Identity();
  X_BT.linear().col(0) = Vector3::UnitY();
  X_BT.linear().col(1) = -Vector3::UnitX();
  X_BT.linear().col(2) = Vector3::UnitZ();
  X_BT.translation() = Vector3(0.35, 0.0, 0.30);
  return X_BT;
}

/// Everything plan_sliding_motion() can be tuned with.
struct MotionOptions {
  ContactInterpolation interpolation;  ///< contact path resolution
  IkOptions ik;                        ///< per-pose IK
  PathIkOptions path_ik;               ///< warm start, jump detection
  TimingOptions timing;                ///< sliding speed, limit margin, grid
  double time_to_full_speed = 0.5;     ///< acceleration = v_max / this [s]
  /// q_start "holds" the first contact when its TCP is within these of the first pose.
  double start_position_tolerance = 1e-3;  ///< [m]
  double start_rotation_tolerance = 1e-2;  ///< [rad]
};

/// Result of planning one arm's slide. Data is meaningful only when status == kOk.
struct ArmMotionResult {
  Status status = Status::kInvalidInput;
  std::string message;  ///< what failed, for people
  PathIkFailure ik_failure = PathIkFailure::kNone;
  planning::Arm arm = planning::Arm::kFirst;
  GraspFlip flip = GraspFlip::kUp;                     ///< which way up the gripper pinches
  bool starts_on_path = false;                         ///< q_start already held the first contact
  planning::ContactPath contacts;                      ///< the interpolated contact path
  std::vector<RigidTransform> poses;                   ///< X_BG per contact
  std::vector<JointVector> waypoints;                  ///< IK solution per contact [rad]
  JointTrajectory trajectory;                          ///< timed, starts and ends at rest
  double duration = 0.0;                               ///< [s]
  double sliding_length = 0.0;                         ///< total pad travel along the tray [m]
  JointVector peak_joint_speed = JointVector::Zero();  ///< per joint max |qd| [rad/s]
  PathIkStats ik_stats;
  TrajectoryCheck check;  ///< every-sample limit verification
};

/// Result of solve_grasp_ik().
struct GraspIkResult {
  Status status = Status::kNoSolution;
  JointVector q = JointVector::Zero();
  GraspFlip flip = GraspFlip::kUp;
};

/// IK of one grasp (contact waypoint on the tray at X_BT) trying both flips; returns the
/// solution nearest q_seed (max joint difference).
inline GraspIkResult solve_grasp_ik(const YumiModel& model, planning::Arm arm,
                                    const planning::ContactWaypoint& w, const RigidTransform& X_BT,
                                    double tray_thickness, const JointVector& q_seed,
                                    const IkOptions& options = {}) {
  const IkSolver solver(model.chain(arm), options);
  GraspIkResult best;
  double best_d = std::numeric_limits<double>::infinity();
  for (GraspFlip f : {GraspFlip::kUp, GraspFlip::kDown}) {
    const IkResult r = solver.solve(X_BT * grasp_pose_in_tray(w, tray_thickness, f), q_seed);
    if (r.status != Status::kOk) continue;
    const double d = max_joint_difference(r.q, q_seed);
    if (d < best_d) {
      best_d = d;
      best = {Status::kOk, r.q, f};
    }
  }
  return best;
}

/// Plans one gripper's slide along `path` (tray frame T) for arm 1 (right) or 2 (left).
/// @param X_BT tray pose in the robot base; @param tray_thickness [m];
/// @param q_start the arm's joints now [rad]: when its TCP holds the first contact, the
///        trajectory starts exactly there (and the flip is the one it holds); otherwise it
///        seeds the first IK solve and the trajectory starts at the first contact.
/// Throws std::invalid_argument for an empty path, non-finite inputs or bad options; failures
/// of IK or timing are returned as a status with a message.
inline ArmMotionResult plan_sliding_motion(const YumiModel& model, planning::Arm arm,
                                           const planning::ContactPath& path,
                                           const RigidTransform& X_BT, double tray_thickness,
                                           const JointVector& q_start,
                                           const MotionOptions& options = {}) {
  const char* where = "plan_sliding_motion";
  if (!X_BT.matrix().allFinite())
    throw_invalid_argument(where, "X_BT", "non-finite", "must be finite");
  if (!(tray_thickness > 0.0) || !std::isfinite(tray_thickness)) {
    throw_invalid_argument(where, "tray_thickness", tray_thickness, "must be positive and finite");
  }
  if (!q_start.allFinite())
    throw_invalid_argument(where, "q_start", "non-finite", "must be finite");
  const ArmChain& chain = model.chain(arm);
  const IkSolver solver(chain, options.ik);
  ArmMotionResult out;
  out.arm = arm;
  out.contacts = interpolate_contact_path(path, options.interpolation);

  // Which way up: the flip the arm already holds, else the one whose solution is nearest q_start.
  const RigidTransform X_start = chain.tip_pose(q_start);
  for (GraspFlip f : {GraspFlip::kUp, GraspFlip::kDown}) {
    const Vector6 e =
        pose_error(X_BT * grasp_pose_in_tray(out.contacts.front(), tray_thickness, f), X_start);
    if (e.head<3>().norm() <= options.start_position_tolerance &&
        e.tail<3>().norm() <= options.start_rotation_tolerance) {
      out.flip = f;
      out.starts_on_path = true;
    }
  }
  if (!out.starts_on_path) {
    const GraspIkResult g =
        solve_grasp_ik(model, arm, out.contacts.front(), X_BT, tray_thickness, q_start, options.ik);
    if (g.status != Status::kOk) {
      out.status = g.status;
      out.ik_failure = PathIkFailure::kUnreachable;
      out.message = "no IK solution for the first contact (either way up)";
      return out;
    }
    out.flip = g.flip;
  }
  out.poses = gripper_poses(out.contacts, X_BT, tray_thickness, out.flip);
  const PathIkResult ik =
      solve_path_ik(solver, out.poses, q_start, options.path_ik, out.starts_on_path);
  out.ik_stats = ik.stats;
  out.ik_failure = ik.failure;
  if (ik.status != Status::kOk) {
    out.status = ik.status;
    out.message = "path IK failed at contact " + std::to_string(ik.failed_index) + " of " +
                  std::to_string(out.contacts.size()) + ": " + std::string(to_string(ik.failure));
    return out;
  }
  out.waypoints = ik.q;
  if (out.starts_on_path) out.waypoints.front() = q_start;  // the arm is exactly there

  std::vector<double> lengths(out.contacts.size() - 1);
  for (std::size_t i = 0; i + 1 < out.contacts.size(); ++i) {
    lengths[i] = sliding_length(out.contacts[i], out.contacts[i + 1], options.timing.pad_radius);
    out.sliding_length += lengths[i];
  }
  const JointLimits limits = JointLimits::from_chain(chain, options.time_to_full_speed);
  TimingResult timing = time_parameterize(out.waypoints, lengths, limits, options.timing);
  out.check = timing.check;
  out.peak_joint_speed = timing.check.peak_velocity;
  if (timing.status != Status::kOk) {
    out.status = timing.status;
    out.message = timing.status == Status::kLimitViolation
                      ? "trajectory violates a limit at t = " +
                            std::to_string(timing.check.first_violation_time) + " s"
                      : "time parameterisation found no feasible timing";
    return out;
  }
  out.trajectory = std::move(timing.trajectory);
  out.duration = out.trajectory.duration();
  out.status = Status::kOk;
  return out;
}

}  // namespace wrench_balancing::motion
