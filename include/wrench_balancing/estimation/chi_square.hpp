#pragma once
/// @file
/// The chi-square distribution for 1, 2 and 3 degrees of freedom (the sizes the COM filter's
/// gate and change detector need): closed-form survival function and its inverse by bisection.
/// Header-only, no allocation.

#include <cmath>

#include <wrench_balancing/core/angles.hpp>

namespace wrench_balancing::estimation {

/// P(X > x) for X ~ chi-square with `dof` in {1, 2, 3} degrees of freedom; NaN for other dof.
inline double chi_square_survival(double x, int dof) noexcept {
  if (!(x > 0.0)) return 1.0;
  switch (dof) {
    case 1:
      return std::erfc(std::sqrt(0.5 * x));
    case 2:
      return std::exp(-0.5 * x);
    case 3:
      return std::erfc(std::sqrt(0.5 * x)) + std::sqrt(2.0 * x / kPi) * std::exp(-0.5 * x);
    default:
      return std::nan("");
  }
}

/// The x with P(X > x) = `tail_probability` for X ~ chi-square(dof), dof in {1, 2, 3}.
/// `tail_probability` in (0, 1); NaN outside. Bisection to 1e-12 relative.
inline double chi_square_upper_quantile(double tail_probability, int dof) noexcept {
  if (!(tail_probability > 0.0 && tail_probability < 1.0) || dof < 1 || dof > 3) {
    return std::nan("");
  }
  double lo = 0.0;
  double hi = 1.0;
  while (chi_square_survival(hi, dof) > tail_probability) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (chi_square_survival(mid, dof) > tail_probability) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace wrench_balancing::estimation
