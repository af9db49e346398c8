#include <wrench_balancing/planning/obstacles.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::planning {

void ObstacleSet::add(std::string name, ObstacleKind kind, model::Polygon2 footprint) {
  Obstacle o;
  o.name = std::move(name);
  o.kind = kind;
  o.bounds = aabb_of(footprint);
  o.prepared = PreparedPolygon(footprint);
  o.footprint = std::move(footprint);
  obstacles_.push_back(std::move(o));
}

void ObstacleSet::add_gripper(const model::GripperModel& gripper, const Vector2& p, double theta,
                              double clearance) {
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) {
    throw_invalid_argument("ObstacleSet::add_gripper", "clearance", clearance,
                           "must be non-negative and finite");
  }
  const auto shapes = gripper_footprint(gripper, p, theta, clearance);
  add("gripper finger", ObstacleKind::kGripper, shapes[0]);
  add("gripper palm", ObstacleKind::kGripper, shapes[1]);
}

void ObstacleSet::remove_grippers() {
  obstacles_.erase(
      std::remove_if(obstacles_.begin(), obstacles_.end(),
                     [](const Obstacle& o) { return o.kind == ObstacleKind::kGripper; }),
      obstacles_.end());
}

}  // namespace wrench_balancing::planning
