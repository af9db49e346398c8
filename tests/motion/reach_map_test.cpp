// The reach flood (motion/reach_map.hpp) and its use by the StandardPlanner: every node it
// allows is checked by forward kinematics (not by the IK that found it), the plans it restricts
// execute, and it answers the same on every call.
#include <gtest/gtest.h>

#include <random>

#include <wrench_balancing/backend/simulated_cell.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/motion/reach_map.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>
#include <wrench_balancing/motion/yumi_model.hpp>
#include <wrench_balancing/pipeline/standard_planner.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/targets.hpp>

namespace {

using namespace wrench_balancing;
using namespace wrench_balancing::motion;
using planning::Arm;

struct ReachFixture : ::testing::Test {
  static void SetUpTestSuite() {
    planning::DmgOptions o;
    o.resolution = 0.01;
    dmg_ = new planning::Dmg(
        planning::Dmg::build(tray(), model::GripperModel::yumi_smart_gripper(), o));
  }
  static void TearDownTestSuite() {
    delete dmg_;
    dmg_ = nullptr;
  }
  static const model::TrayModel& tray() {
    static const model::TrayModel t = model::TrayModel::paper_tray();
    return t;
  }
  static const planning::Dmg& dmg() { return *dmg_; }

  /// Arm `arm` holding the short edge's middle (arm 1 at -x, arm 2 at +x), joints by IK.
  struct Hold {
    planning::Grasp grasp;
    std::uint32_t node = 0;
    JointVector q = JointVector::Zero(kYumiJoints);
  };
  Hold hold(Arm arm, const RigidTransform& X_BT) const {
    Hold h;
    h.grasp = arm == Arm::kFirst ? planning::Grasp{Vector2(-0.13, 0.0), 0.0}
                                 : planning::Grasp{Vector2(0.13, 0.0), kPi};
    h.node = planning::locate_grasp(dmg(), h.grasp, 0.015).node;
    const GraspIkResult ik =
        backend::joints_at_grasp(yumi, arm, {h.grasp.p, h.grasp.theta}, X_BT, tray().thickness);
    EXPECT_EQ(ik.status, Status::kOk);
    h.q = ik.q;
    return h;
  }

