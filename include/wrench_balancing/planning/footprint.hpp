#pragma once
/// @file
/// The gripper's footprint in the tray plane (x, y of T) [m] and the allocation-free geometry
/// the DMG uses to test it: a grasp at contact point p with approach angle theta, u = (cos theta,
/// sin theta) pointing from the palm into the tray (docs/conventions.md). The contact point is the
/// TCP, as in the motion layer (model/gripper.hpp). The finger body is the rectangle from the
/// fingertips at p + tip_beyond_tcp u back to the finger joints at p - max_grasp_depth() u,
/// finger_width wide (both fingers share it: one on the top face, the opposite finger on the
/// bottom face); the palm is the rectangle behind the finger joints, from p - max_grasp_depth() u
/// back to p - (max_grasp_depth() + palm_length) u, palm_width wide. A slide of the gripper at
/// fixed theta from p_a to p_b sweeps the convex hull of the shape at both ends.
///
/// The allocation-free shape tests stay inline: the DMG build and every query run them per angle
/// sample in their inner loops. gripper_footprint(), distance() and the PreparedPolygon
/// constructor are compiled (src/planning/footprint.cpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/polygon.hpp>

namespace wrench_balancing::planning {

/// Axis-aligned bounding box in the tray plane [m].
struct Aabb {
  Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
  Vector2 hi = Vector2::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vector2& p) noexcept {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) noexcept {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool overlaps(const Aabb& b) const noexcept {
    return lo.x() <= b.hi.x() && b.lo.x() <= hi.x() && lo.y() <= b.hi.y() && b.lo.y() <= hi.y();
  }
  bool empty() const noexcept { return lo.x() > hi.x(); }
};

inline Aabb aabb_of(const model::Polygon2& polygon) noexcept {
  Aabb box;
  for (const auto& v : polygon.vertices()) box.extend(v);
  return box;
}

/// A convex polygon of at most 8 vertices, counter-clockwise (a rectangle or a swept rectangle).
struct ConvexShape {
  std::array<Vector2, 8> v{};
  std::size_t n = 0;

  Aabb bounds() const noexcept {
    Aabb box;
    for (std::size_t i = 0; i < n; ++i) box.extend(v[i]);
    return box;
  }
  /// True when p is inside or on the boundary.
  bool contains(const Vector2& p) const noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      if (model::orientation(v[i], v[(i + 1) % n], p) < 0.0) return false;
    }
    return n >= 3;
  }
};

/// Rectangle with one short side centred at `back`, extending `length` along `u` to the front
/// side, `width` across.
inline ConvexShape rectangle_along(const Vector2& back, const Vector2& u, double length,
                                   double width) noexcept {
  const Vector2 side(-u.y(), u.x());
  const Vector2 h = 0.5 * width * side;
  const Vector2 front = back + length * u;
  ConvexShape s;
  s.n = 4;
  s.v = {back - h, front - h, front + h, back + h};  // counter-clockwise
  return s;
}

/// The finger body at grasp (p, u) [m], u = (cos theta, sin theta).
inline ConvexShape finger_shape(const model::GripperModel& g, const Vector2& p,
                                const Vector2& u) noexcept {
  return rectangle_along(p - g.max_grasp_depth() * u, u, g.finger_length, g.finger_width);
}
/// The finger body at grasp (p, theta) [m, rad].
inline ConvexShape finger_shape(const model::GripperModel& g, const Vector2& p,
                                double theta) noexcept {
  return finger_shape(g, p, Vector2(std::cos(theta), std::sin(theta)));
}

/// The palm behind the finger joints at grasp (p, u) [m], u = (cos theta, sin theta).
inline ConvexShape palm_shape(const model::GripperModel& g, const Vector2& p,
                              const Vector2& u) noexcept {
  return rectangle_along(p - (g.max_grasp_depth() + g.palm_length) * u, u, g.palm_length,
                         g.palm_width);
}
/// The palm behind the finger joints at grasp (p, theta) [m, rad].
inline ConvexShape palm_shape(const model::GripperModel& g, const Vector2& p,
                              double theta) noexcept {
  return palm_shape(g, p, Vector2(std::cos(theta), std::sin(theta)));
}

/// Convex hull of a convex shape (at most 6 vertices) and its copy translated by d: the area
/// swept by a straight slide. The chain of vertices facing d is taken from the translated copy,
/// the chain facing away from the original (the Minkowski sum with the segment [0, d]).
inline ConvexShape swept(const ConvexShape& s, const Vector2& d) noexcept {
  if (d.squaredNorm() == 0.0 || s.n < 3 || s.n > 6) return s;
  std::size_t i_min = 0, i_max = 0;
  double f_min = model::cross2(d, s.v[0]), f_max = f_min;
  for (std::size_t i = 1; i < s.n; ++i) {
    const double f = model::cross2(d, s.v[i]);
    if (f < f_min) {
      f_min = f;
      i_min = i;
    }
    if (f > f_max) {
      f_max = f;
      i_max = i;
    }
  }
  ConvexShape out;
  // Counter-clockwise from the vertex of least cross(d, v) to the greatest: the side facing d.
  for (std::size_t i = i_min;; i = (i + 1) % s.n) {
    out.v[out.n++] = s.v[i] + d;
    if (i == i_max) break;
  }
  for (std::size_t i = i_max;; i = (i + 1) % s.n) {
    out.v[out.n++] = s.v[i];
    if (i == i_min) break;
  }
  return out;
}

