#include <wrench_balancing/planning/obstacles.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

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

model::Polygon2 grown_hull(const model::Polygon2& polygon, double clearance) {
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) {
    throw_invalid_argument("grown_hull", "clearance", clearance, "must be non-negative and finite");
  }
  // Convex hull (Andrew's monotone chain), counter-clockwise.
  std::vector<Vector2> pts = polygon.vertices();
  std::sort(pts.begin(), pts.end(), [](const Vector2& a, const Vector2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vector2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const Vector2& p : pts) {
      while (hull.size() >= start + 2 &&
             model::orientation(hull[hull.size() - 2], hull.back(), p) <= 0.0) {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back();  // the last point starts the other chain
    std::reverse(pts.begin(), pts.end());
  }
  if (clearance == 0.0) return model::Polygon2(hull, "convex hull of an obstacle");
  const std::size_t n = hull.size();
  std::vector<Vector2> normal(n);  // outward unit normal of edge i (hull[i] -> hull[i + 1])
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 e = (hull[(i + 1) % n] - hull[i]).normalized();
    normal[i] = Vector2(e.y(), -e.x());
  }
  // The mitre point between offset lines with normals a and b (angle between them < 180 deg):
  // v + c (a + b) / (1 + a . b) lies on both.
  auto mitre = [&](const Vector2& v, const Vector2& a, const Vector2& b) {
    return v + clearance * (a + b) / (1.0 + a.dot(b));
  };
  std::vector<Vector2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& a = normal[(i + n - 1) % n];  // edge into hull[i]
    const Vector2& b = normal[i];                // edge out of hull[i]
    if (a.dot(b) > -1e-9) {  // turns by at most 90 degrees: one mitre, at most sqrt(2) c out
      out.push_back(mitre(hull[i], a, b));
    } else {  // two mitres through the bisecting normal, each turning by less than 90 degrees
      const Vector2 m = (a + b).normalized();
      out.push_back(mitre(hull[i], a, m));
      out.push_back(mitre(hull[i], m, b));
    }
  }
  return model::Polygon2(out, "grown obstacle");
}

void ObstacleSet::add_object(const model::PlacedObject& object, double clearance) {
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) {
    throw_invalid_argument("ObstacleSet::add_object", "clearance", clearance,
                           "must be non-negative and finite");
  }
  add(object.name, ObstacleKind::kObject,
      clearance > 0.0 ? grown_hull(object.footprint, clearance) : object.footprint);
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
