// YuMi arm IK (motion/ik.hpp) cold and warm along a contact path, FK + Jacobian, and KDL's
// ChainIkSolverPos_NR_JL / ChainFkSolverPos_recursive / ChainJntToJacSolver on the same chain
// and the same targets when KDL is installed.
//
// Cold: 10 000 targets = FK of uniformly random joint vectors within the limits (right arm),
// every solve starts from q = 0. Success = the solver says so AND our FK check confirms
// |position error| <= 1e-5 m and |rotation error| <= 1e-5 rad within the joint limits.
// Warm: a 0.16 m slide along the tray's short edge at 1 mm resolution, each waypoint seeded by
// the previous solution (what the path IK does); the path IK row adds jump checks and the FK
// verification.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <wrench_balancing/motion/ik.hpp>
#include <wrench_balancing/motion/path_ik.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>

#ifdef WRENCH_BALANCING_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

namespace {

using namespace wrench_balancing;
using namespace wrench_balancing::motion;

constexpr int kColdPoses = 10000;

const YumiModel& model() {
  static const YumiModel m;
  return m;
}
const ArmChain& chain() { return model().chain(YumiSide::kRight); }

const std::vector<RigidTransform>& cold_targets() {
  static const std::vector<RigidTransform> targets = [] {
    const IkSolver ik(chain());
    std::mt19937 rng(12345);
    std::vector<RigidTransform> t;
    t.reserve(kColdPoses);
    for (int i = 0; i < kColdPoses; ++i)
      t.push_back(chain().tip_pose(ik.random_configuration(rng)));
    return t;
  }();
  return targets;
}

struct WarmPath {
  std::vector<RigidTransform> poses;
  JointVector q0(kYumiJoints);
};
const WarmPath& warm_path() {
  static const WarmPath path = [] {
    WarmPath p;
    const planning::ContactPath contact{{Vector2(-0.14, -0.08), 0.0}, {Vector2(-0.14, 0.08), 0.0}};
    ContactInterpolation res;
    res.max_step = 0.001;
    const RigidTransform X_BT = default_tray_pose();
    const GraspIkResult g = solve_grasp_ik(model(), planning::Arm::kFirst, contact.front(), X_BT,
                                           0.002, JointVector::Zero());
    p.q0 = g.q;
    p.poses = gripper_poses(interpolate_contact_path(contact, res), X_BT, 0.002, g.flip);
    return p;
  }();
  return path;
}

bool verified(const RigidTransform& X, const JointVector& q) {
  const Vector6 e = pose_error(X, chain().tip_pose(q));
  return e.head<3>().norm() <= 1e-5 && e.tail<3>().norm() <= 1e-5 &&
         chain().within_limits(q, 1e-12);
}

void BM_IkCold(benchmark::State& state) {
  const auto& targets = cold_targets();
  const IkSolver ik(chain());
  std::size_t i = 0;
  double ok = 0;
  double attempts = 0;
  double n = 0;
  for (auto _ : state) {
    const RigidTransform& X = targets[i];
    const IkResult r = ik.solve(X, JointVector::Zero());
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    ok += (r.status == Status::kOk && verified(X, r.q)) ? 1 : 0;
    attempts += r.attempts;
    n += 1;
    i = (i + 1) % targets.size();
    state.ResumeTiming();
  }
  state.counters["success_%"] = 100.0 * ok / n;
  state.counters["attempts"] = attempts / n;
}
BENCHMARK(BM_IkCold)->Iterations(kColdPoses)->Unit(benchmark::kMicrosecond);

void BM_IkWarmAlongPath(benchmark::State& state) {
  const WarmPath& p = warm_path();
  const IkSolver ik(chain());
  JointVector q = p.q0;
  std::size_t i = 0;
  double ok = 0;
  double n = 0;
  for (auto _ : state) {
    const IkResult r = ik.solve(p.poses[i], q);
    benchmark::DoNotOptimize(r);
    q = r.q;
    ok += r.status == Status::kOk ? 1 : 0;
    n += 1;
    if (++i == p.poses.size()) {
      i = 0;
      q = p.q0;
    }
  }
  state.counters["success_%"] = 100.0 * ok / n;
}
BENCHMARK(BM_IkWarmAlongPath)->Unit(benchmark::kMicrosecond);

void BM_PathIkWithJumpChecks(benchmark::State& state) {
  const WarmPath& p = warm_path();
  const IkSolver ik(chain());
  double max_jump = 0;
  for (auto _ : state) {
    const PathIkResult r = solve_path_ik(ik, p.poses, p.q0, {}, true);
    benchmark::DoNotOptimize(r);
    max_jump = r.stats.max_jump;
    if (r.status != Status::kOk) state.SkipWithError("path IK failed");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.poses.size()));
  state.counters["waypoints"] = static_cast<double>(p.poses.size());
  state.counters["max_jump_rad"] = max_jump;
}
BENCHMARK(BM_PathIkWithJumpChecks)->Unit(benchmark::kMicrosecond);