/// True when the convex shape and the (possibly non-convex) polygon share a point.
inline bool intersects(const ConvexShape& s, const model::Polygon2& polygon) noexcept {
  const std::size_t np = polygon.size();
  for (std::size_t i = 0; i < s.n; ++i) {
    const Vector2& a = s.v[i];
    const Vector2& b = s.v[(i + 1) % s.n];
    for (std::size_t j = 0; j < np; ++j) {
      if (model::segments_intersect(a, b, polygon.vertex(j), polygon.vertex(j + 1))) return true;
    }
  }
  return (s.n > 0 && polygon.contains(s.v[0], 0.0)) || (np > 0 && s.contains(polygon.vertex(0)));
}

/// True when two convex shapes share a point (separating-axis test).
inline bool intersects(const ConvexShape& a, const ConvexShape& b) noexcept {
  auto separated_by_edges_of = [](const ConvexShape& p, const ConvexShape& q) {
    for (std::size_t i = 0; i < p.n; ++i) {
      const Vector2& a0 = p.v[i];
      const Vector2& a1 = p.v[(i + 1) % p.n];
      bool all_outside = true;
      for (std::size_t j = 0; j < q.n && all_outside; ++j) {
        all_outside = model::orientation(a0, a1, q.v[j]) < 0.0;
      }
      if (all_outside) return true;
    }
    return false;
  };
  return !separated_by_edges_of(a, b) && !separated_by_edges_of(b, a);
}

/// A convex polygon of at most 16 vertices, counter-clockwise: a configuration-space obstacle
/// (an obstacle grown by the reflected gripper shape, Minkowski sum).
struct ConvexRegion {
  std::array<Vector2, 16> v{};
  std::size_t n = 0;
  Aabb bounds;

  /// True when p is inside or on the boundary.
  bool contains(const Vector2& p) const noexcept {
    for (std::size_t i = 0; i < n; ++i) {
      if (model::orientation(v[i], v[(i + 1) % n], p) < 0.0) return false;
    }
    return n >= 3;
  }
  /// True when the closed segment [a, b] touches the region (Cyrus-Beck clipping).
  bool hits_segment(const Vector2& a, const Vector2& b) const noexcept {
    double t0 = 0.0, t1 = 1.0;
    const Vector2 d = b - a;
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2& e0 = v[i];
      const Vector2 e = v[(i + 1) % n] - e0;
      // Inside is orientation(e0, e0 + e, x) >= 0, i.e. cross(e, x - e0) >= 0.
      const double num = model::cross2(e, a - e0);  // value at t = 0
      const double den = model::cross2(e, d);       // change per unit t
      if (den == 0.0) {
        if (num < 0.0) return false;  // parallel and outside this edge
        continue;
      }
      const double t = -num / den;
      if (den > 0.0) {
        t0 = std::max(t0, t);  // entering
      } else {
        t1 = std::min(t1, t);  // leaving
      }
      if (t0 > t1) return false;
    }
    return n >= 3;
  }
};

/// Minkowski sum A ⊕ B of two convex counter-clockwise polygons (edge merge by angle).
template <typename PolyA, typename PolyB>
ConvexRegion minkowski_sum(const PolyA& a, std::size_t na, const PolyB& b,
                           std::size_t nb) noexcept {
  ConvexRegion out;
  if (na < 3 || nb < 3 || na + nb > out.v.size()) return out;
  auto lowest = [](const auto& poly, std::size_t n) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (poly[i].y() < poly[best].y() ||
          (poly[i].y() == poly[best].y() && poly[i].x() < poly[best].x())) {
        best = i;
      }
    }
    return best;
  };
  const std::size_t ia = lowest(a, na), ib = lowest(b, nb);
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    const Vector2 p = a[(ia + i) % na] + b[(ib + j) % nb];
    out.v[out.n++] = p;
    out.bounds.extend(p);
    const Vector2 ea = a[(ia + i + 1) % na] - a[(ia + i) % na];
    const Vector2 eb = b[(ib + j + 1) % nb] - b[(ib + j) % nb];
    const double c = model::cross2(ea, eb);
    if (j >= nb || (i < na && c > 0.0)) {
      ++i;
    } else if (i >= na || c < 0.0) {
      ++j;
    } else {
      ++i;
      ++j;
    }
    if (out.n >= out.v.size()) break;
  }
  return out;
}

// The DMG and its queries sum ConvexShape vertex arrays only: compiled once in footprint.cpp.
extern template ConvexRegion minkowski_sum(const std::array<Vector2, 8>&, std::size_t,
                                           const std::array<Vector2, 8>&, std::size_t) noexcept;

/// A polygon prepared for repeated tests against convex shapes: its bounding box and, when it is
/// convex with at most 8 vertices, a ConvexShape copy for the separating-axis test.
struct PreparedPolygon {
  model::Polygon2 polygon;
  Aabb bounds;
  ConvexShape convex;
  bool use_convex = false;

  PreparedPolygon() = default;
  /// Prepares `p`: its bounding box and, when it qualifies, its convex copy.
  explicit PreparedPolygon(model::Polygon2 p);
  /// True when the shape touches the polygon.
  bool touches(const ConvexShape& s, const Aabb& s_bounds) const noexcept {
    if (!s_bounds.overlaps(bounds)) return false;
    return use_convex ? intersects(s, convex) : intersects(s, polygon);
  }
};

/// The gripper's whole footprint (finger body and palm) at a grasp, grown by `clearance` [m] on
/// every side: what a holding gripper occupies, for ADDGRIPPEROBSTACLE of Algorithm 1.
std::array<model::Polygon2, 2> gripper_footprint(const model::GripperModel& g, const Vector2& p,
                                                 double theta, double clearance = 0.0);

/// Distance between a convex shape and a polygon's boundary when they do not intersect [m]
/// (0 when they do).
double distance(const ConvexShape& s, const model::Polygon2& polygon) noexcept;

}  // namespace wrench_balancing::planning
