#include <wrench_balancing/planning/targets.hpp>

#include <cmath>
#include <cstddef>
#include <limits>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/planning/footprint.hpp>

namespace wrench_balancing::planning {

NodeGrasp locate_grasp(const Dmg& dmg, const Grasp& grasp, double max_distance) {
  NodeGrasp out;
  if (!grasp.p.allFinite() || !std::isfinite(grasp.theta) || !std::isfinite(max_distance)) {
    out.status = Status::kInvalidInput;
    return out;
  }
  const double tolerance = 0.5 * kTwoPi / static_cast<double>(dmg.options().angle_samples);
  std::uint32_t node = 0;
  if (!dmg.find_node(grasp.p, grasp.theta, max_distance, tolerance, node)) return out;
  out.status = Status::kOk;
  out.node = node;
  out.theta = wrap_angle(grasp.theta);
  out.clearance =
      distance(palm_shape(dmg.gripper(), dmg.node(node).p, grasp.theta), dmg.tray().outline);
  return out;
}

NodeGrasp select_target(const Dmg& dmg, const Vector2& p_star, double max_distance,
                        const NodeMask* forbidden, const std::vector<double>* angles,
                        const ObstacleSet* objects) {
  NodeGrasp out;
  if (!p_star.allFinite() || !std::isfinite(max_distance)) {
    out.status = Status::kInvalidInput;
    return out;
  }
  const model::Polygon2& outline = dmg.tray().outline;
  const Vector2 inward = -outline.edge_outward_normal(outline.closest_edge(p_star));
  const double normal_angle = std::atan2(inward.y(), inward.x());
  const auto K = static_cast<std::uint32_t>(dmg.options().angle_samples);
  auto touches_object = [&](const Vector2& p, double theta) {
    if (objects == nullptr || objects->empty()) return false;
    return objects->hits(finger_shape(dmg.gripper(), p, theta)) ||
           objects->hits(palm_shape(dmg.gripper(), p, theta));
  };
  dmg.visit_grid_points_near(p_star, max_distance, [&](std::size_t g) {
    const auto [first, last] = dmg.nodes_at_grid_point(g);
    double best = -std::numeric_limits<double>::infinity();
    double best_tie = std::numeric_limits<double>::infinity();
    bool found = false;
    for (std::uint32_t n = first; n < last; ++n) {
      if (forbidden != nullptr && forbidden->forbidden(n)) continue;
      const DmgNode& node = dmg.node(n);
      if (angles != nullptr && touches_object(node.p, (*angles)[n])) continue;
      for (std::uint32_t s = 0; s < node.samples.count; ++s) {
        const double theta = dmg.sample_angle((node.samples.first + s) % K);
        if (touches_object(node.p, theta)) continue;
        found = true;
        const double c = distance(palm_shape(dmg.gripper(), node.p, theta), outline);
        const double tie = angular_distance(theta, normal_angle);
        if (c > best + 1e-12 || (std::abs(c - best) <= 1e-12 && tie < best_tie)) {
          best = c;
          best_tie = tie;
          out.node = n;
          out.theta = wrap_angle(theta);
          out.clearance = c;
        }
      }
    }
    if (!found) return false;  // every node here is forbidden or blocked: the next grid point
    if (angles != nullptr) {
      out.theta = wrap_angle((*angles)[out.node]);
      out.clearance = distance(palm_shape(dmg.gripper(), dmg.node(out.node).p, out.theta), outline);
    }
    out.status = Status::kOk;
    return true;
  });
  return out;
}

}  // namespace wrench_balancing::planning