void BM_FkAndJacobian(benchmark::State& state) {
  const IkSolver ik(chain());
  std::mt19937 rng(1);
  std::vector<JointVector> qs(1024);
  for (auto& q : qs) q = ik.random_configuration(rng);
  RigidTransform X;
  ArmChain::Jacobian J;
  std::size_t i = 0;
  for (auto _ : state) {
    chain().pose_and_jacobian(qs[i++ & 1023], X, J);
    benchmark::DoNotOptimize(X);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_FkAndJacobian);

#ifdef WRENCH_BALANCING_HAVE_KDL

KDL::Frame to_kdl(const RigidTransform& X) {
  const Matrix3& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

// The same chain for KDL: a fixed segment to joint 1, then per joint Rz(q_i) * origin_{i+1}, the
// last one ending at the TCP.
struct KdlArm {
  KDL::Chain chain;
  KDL::JntArray q_min{7}, q_max{7};
  KdlArm() {
    const auto& joints = chain_joints();
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(joints[0].origin)));
    for (std::size_t i = 0; i < 7; ++i) {
      const RigidTransform f_tip = i + 1 < 7 ? joints[i + 1].origin : ::chain().tip_transform();
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), to_kdl(f_tip)));
      q_min(static_cast<unsigned>(i)) = joints[i].lower;
      q_max(static_cast<unsigned>(i)) = joints[i].upper;
    }
  }
  static const std::array<RevoluteJoint, 7>& chain_joints() { return ::chain().joints(); }
};

JointVector from_kdl(const KDL::JntArray& q) {
  JointVector v(kYumiJoints);
  for (int i = 0; i < 7; ++i) v[i] = q(static_cast<unsigned>(i));
  return v;
}

void BM_KdlNrJlCold(benchmark::State& state) {
  const KdlArm arm;
  KDL::ChainFkSolverPos_recursive fk(arm.chain);
  KDL::ChainIkSolverVel_pinv vel(arm.chain);
  KDL::ChainIkSolverPos_NR_JL ik(arm.chain, arm.q_min, arm.q_max, fk, vel, 100, 1e-5);
  const auto& targets = cold_targets();
  KDL::JntArray seed(7), out(7);
  std::size_t i = 0;
  double ok = 0;
  double n = 0;
  for (auto _ : state) {
    seed.data.setZero();
    const int rc = ik.CartToJnt(seed, to_kdl(targets[i]), out);
    benchmark::DoNotOptimize(rc);
    state.PauseTiming();
    ok += (rc >= 0 && verified(targets[i], from_kdl(out))) ? 1 : 0;
    n += 1;
    i = (i + 1) % targets.size();
    state.ResumeTiming();
  }
  state.counters["success_%"] = 100.0 * ok / n;
}
BENCHMARK(BM_KdlNrJlCold)->Iterations(kColdPoses)->Unit(benchmark::kMicrosecond);

void BM_KdlNrJlWarmAlongPath(benchmark::State& state) {
  const KdlArm arm;
  KDL::ChainFkSolverPos_recursive fk(arm.chain);
  KDL::ChainIkSolverVel_pinv vel(arm.chain);
  KDL::ChainIkSolverPos_NR_JL ik(arm.chain, arm.q_min, arm.q_max, fk, vel, 100, 1e-5);
  const WarmPath& p = warm_path();
  KDL::JntArray q(7), out(7);
  for (int j = 0; j < 7; ++j) q(static_cast<unsigned>(j)) = p.q0[j];
  std::size_t i = 0;
  double ok = 0;
  double n = 0;
  for (auto _ : state) {
    const int rc = ik.CartToJnt(q, to_kdl(p.poses[i]), out);
    benchmark::DoNotOptimize(rc);
    ok += rc >= 0 ? 1 : 0;
    n += 1;
    q = out;
    if (++i == p.poses.size()) {
      i = 0;
      for (int j = 0; j < 7; ++j) q(static_cast<unsigned>(j)) = p.q0[j];
    }
  }
  state.counters["success_%"] = 100.0 * ok / n;
}
BENCHMARK(BM_KdlNrJlWarmAlongPath)->Unit(benchmark::kMicrosecond);

void BM_KdlFkAndJacobian(benchmark::State& state) {
  const KdlArm arm;
  KDL::ChainFkSolverPos_recursive fk(arm.chain);
  KDL::ChainJntToJacSolver jac(arm.chain);
  const IkSolver ik(chain());
  std::mt19937 rng(1);
  std::vector<KDL::JntArray> qs(1024, KDL::JntArray(7));
  for (auto& q : qs) {
    const JointVector v = ik.random_configuration(rng);
    for (int j = 0; j < 7; ++j) q(static_cast<unsigned>(j)) = v[j];
  }
  KDL::Frame X;
  KDL::Jacobian J(7);
  std::size_t i = 0;
  for (auto _ : state) {
    const KDL::JntArray& q = qs[i++ & 1023];
    fk.JntToCart(q, X);
    jac.JntToJac(q, J);
    benchmark::DoNotOptimize(X);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_KdlFkAndJacobian);

// Sanity: KDL's FK of the same chain equals ours (the comparison is on the same kinematics).
void BM_KdlChainMatchesOurs(benchmark::State& state) {
  const KdlArm arm;
  KDL::ChainFkSolverPos_recursive fk(arm.chain);
  const IkSolver ik(chain());
  std::mt19937 rng(9);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const JointVector v = ik.random_configuration(rng);
    KDL::JntArray q(7);
    for (int j = 0; j < 7; ++j) q(static_cast<unsigned>(j)) = v[j];
    KDL::Frame X;
    fk.JntToCart(q, X);
    const RigidTransform Y = chain().tip_pose(v);
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::abs(X.p(r) - Y.translation()[r]));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(X.M(r, c) - Y.linear()(r, c)));
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(worst);
  state.counters["max_fk_difference"] = worst;
  if (worst > 1e-12) state.SkipWithError("KDL chain differs from ours");
}
BENCHMARK(BM_KdlChainMatchesOurs)->Iterations(1);

#endif  // WRENCH_BALANCING_HAVE_KDL

}  // namespace
