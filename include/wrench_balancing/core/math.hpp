#pragma once
/// @file
/// Small numerical helpers: skew-symmetric matrices, finiteness checks.

#include <cmath>

#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing {

/// S(a), the skew-symmetric matrix with S(a) b = a x b (the paper's S(.) in eq. 13).
inline Matrix3 skew(const Vector3& a) noexcept {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

/// True when every coefficient is finite (no NaN, no Inf).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.allFinite();
}

/// True when the scalar is finite.
inline bool is_finite(double x) noexcept { return std::isfinite(x); }

}  // namespace wrench_balancing
