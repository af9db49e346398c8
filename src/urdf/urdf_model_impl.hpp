#pragma once
// Private to src/urdf/: what UrdfModel holds, and conversions from urdfdom's types. Includes
// urdfdom, so it never goes into include/.

#include <string>

#include <urdf_model/model.h>
#include <urdf_model/pose.h>
#include <urdf_world/types.h>

#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/urdf/urdf_chain.hpp>

namespace wrench_balancing::urdf {

struct UrdfModel::Impl {
  ::urdf::ModelInterfaceSharedPtr model;  // never null
  std::string source;                     // file path or from_string's name
  std::string root_link;
};

namespace detail {

/// urdfdom's pose (position + unit quaternion) as a rigid transform.
inline RigidTransform to_transform(const ::urdf::Pose& pose) {
  RigidTransform X = RigidTransform::Identity();
  X.translation() = Vector3(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Quaternion(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

inline Vector3 to_vector(const ::urdf::Vector3& v) { return Vector3(v.x, v.y, v.z); }

}  // namespace detail
}  // namespace wrench_balancing::urdf
