// ok(): one answer for every result struct of the library's status family (core/status.hpp).
#include <wrench_balancing/core/status.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <string>

#include <wrench_balancing/estimation/com_kalman_filter.hpp>
#include <wrench_balancing/estimation/ft_preprocessing.hpp>
#include <wrench_balancing/model/grasp_statics.hpp>
#include <wrench_balancing/model/wrench_model.hpp>
#include <wrench_balancing/motion/execution_plan.hpp>
#include <wrench_balancing/motion/ik.hpp>
#include <wrench_balancing/motion/path_ik.hpp>
#include <wrench_balancing/motion/reach_map.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>
#include <wrench_balancing/motion/trajectory.hpp>
#include <wrench_balancing/optimization/balancing_solver.hpp>
#include <wrench_balancing/pipeline/balance_planner.hpp>
#include <wrench_balancing/planning/in_hand_planner.hpp>
#include <wrench_balancing/planning/shortest_path.hpp>
#include <wrench_balancing/planning/targets.hpp>

namespace wrench_balancing {
namespace {

constexpr std::array<Status, 12> kAllStatuses{
    Status::kOk,           Status::kInvalidInput,   Status::kDegenerate, Status::kInfeasible,
    Status::kNotConverged, Status::kMaxEvaluations, Status::kTimeout,    Status::kNoPath,
    Status::kNoSolution,   Status::kLimitViolation, Status::kRejected,   Status::kInternalError};
static_assert(kAllStatuses.size() == static_cast<std::size_t>(Status::kInternalError) + 1,
              "a Status value is missing from kAllStatuses");
static_assert(ok(Status::kOk) && !ok(Status::kInternalError), "ok() is usable at compile time");

TEST(StatusOk, TrueForKOkOnly) {
  for (const Status s : kAllStatuses) {
    EXPECT_EQ(ok(s), s == Status::kOk) << to_string(s);
    EXPECT_NE(to_string(s), "unknown") << static_cast<int>(s);
  }
}

// Every struct with a `Status status` field answers ok() from that field, and from nothing else.
// A default-constructed result is not ok, except where kOk is the documented default (a
// TrajectoryCheck starts clean and records the first violation).
template <typename Result>
void expect_ok_follows_status(const char* name, bool default_ok = false) {
  for (const Status s : kAllStatuses) {
    Result r{};
    r.status = s;
    EXPECT_EQ(r.ok(), s == Status::kOk) << name << " with " << to_string(s);
  }
  EXPECT_EQ(Result{}.ok(), default_ok) << name << ": the default-constructed result's ok()";
}

TEST(StatusOk, EveryResultStructAgreesWithItsStatus) {
  expect_ok_follows_status<model::GraspStatics>("GraspStatics");
  expect_ok_follows_status<model::WrenchModelResult>("WrenchModelResult");
  expect_ok_follows_status<estimation::PreprocessedWrench>("PreprocessedWrench");
  expect_ok_follows_status<planning::DmgPath>("DmgPath");
  expect_ok_follows_status<planning::NodeGrasp>("NodeGrasp");
  expect_ok_follows_status<planning::InHandPlan>("InHandPlan");
  expect_ok_follows_status<motion::TrajectoryCheck>("TrajectoryCheck", true);
  expect_ok_follows_status<motion::TimingResult>("TimingResult");
  expect_ok_follows_status<motion::IkResult>("IkResult");
  expect_ok_follows_status<motion::PathIkResult>("PathIkResult");
  expect_ok_follows_status<motion::ExecutionPlan>("ExecutionPlan");
  expect_ok_follows_status<motion::ArmMotionResult>("ArmMotionResult");
  expect_ok_follows_status<motion::GraspIkResult>("GraspIkResult");
  expect_ok_follows_status<motion::ArmReach>("ArmReach");
  expect_ok_follows_status<pipeline::BalancePlan>("BalancePlan");
}

TEST(StatusOk, FinerEnumsAnswerThroughToStatus) {
  using optimization::OptimizationStatus;
  for (const OptimizationStatus s :
       {OptimizationStatus::kConverged, OptimizationStatus::kRoundoffLimited,
        OptimizationStatus::kMaxEvaluations, OptimizationStatus::kInfeasible,
        OptimizationStatus::kStopped, OptimizationStatus::kSolverFailure}) {
    optimization::BalancingResult r;
    r.status = s;
    EXPECT_EQ(r.ok(), to_status(s) == Status::kOk) << to_string(s);
  }
  EXPECT_FALSE(optimization::BalancingResult{}.ok());
  using estimation::ComUpdateStatus;
  for (const ComUpdateStatus s :
       {ComUpdateStatus::kAccepted, ComUpdateStatus::kNonFinite, ComUpdateStatus::kInvalidTimeStep,
        ComUpdateStatus::kLowNormalLoad, ComUpdateStatus::kInnovationGate}) {
    estimation::ComObservation o;
    o.status = s;
    estimation::ComUpdateResult u;
    u.status = s;
    EXPECT_EQ(o.ok(), s == ComUpdateStatus::kAccepted) << static_cast<int>(s);
    EXPECT_EQ(u.ok(), s == ComUpdateStatus::kAccepted) << static_cast<int>(s);
  }
}

TEST(StatusOk, ResultsStayAggregates) {
  // Brace initialisation of the leading status field still compiles and sets it.
  const model::WrenchModelResult w{Status::kOk, {}};
  EXPECT_TRUE(w.ok());
  const planning::NodeGrasp g{Status::kDegenerate, 3, 0.5, 0.01};
  EXPECT_FALSE(g.ok());
  EXPECT_EQ(g.node, 3u);
  const motion::GraspIkResult ik{Status::kOk, JointVector::Zero(6), motion::GraspFlip::kDown};
  EXPECT_TRUE(ik.ok());
  EXPECT_EQ(ik.q.size(), 6);
}

}  // namespace
}  // namespace wrench_balancing