  CellKinematics yumi = yumi_kinematics();
  static planning::Dmg* dmg_;
};
planning::Dmg* ReachFixture::dmg_ = nullptr;

TEST_F(ReachFixture, EveryAllowedNodeIsHeldByItsJointsAtItsAngle) {
  const RigidTransform X_BT = default_tray_pose();
  for (Arm arm : {Arm::kFirst, Arm::kSecond}) {
    const Hold h = hold(arm, X_BT);
    const ArmReach r =
        compute_arm_reach(yumi, arm, dmg(), X_BT, tray().thickness, h.grasp, h.node, h.q);
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_GT(r.reachable, dmg().num_nodes() / 2) << "arm " << static_cast<int>(arm) + 1;
    EXPECT_EQ(r.reachable, dmg().num_nodes() - r.forbidden.count());
    const ArmChain& chain = yumi.chain(arm);
    for (std::uint32_t n = 0; n < dmg().num_nodes(); ++n) {
      if (r.forbidden.forbidden(n)) continue;
      // Forward kinematics puts the TCP on the node at the flood's angle, within the limits.
      const Vector6 e = pose_error(
          X_BT * grasp_pose_in_tray({dmg().node(n).p, r.theta[n]}, tray().thickness, r.flip),
          chain.tip_pose(r.q[n]));
      ASSERT_LE(e.head<3>().norm(), 1e-4) << "node " << n;
      ASSERT_LE(e.tail<3>().norm(), 1e-4) << "node " << n;
      ASSERT_TRUE(chain.within_limits(r.q[n]));
      ASSERT_TRUE(dmg().node(n).angles.contains(r.theta[n], 1e-6)) << "node " << n;
    }
  }
}

TEST_F(ReachFixture, ATrayOutOfReachForbidsEverythingAndAFartherTrayLess) {
  const Hold h = hold(Arm::kFirst, default_tray_pose());
  RigidTransform far = default_tray_pose();
  far.translation().x() += 2.0;  // 2 m in front of the robot
  const ArmReach none =
      compute_arm_reach(yumi, Arm::kFirst, dmg(), far, tray().thickness, h.grasp, h.node, h.q);
  EXPECT_EQ(none.status, Status::kNoSolution);
  EXPECT_EQ(none.reachable, 0u);
  EXPECT_EQ(none.forbidden.count(), dmg().num_nodes());

  // 15 cm farther: the arm still holds its grasp, but reaches less of the tray.
  RigidTransform farther = default_tray_pose();
  farther.translation().x() += 0.15;
  const Hold h2 = hold(Arm::kFirst, farther);
  const ArmReach near_r = compute_arm_reach(yumi, Arm::kFirst, dmg(), default_tray_pose(),
                                            tray().thickness, h.grasp, h.node, h.q);
  const ArmReach far_r = compute_arm_reach(yumi, Arm::kFirst, dmg(), farther, tray().thickness,
                                           h2.grasp, h2.node, h2.q);
  ASSERT_EQ(far_r.status, Status::kOk);
  EXPECT_LT(far_r.reachable, near_r.reachable);
  EXPECT_GT(far_r.reachable, 0u);
}

TEST_F(ReachFixture, TheSameInputGivesTheSameMasks) {
  const RigidTransform X_BT = default_tray_pose();
  const Hold h = hold(Arm::kSecond, X_BT);
  const ArmReach a =
      compute_arm_reach(yumi, Arm::kSecond, dmg(), X_BT, tray().thickness, h.grasp, h.node, h.q);
  const ArmReach b =
      compute_arm_reach(yumi, Arm::kSecond, dmg(), X_BT, tray().thickness, h.grasp, h.node, h.q);
  EXPECT_EQ(a.ik_iterations, b.ik_iterations);
  for (std::uint32_t n = 0; n < dmg().num_nodes(); ++n) {
    ASSERT_EQ(a.forbidden.forbidden(n), b.forbidden.forbidden(n));
  }
}

TEST_F(ReachFixture, TheCacheRecomputesOnlyWhenThePoseOrTheBranchChanges) {
  RigidTransform X_BT = default_tray_pose();
  const Hold h = hold(Arm::kFirst, X_BT);
  ReachCache cache(yumi, dmg(), tray().thickness);
  cache.reach(Arm::kFirst, X_BT, h.grasp, h.node, h.q);
  cache.reach(Arm::kFirst, X_BT, h.grasp, h.node, h.q);
  EXPECT_EQ(cache.floods()[0], 1);
  X_BT.translation().z() += 0.5e-3;  // within the 1 mm tolerance
  cache.reach(Arm::kFirst, X_BT, h.grasp, h.node, h.q);
  EXPECT_EQ(cache.floods()[0], 1);
  X_BT.translation().z() += 2e-3;
  cache.reach(Arm::kFirst, X_BT, h.grasp, h.node, h.q);
  EXPECT_EQ(cache.floods()[0], 2);
  JointVector other = h.q;
  other[0] += 0.5;  // another IK branch than the flood's at this node
  cache.reach(Arm::kFirst, X_BT, h.grasp, h.node, other);
  EXPECT_EQ(cache.floods()[0], 3);
  EXPECT_EQ(cache.floods()[1], 0);
}

TEST(ReachOptions, RejectsBadValuesNamingTheField) {
  ReachOptions o;
  o.max_joint_jump = std::numeric_limits<double>::quiet_NaN();
  try {
    o.validate();
    FAIL() << "accepted a NaN max_joint_jump";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_joint_jump"), std::string::npos) << e.what();
  }
}

TEST(StandardPlannerReach, EveryPlanWithATargetHasAMotionForBothArms) {
  // Random COMs over the tray at the default pose: with reach, no plan fails in the motion step
  // for lack of reach (before reach, 2 of 20 of `reproduce`'s torque runs did).
  pipeline::StandardPlannerConfig config;
  config.kinematics = yumi_kinematics();
  config.dmg.resolution = 0.01;
  pipeline::StandardPlanner planner(config);
  const CellKinematics yumi = yumi_kinematics();
  const RigidTransform X_BT = default_tray_pose();
  pipeline::PlanRequest request;
  request.X_BT = X_BT;
  request.grasps = {planning::ContactWaypoint{Vector2(-0.13, 0.0), 0.0},
                    planning::ContactWaypoint{Vector2(0.13, 0.0), kPi}};
  for (int i = 0; i < 2; ++i) {
    const GraspIkResult ik = backend::joints_at_grasp(yumi, static_cast<Arm>(i),
                                                      request.grasps[static_cast<std::size_t>(i)],
                                                      X_BT, config.tray.thickness);
    ASSERT_EQ(ik.status, Status::kOk);
    request.q[static_cast<std::size_t>(i)] = ik.q;
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-0.10, 0.10), uy(-0.07, 0.07);
  int ok = 0;
  for (int run = 0; run < 20; ++run) {
    request.p_com = Vector3(ux(rng), uy(rng), 0.0);
    request.f_com = Vector3(0.0, 0.0, -0.3 * kStandardGravity);
    const auto plan = planner.plan(request);
    if (plan->status == Status::kOk) {
      ++ok;
      continue;
    }
    // A refusal is allowed only before motion (load limits, no path), never by the motion step.
    for (const ArmMotionResult& m : plan->motions) {
      EXPECT_NE(m.ik_failure, PathIkFailure::kUnreachable)
          << "run " << run << ": " << plan->message;
    }
  }
  EXPECT_GE(ok, 15);
  EXPECT_EQ(planner.reach_floods()[0], 1);  // the pose and the grasps held: one flood per arm
  EXPECT_EQ(planner.reach_floods()[1], 1);
}

// Joints that do not hold the request's grasps (the tray reported 2 m away from where the arms
// hold it): refused by the reach step with a reason, before Problem 1 and before the motion step
// could spend its IK budget on a pose no arm reaches.
TEST(StandardPlannerReach, JointsThatDoNotHoldTheGraspAreRefusedBeforeTheMotionStep) {
  pipeline::StandardPlannerConfig config;
  config.kinematics = yumi_kinematics();
  config.dmg.resolution = 0.01;
  pipeline::StandardPlanner planner(config);
  const RigidTransform X_BT = default_tray_pose();
  pipeline::PlanRequest request;
  request.grasps = {planning::ContactWaypoint{Vector2(-0.13, 0.0), 0.0},
                    planning::ContactWaypoint{Vector2(0.13, 0.0), kPi}};
  for (int i = 0; i < 2; ++i) {
    const GraspIkResult ik = backend::joints_at_grasp(config.kinematics, static_cast<Arm>(i),
                                                      request.grasps[static_cast<std::size_t>(i)],
                                                      X_BT, config.tray.thickness);
    ASSERT_EQ(ik.status, Status::kOk);
    request.q[static_cast<std::size_t>(i)] = ik.q;
  }
  request.X_BT = X_BT;
  request.X_BT.translation().x() += 2.0;
  request.p_com = Vector3(0.03, 0.02, 0.0);
  request.f_com = Vector3(0.0, 0.0, -0.3 * kStandardGravity);
  const auto plan = planner.plan(request);
  EXPECT_EQ(plan->status, Status::kNoSolution);
  EXPECT_NE(plan->message.find("arm 1's joints do not hold its grasp"), std::string::npos)
      << plan->message;
  EXPECT_TRUE(plan->motions[0].waypoints.empty());  // the motion step never ran
  EXPECT_TRUE(plan->motions[1].waypoints.empty());
}

}  // namespace
