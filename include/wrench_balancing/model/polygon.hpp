#pragma once
/// @file
/// Planar polygons in the tray plane (x, y of the tray frame T) [m]: the tray outline, holes,
/// feature and object footprints, grasp regions, finger and palm footprints. Vertices are stored
/// counter-clockwise without repeating the first one. Construction and validation allocate;
/// the queries do not.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::model {

/// z-component of the cross product of two planar vectors.
inline double cross2(const Vector2& a, const Vector2& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

/// Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise.
inline double orientation(const Vector2& a, const Vector2& b, const Vector2& c) noexcept {
  return cross2(b - a, c - a);
}

/// Distance from point p to segment [a, b].
inline double distance_to_segment(const Vector2& p, const Vector2& a, const Vector2& b) noexcept {
  const Vector2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// True when the closed segments [a, b] and [c, d] share a point.
inline bool segments_intersect(const Vector2& a, const Vector2& b, const Vector2& c,
                               const Vector2& d) noexcept {
  const double d1 = orientation(c, d, a), d2 = orientation(c, d, b);
  const double d3 = orientation(a, b, c), d4 = orientation(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on_segment = [](const Vector2& p, const Vector2& q, const Vector2& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

/// A simple polygon, vertices counter-clockwise.
class Polygon2 {
 public:
  Polygon2() = default;

  /// Builds a polygon from its vertices (either orientation; stored counter-clockwise).
  /// @throws std::invalid_argument naming `what` when there are fewer than 3 vertices, a vertex
  ///         is not finite, the area is below `min_area`, or the boundary self-intersects.
  explicit Polygon2(std::vector<Vector2> vertices, const std::string& what = "polygon",
                    double min_area = 1e-12)
      : vertices_(std::move(vertices)) {
    if (vertices_.size() < 3) {
      throw_invalid_argument(what, "vertices", vertices_.size(), "needs at least 3 vertices");
    }
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      if (!vertices_[i].allFinite()) {
        throw_invalid_argument(what, "vertex " + std::to_string(i), "NaN/Inf",
                               "vertices must be finite");
      }
    }
    if (!is_simple()) {
      throw_invalid_argument(what, "boundary", "self-intersecting", "polygon edges must not cross");
    }
    if (signed_area() < 0.0) std::reverse(vertices_.begin(), vertices_.end());
    if (!(area() >= min_area)) {
      throw_invalid_argument(what, "area", area(), "polygon is degenerate (zero area)");
    }
  }

  /// Axis-aligned rectangle [x_min, x_max] x [y_min, y_max].
  static Polygon2 rectangle(double x_min, double y_min, double x_max, double y_max,
                            const std::string& what = "rectangle") {
    if (!(x_max > x_min) || !(y_max > y_min)) {
      throw_invalid_argument(what, "extent",
                             "[" + std::to_string(x_min) + ", " + std::to_string(x_max) + "] x [" +
                                 std::to_string(y_min) + ", " + std::to_string(y_max) + "]",
                             "needs x_max > x_min and y_max > y_min");
    }
    return Polygon2({{x_min, y_min}, {x_max, y_min}, {x_max, y_max}, {x_min, y_max}}, what);
  }

  /// Rectangle of size (length, width) centred at `centre`, rotated by `yaw` [rad].
  static Polygon2 oriented_rectangle(const Vector2& centre, double length, double width, double yaw,
                                     const std::string& what = "rectangle") {
    if (!(length > 0.0) || !(width > 0.0)) {
      throw_invalid_argument(what, "size", std::to_string(length) + " x " + std::to_string(width),
                             "length and width must be positive");
    }
    const Vector2 u(std::cos(yaw), std::sin(yaw)), v(-std::sin(yaw), std::cos(yaw));
    const Vector2 a = 0.5 * length * u, b = 0.5 * width * v;
    return Polygon2({centre - a - b, centre + a - b, centre + a + b, centre - a + b}, what);
  }

  const std::vector<Vector2>& vertices() const noexcept { return vertices_; }
  std::size_t size() const noexcept { return vertices_.size(); }
  const Vector2& vertex(std::size_t i) const noexcept { return vertices_[i % vertices_.size()]; }

  /// Signed area (> 0 counter-clockwise) [m^2].
  double signed_area() const noexcept {
    double twice = 0.0;
    for (std::size_t i = 0; i < vertices_.size(); ++i) twice += cross2(vertex(i), vertex(i + 1));
    return 0.5 * twice;
  }
  double area() const noexcept { return std::abs(signed_area()); }

  Vector2 centroid() const noexcept {
    Vector2 c = Vector2::Zero();
    double twice = 0.0;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const double w = cross2(vertex(i), vertex(i + 1));
      c += w * (vertex(i) + vertex(i + 1));
      twice += w;
    }
    return twice != 0.0 ? Vector2(c / (3.0 * twice)) : vertices_.front();
  }

  /// Lower-left and upper-right corners of the bounding box.
  std::pair<Vector2, Vector2> bounding_box() const noexcept {
    Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
    Vector2 hi = -lo;
    for (const auto& v : vertices_) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    return {lo, hi};
  }

  /// True when no two non-adjacent edges intersect.
  bool is_simple() const noexcept {
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
        if (segments_intersect(vertex(i), vertex(i + 1), vertex(j), vertex(j + 1))) return false;
      }
    }
    return true;
  }

  /// True when every turn is to the left (collinear vertices allowed).
  bool is_convex() const noexcept {
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      if (orientation(vertex(i), vertex(i + 1), vertex(i + 2)) < -1e-15) return false;
    }
    return true;
  }

  /// True when p is inside or on the boundary (within `tolerance` [m]).
  bool contains(const Vector2& p, double tolerance = 1e-12) const noexcept {
    bool inside = false;
    const std::size_t n = vertices_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vector2& a = vertices_[i];
      const Vector2& b = vertices_[j];
      if ((a.y() > p.y()) != (b.y() > p.y())) {
        const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (p.x() < x) inside = !inside;
      }
    }
    return inside || distance_to_boundary(p) <= tolerance;
  }

  /// Unsigned distance from p to the polygon's boundary [m].
  double distance_to_boundary(const Vector2& p) const noexcept {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      d = std::min(d, distance_to_segment(p, vertex(i), vertex(i + 1)));
    }
    return d;
  }

  /// Signed distance: negative inside, positive outside [m].
  double signed_distance(const Vector2& p) const noexcept {
    const double d = distance_to_boundary(p);
    return contains(p, 0.0) ? -d : d;
  }

  /// Index of the edge (vertex i to i+1) closest to p.
  std::size_t closest_edge(const Vector2& p) const noexcept {
    std::size_t best = 0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const double di = distance_to_segment(p, vertex(i), vertex(i + 1));
      if (di < d) {
        d = di;
        best = i;
      }
    }
    return best;
  }

  /// Outward unit normal of edge i (counter-clockwise polygon: the edge direction turned right).
  Vector2 edge_outward_normal(std::size_t i) const noexcept {
    const Vector2 e = (vertex(i + 1) - vertex(i)).normalized();
    return Vector2(e.y(), -e.x());
  }

  /// True when the two closed polygons share a point (edge crossing or containment).
  bool intersects(const Polygon2& other) const noexcept {
    for (std::size_t i = 0; i < size(); ++i) {
      for (std::size_t j = 0; j < other.size(); ++j) {
        if (segments_intersect(vertex(i), vertex(i + 1), other.vertex(j), other.vertex(j + 1))) {
          return true;
        }
      }
    }
    return contains(other.vertices_.front(), 0.0) || other.contains(vertices_.front(), 0.0);
  }

  /// Distance between the two closed polygons [m]: 0 when they share a point, else the least
  /// distance from a vertex of one to the boundary of the other.
  double distance_to(const Polygon2& other) const noexcept {
    if (intersects(other)) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    for (const Vector2& v : vertices_) d = std::min(d, other.distance_to_boundary(v));
    for (const Vector2& v : other.vertices_) d = std::min(d, distance_to_boundary(v));
    return d;
  }

  /// True when the closed segment [a, b] touches the polygon (crosses it or lies inside).
  bool intersects_segment(const Vector2& a, const Vector2& b) const noexcept {
    for (std::size_t i = 0; i < size(); ++i) {
      if (segments_intersect(a, b, vertex(i), vertex(i + 1))) return true;
    }
    return contains(a, 0.0);
  }

  /// For a convex polygon: the half-planes A p <= b (one row per edge, rows are outward unit
  /// normals), so that g(p) = A p - b <= 0 is the region constraint with Jacobian A.
  void halfplanes(Eigen::Matrix<double, Eigen::Dynamic, 2>& A, Eigen::VectorXd& b) const {
    WB_ASSERT(is_convex(), "halfplanes() needs a convex polygon");
    const auto n = static_cast<Eigen::Index>(vertices_.size());
    A.resize(n, 2);
    b.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vector2 normal = edge_outward_normal(static_cast<std::size_t>(i));
      A.row(i) = normal.transpose();
      b(i) = normal.dot(vertex(static_cast<std::size_t>(i)));
    }
  }

  /// The polygon moved by `offset` and rotated by `yaw` about the origin first.
  Polygon2 transformed(double yaw, const Vector2& offset) const {
    const Eigen::Rotation2Dd R(yaw);
    Polygon2 out;
    out.vertices_.reserve(vertices_.size());
    for (const auto& v : vertices_) out.vertices_.push_back(R * v + offset);
    return out;
  }

 private:
  std::vector<Vector2> vertices_;
};

}  // namespace wrench_balancing::model
