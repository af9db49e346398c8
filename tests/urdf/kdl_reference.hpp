#pragma once
// An independent forward kinematics for the URDF tests: a KDL chain built directly from
// urdfdom's parsed model (there is no kdl_parser without ROS), composed the way KDL composes a
// URDF joint (Segment(child, Joint(origin.p, origin.M * axis, RotAxis), origin)): no frame is
// re-expressed and fixed joints stay as segments, so it shares nothing with src/urdf/ beyond
// urdfdom's parse.

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::urdf::test {

inline KDL::Frame to_kdl(const ::urdf::Pose& pose) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
      KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

inline RigidTransform from_kdl(const KDL::Frame& F) {
  RigidTransform X = RigidTransform::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

/// urdfdom's model of a URDF file (throws std::runtime_error when it does not parse).
inline ::urdf::ModelInterfaceSharedPtr parse_urdf_file(const std::string& path) {
  ::urdf::ModelInterfaceSharedPtr model = ::urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error("urdfdom could not parse " + path);
  return model;
}

/// KDL chain from base_link down to tip_link: one segment per URDF joint (fixed ones included).
class KdlChain {
 public:
  KdlChain(const ::urdf::ModelInterface& model, const std::string& base_link,
           const std::string& tip_link) {
    std::vector<::urdf::JointConstSharedPtr> up;
    for (::urdf::LinkConstSharedPtr l = model.getLink(tip_link); l && l->name != base_link;
         l = l->getParent()) {
      if (!l->parent_joint) throw std::runtime_error(tip_link + " is not below " + base_link);
      up.push_back(l->parent_joint);
    }
    for (auto it = up.rbegin(); it != up.rend(); ++it) {
      const ::urdf::Joint& j = **it;
      const KDL::Frame F = to_kdl(j.parent_to_joint_origin_transform);
      if (j.type == ::urdf::Joint::FIXED) {
        chain_.addSegment(KDL::Segment(j.child_link_name, KDL::Joint(j.name, KDL::Joint::None), F));
      } else if (j.type == ::urdf::Joint::REVOLUTE || j.type == ::urdf::Joint::CONTINUOUS) {
        const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
        chain_.addSegment(KDL::Segment(
            j.child_link_name, KDL::Joint(j.name, F.p, F.M * axis, KDL::Joint::RotAxis), F));
      } else {
        throw std::runtime_error("KdlChain: unsupported joint " + j.name);
      }
    }
    solver_ = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain_);
  }

  unsigned joints() const { return chain_.getNrOfJoints(); }

  /// Pose of the tip link in the base link at joint positions q (moving joints in order).
  RigidTransform tip_pose(const Eigen::VectorXd& q) const {
    KDL::JntArray jq(chain_.getNrOfJoints());
    for (unsigned i = 0; i < jq.rows(); ++i) jq(i) = q[static_cast<Eigen::Index>(i)];
    KDL::Frame F;
    if (solver_->JntToCart(jq, F) < 0) throw std::runtime_error("KDL FK failed");
    return from_kdl(F);
  }

 private:
  KDL::Chain chain_;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> solver_;
};

/// Largest position [m] and rotation-angle [rad] differences between two poses.
struct PoseError {
  double position = 0.0;
  double rotation = 0.0;
  void take_max(const RigidTransform& A, const RigidTransform& B) {
    position = std::max(position, (A.translation() - B.translation()).norm());
    rotation = std::max(rotation, Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle());
  }
};

}  // namespace wrench_balancing::urdf::test
