#pragma once
/// @file
/// From grasp points to DMG nodes: the start node of a gripper's current grasp (p, theta), and the
/// target node and angle for an optimiser output p* (Section III-C-1: the target angle is
/// redundant for balancing, so it is chosen to keep the gripper farthest from the tray's edge;
/// for a straight edge that is the edge normal).

#include <cstdint>
#include <vector>

#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/node_mask.hpp>
#include <wrench_balancing/planning/obstacles.hpp>

namespace wrench_balancing::planning {

/// A grasp in the tray plane: contact point p [m] and approach angle theta [rad].
struct Grasp {
  Vector2 p = Vector2::Zero();
  double theta = 0.0;
};

/// A grasp resolved to a DMG node. Data meaningful only when status == Status::kOk.
struct NodeGrasp {
  /// kOk; kInvalidInput (NaN/Inf input); kInfeasible (no node near p allows the angle / p is not
  /// graspable within the search distance).
  Status status = Status::kInfeasible;
  /// True when status is kOk: the data is valid (core/status.hpp).
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(status); }
  std::uint32_t node = 0;  ///< the node id
  double theta = 0.0;      ///< the grasp angle [rad] (in A_node)
  double clearance = 0.0;  ///< distance from the palm to the tray outline at theta [m]
};

/// The start node of a gripper holding the tray at `grasp`: the node at the nearest grid point
/// within `max_distance` [m] whose A_n contains grasp.theta within half an angle sample.
NodeGrasp locate_grasp(const Dmg& dmg, const Grasp& grasp, double max_distance);

/// The target node for the optimiser's p* [m]: at the nearest graspable grid point within
/// `max_distance` [m], the sampled angle (over all of that point's nodes) that maximises the
/// distance between the palm and the tray outline; ties go to the angle closest to the inward
/// normal of the nearest outline edge. Nodes set in `forbidden` (e.g. where the arm cannot
/// reach, motion/reach_map.hpp) are skipped, and so are grid points with no other node; null
/// allows every node. With `angles` (one per node, e.g. the angle at which the arm is known to
/// reach it), the chosen node's angle is angles[node] instead of the clearance-maximising one.
/// `forbidden` and `angles` must cover the DMG's nodes. With `objects`, an angle at which the
/// finger body or palm touches one is never chosen (Problem 1 does not know the objects, so p*
/// may lie where no gripper fits: the target is then the nearest grid point where one does).
NodeGrasp select_target(const Dmg& dmg, const Vector2& p_star, double max_distance,
                        const NodeMask* forbidden = nullptr,
                        const std::vector<double>* angles = nullptr,
                        const ObstacleSet* objects = nullptr);

}  // namespace wrench_balancing::planning
