#pragma once
/// @file
/// A spatial force: force [N] and torque [N m], as the 6-vector [force; torque].

#include <wrench_balancing/core/math.hpp>
#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing {

/// A wrench F = [f; tau]. The type does not store its application point or frame: the name of a
/// variable says them (F_G1_T: wrench applied at G1, expressed in T), see docs/conventions.md.
class Wrench {
 public:
  Wrench() noexcept : force_(Vector3::Zero()), torque_(Vector3::Zero()) {}
  Wrench(const Vector3& force, const Vector3& torque) noexcept : force_(force), torque_(torque) {}

  /// From the 6-vector [fx fy fz tx ty tz].
  static Wrench from_vector(const Vector6& v) noexcept { return Wrench(v.head<3>(), v.tail<3>()); }
  static Wrench zero() noexcept { return Wrench(); }

  const Vector3& force() const noexcept { return force_; }
  const Vector3& torque() const noexcept { return torque_; }
  Vector3& force() noexcept { return force_; }
  Vector3& torque() noexcept { return torque_; }

  /// The 6-vector [force; torque].
  Vector6 vector() const noexcept {
    Vector6 v;
    v << force_, torque_;
    return v;
  }

  /// The same wrench about another point: tau_Q = tau_P + (p_P - p_Q) x f, with both points
  /// expressed in the wrench's frame. `p_PQ` is the vector from the current point P to Q.
  Wrench shifted(const Vector3& p_PQ) const noexcept {
    return Wrench(force_, torque_ - p_PQ.cross(force_));
  }

  /// The same wrench expressed in frame A, given R_AF (orientation of its current frame F in A).
  Wrench rotated(const RotationMatrix& R_AF) const noexcept {
    return Wrench(R_AF * force_, R_AF * torque_);
  }

  bool all_finite() const noexcept { return force_.allFinite() && torque_.allFinite(); }

  Wrench operator+(const Wrench& other) const noexcept {
    return Wrench(force_ + other.force_, torque_ + other.torque_);
  }
  Wrench operator-(const Wrench& other) const noexcept {
    return Wrench(force_ - other.force_, torque_ - other.torque_);
  }
  Wrench operator-() const noexcept { return Wrench(-force_, -torque_); }
  Wrench operator*(double s) const noexcept { return Wrench(s * force_, s * torque_); }

 private:
  Vector3 force_;
  Vector3 torque_;
};

inline Wrench operator*(double s, const Wrench& w) noexcept { return w * s; }

}  // namespace wrench_balancing
