#pragma once
/// @file
/// Closed forms for the 2x2 and 3x3 symmetric matrices of the filter and its checks: definiteness
/// by Sylvester's criterion, 2x2 eigen-decomposition, 2x2 solves. Exact, allocation-free, and
/// far cheaper to compile than Eigen's general decompositions (an Eigen::SelfAdjointEigenSolver
/// of a 2x2 matrix costs several seconds of compile time in every file that sees it).

#include <algorithm>
#include <cmath>

#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing {

/// True when A is finite and symmetric to a relative tolerance.
template <int N>
bool is_symmetric(const Eigen::Matrix<double, N, N>& A, double tolerance = 1e-12) noexcept {
  if (!A.allFinite()) return false;
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
  return (A - A.transpose()).cwiseAbs().maxCoeff() <= tolerance * scale;
}

/// True when A is symmetric positive definite: every leading principal minor is positive
/// (Sylvester's criterion).
inline bool is_positive_definite(const Matrix2& A) noexcept {
  return is_symmetric<2>(A) && A(0, 0) > 0.0 && A.determinant() > 0.0;
}
inline bool is_positive_definite(const Matrix3& A) noexcept {
  return is_symmetric<3>(A) && A(0, 0) > 0.0 &&
         A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) > 0.0 && A.determinant() > 0.0;
}

/// Eigen-decomposition of a symmetric 2x2 matrix: values ascending, vectors as unit columns.
struct SymmetricEigen2 {
  Vector2 values = Vector2::Zero();
  Matrix2 vectors = Matrix2::Identity();
};

inline SymmetricEigen2 symmetric_eigen(const Matrix2& A) noexcept {
  SymmetricEigen2 e;
  const double a = A(0, 0), b = 0.5 * (A(0, 1) + A(1, 0)), c = A(1, 1);
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  e.values = Vector2(mean - radius, mean + radius);
  // The larger value's eigenvector makes the angle phi with x: tan(2 phi) = 2b / (a - c).
  const double phi = 0.5 * std::atan2(2.0 * b, a - c);
  const Vector2 major(std::cos(phi), std::sin(phi));
  e.vectors.col(1) = major;
  e.vectors.col(0) = Vector2(-major.y(), major.x());
  return e;
}

/// True when the symmetric 2x2 matrix A is positive semi-definite.
inline bool is_positive_semidefinite(const Matrix2& A) noexcept {
  return is_symmetric<2>(A) && symmetric_eigen(A).values(0) >= 0.0;
}

/// The inverse of an invertible 2x2 matrix (adjugate over determinant).
inline Matrix2 inverse2(const Matrix2& A) noexcept {
  const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  Matrix2 inv;
  inv << A(1, 1), -A(0, 1), -A(1, 0), A(0, 0);
  return inv / det;
}

}  // namespace wrench_balancing
