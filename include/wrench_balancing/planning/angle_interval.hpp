#pragma once
/// @file
/// Closed arcs of approach angles on the circle [rad]: the A_n of a DMG node <p_n, A_n>. An arc
/// starts at `start` (wrapped to [0, 2 pi)) and runs counter-clockwise for `width` in [0, 2 pi];
/// width = 2 pi is the full circle. Arcs that pass through theta = 0 are ordinary arcs here (the
/// reference implementation split them in two). All tests use circular arithmetic.

#include <algorithm>
#include <array>
#include <cstddef>

#include <wrench_balancing/core/angles.hpp>

namespace wrench_balancing::planning {

/// A closed arc [start, start + width] of angles [rad], counter-clockwise.
struct AngleInterval {
  double start = 0.0;  ///< first angle of the arc, in [0, 2 pi) [rad]
  double width = 0.0;  ///< counter-clockwise extent, in [0, 2 pi] [rad]

  /// The arc [start, start + width]; `start` is wrapped, `width` clamped to [0, 2 pi].
  static AngleInterval from_start_width(double start, double width) noexcept {
    return AngleInterval{wrap_angle_positive(start), std::clamp(width, 0.0, kTwoPi)};
  }
  /// The arc from `first` counter-clockwise to `last` (may pass through 0).
  static AngleInterval from_endpoints(double first, double last) noexcept {
    return from_start_width(first, wrap_angle_positive(last - first));
  }
  static AngleInterval full() noexcept { return AngleInterval{0.0, kTwoPi}; }

  bool is_full(double tolerance = 1e-12) const noexcept { return width >= kTwoPi - tolerance; }
  /// Last angle of the arc, wrapped to [0, 2 pi).
  double end() const noexcept { return wrap_angle_positive(start + width); }
  /// The arc's middle angle, wrapped to [0, 2 pi).
  double middle() const noexcept { return wrap_angle_positive(start + 0.5 * width); }

  /// Counter-clockwise offset of `theta` from `start`, in [0, 2 pi).
  double offset_of(double theta) const noexcept { return wrap_angle_positive(theta - start); }

  /// True when theta lies on the arc (within `tolerance` [rad] of it).
  bool contains(double theta, double tolerance = 1e-9) const noexcept {
    if (is_full()) return true;
    const double d = offset_of(theta);
    return d <= width + tolerance || d >= kTwoPi - tolerance;
  }

  /// The angle of the arc closest to theta (theta itself when contained), in circular distance.
  double nearest(double theta) const noexcept {
    if (contains(theta, 0.0)) return theta;
    const double e = start + width;
    return angular_distance(theta, start) <= angular_distance(theta, e) ? start
                                                                        : wrap_angle_positive(e);
  }

  /// Circular distance from theta to the arc (0 when contained) [rad].
  double distance(double theta) const noexcept { return angular_distance(theta, nearest(theta)); }
};

/// The intersection of two arcs: up to two arcs (two when their ends overlap on both sides).
struct AngleIntervalIntersection {
  std::array<AngleInterval, 2> pieces{};
  std::size_t count = 0;
  bool empty() const noexcept { return count == 0; }
};

/// A ∩ B on the circle. Touching arcs give a zero-width piece.
AngleIntervalIntersection intersect(const AngleInterval& a, const AngleInterval& b) noexcept;

}  // namespace wrench_balancing::planning
