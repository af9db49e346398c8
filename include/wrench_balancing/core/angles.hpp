#pragma once
/// @file
/// Circular arithmetic on angles [rad]. Angles on a circle are never compared raw.

#include <cmath>

namespace wrench_balancing {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Wraps an angle to [-pi, pi).
inline double wrap_angle(double angle) noexcept {
  double a = std::fmod(angle + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

/// Wraps an angle to [0, 2 pi).
inline double wrap_angle_positive(double angle) noexcept {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a;
}

/// Signed shortest rotation from `from` to `to`, in [-pi, pi).
inline double angle_difference(double to, double from) noexcept { return wrap_angle(to - from); }

/// Unsigned circular distance between two angles, in [0, pi].
inline double angular_distance(double a, double b) noexcept {
  return std::abs(angle_difference(a, b));
}

inline constexpr double deg_to_rad(double deg) noexcept { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) noexcept { return rad * 180.0 / kPi; }

}  // namespace wrench_balancing
