#include <wrench_balancing/planning/footprint.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace wrench_balancing::planning {

template ConvexRegion minkowski_sum(const std::array<Vector2, 8>&, std::size_t,
                                    const std::array<Vector2, 8>&, std::size_t) noexcept;

PreparedPolygon::PreparedPolygon(model::Polygon2 p)
    : polygon(std::move(p)), bounds(aabb_of(polygon)) {
  if (polygon.size() <= 8 && polygon.is_convex()) {
    use_convex = true;
    convex.n = polygon.size();
    for (std::size_t i = 0; i < convex.n; ++i) convex.v[i] = polygon.vertex(i);
  }
}

std::array<model::Polygon2, 2> gripper_footprint(const model::GripperModel& g, const Vector2& p,
                                                 double theta, double clearance) {
  const Vector2 u(std::cos(theta), std::sin(theta));
  // The same rectangles as finger_shape() and palm_shape() (model/gripper.hpp's geometry).
  const Vector2 finger_centre = p + (g.tip_beyond_tcp - 0.5 * g.finger_length) * u;
  const Vector2 palm_centre = p - (g.max_grasp_depth() + 0.5 * g.palm_length) * u;
  return {model::Polygon2::oriented_rectangle(finger_centre, g.finger_length + 2.0 * clearance,
                                              g.finger_width + 2.0 * clearance, theta,
                                              "gripper finger footprint"),
          model::Polygon2::oriented_rectangle(palm_centre, g.palm_length + 2.0 * clearance,
                                              g.palm_width + 2.0 * clearance, theta,
                                              "gripper palm footprint")};
}

double distance(const ConvexShape& s, const model::Polygon2& polygon) noexcept {
  if (intersects(s, polygon)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.n; ++i) {
    d = std::min(d, polygon.distance_to_boundary(s.v[i]));
    for (std::size_t j = 0; j < polygon.size(); ++j) {
      d = std::min(d, model::distance_to_segment(polygon.vertex(j), s.v[i], s.v[(i + 1) % s.n]));
    }
  }
  return d;
}

}  // namespace wrench_balancing::planning
