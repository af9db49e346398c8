// How to pose and solve Problem 1 (eq. 10): given the load's COM on the tray, find grasp points
// p1 (right arm, the tray's -x side) and p2 (left arm, +x side) that balance the wrenches, inside
// the regions the grippers can reach; then check the answer against a dense search.

#include <cstdio>

#include <wrench_balancing/optimization/balancing_solver.hpp>

using namespace wrench_balancing;
using namespace wrench_balancing::optimization;

int main() {
  // 1. The load: a COM estimate on the tray surface (tray frame T, metres) and its weight.
  BalancingProblem problem;
  problem.p_com = Vector3(0.04, 0.03, 0.0);
  problem.f_com = Vector3(0.0, 0.0, -0.486 * kStandardGravity);  // tray + a 0.3 kg object

  // 2. The weights of eq. (10): the paper's gamma = 1000 and d_min = 0.15 m, both terms on.
  problem.weights.alpha = 10.0;    // force balance (r'_1 - r'_2)^2
  problem.weights.beta = 100.0;    // torque balance ||r_a||^2
  problem.weights.gamma = 1000.0;  // keep the grasps at least d_min apart (smooth eq. 11)
  problem.weights.d_min = 0.15;

  // 3. Where the grasps may go: Fig. 3's two rectangles at the short ends of the paper's tray.
  //    (side_regions() keeps each grasp on its side of the tray; GraspRegion(pieces) takes any
  //    union of convex polygons, e.g. the DMG's graspable band.)
  const GraspRegions regions = rectangle_regions(model::TrayModel::paper_tray());
  problem.region1 = regions.region1;
  problem.region2 = regions.region2;

  // 4. Solve: deterministic multi-start SLSQP, starting also from the current grasps.
  MultiStartOptions multistart;
  multistart.initial = GraspPair{Vector2(-0.13, 0.0), Vector2(0.13, 0.0)};
  const BalancingResult r = solve_global(problem, multistart);

  std::printf("status      %s (%d starts, %d cost evaluations, %.0f us)\n",
              std::string(to_string(r.status)).c_str(), r.starts, r.evaluations, r.time_us);
  std::printf("p1*         (%+.4f, %+.4f) m   inside region 1: %s\n", r.p1.x(), r.p1.y(),
              problem.region1.contains(r.p1) ? "yes" : "NO");
  std::printf("p2*         (%+.4f, %+.4f) m   inside region 2: %s\n", r.p2.x(), r.p2.y(),
              problem.region2.contains(r.p2) ? "yes" : "NO");
  std::printf("cost        %.3g  (force %.3g, torque %.3g, distance %.3g)\n", r.cost, r.terms.force,
              r.terms.torque, r.terms.distance);
  const model::WrenchModelQuantities& q = r.wrench.quantities;
  std::printf("r'_1, r'_2  %.4f, %.4f   (0.5 each: both arms carry half the load)\n", q.r1_prime,
              q.r2_prime);
  std::printf("|f_e|       %.2e N   |tau_e| %.2e N m   (eq. 9; 0 = balanced)\n", q.f_e.norm(),
              q.tau_e.norm());

  // 5. Certify: compare with every pair of points of a 10 mm grid over the regions.
  const Certification c = certify(problem, r, CertificationOptions{0.01});
  std::printf(
      "dense search: best cost %.3g over %zu x %zu points; gap %.2e (<= 0: nothing "
      "better found) in %.0f us\n",
      c.best_search_cost, c.candidates1, c.candidates2, c.gap, c.time_us);
  return r.status == OptimizationStatus::kConverged && c.gap <= 1e-9 ? 0 : 1;
}
