#pragma once
/// @file
/// From grasp points to DMG nodes: the start node of a gripper's current grasp (p, theta), and the
/// target node and angle for an optimiser output p* (Section III-C-1: the target angle is
/// redundant for balancing, so it is chosen to keep the gripper farthest from the tray's edge;
/// for a straight edge that is the edge normal).

#include <cmath>
#include <cstdint>
#include <limits>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/footprint.hpp>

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
  std::uint32_t node = 0;  ///< the node id
  double theta = 0.0;      ///< the grasp angle [rad] (in A_node)
  double clearance = 0.0;  ///< distance from the palm to the tray outline at theta [m]
};

/// The start node of a gripper holding the tray at `grasp`: the node at the nearest grid point
/// within `max_distance` [m] whose A_n contains grasp.theta within half an angle sample.
inline NodeGrasp locate_grasp(const Dmg& dmg, const Grasp& grasp, double max_distance) {
  NodeGrasp out;
  if (!grasp.p.allFinite() || !std::isfinite(grasp.theta) || !std::isfinite(max_distance)) {
    out.status = Status::kInvalidInput;
    return out;
  }
  const double tolerance = 0.5 * kTwoPi / static_cast<double>(dmg.options().angle_samples);
  std::uint32_t node = 0;
  if (!dmg.find_node(grasp.p, grasp.theta, max_distance, tolerance, node)) return out;
  out.status = Status::kOk;
  out.node = node;
  out.theta = wrap_angle(grasp.theta);
  out.clearance =
      distance(palm_shape(dmg.gripper(), dmg.node(node).p, grasp.theta), dmg.tray().outline);
  return out;
}

/// The target node for the optimiser's p* [m]: at the nearest graspable grid point within
/// `max_distance` [m], the sampled angle (over all of that point's nodes) that maximises the
/// distance between the palm and the tray outline; ties go to the angle closest to the inward
/// normal of the nearest outline edge.
inline NodeGrasp select_target(const Dmg& dmg, const Vector2& p_star, double max_distance) {
  NodeGrasp out;
  if (!p_star.allFinite() || !std::isfinite(max_distance)) {
    out.status = Status::kInvalidInput;
    return out;
  }
  const model::Polygon2& outline = dmg.tray().outline;
  const Vector2 inward = -outline.edge_outward_normal(outline.closest_edge(p_star));
  const double normal_angle = std::atan2(inward.y(), inward.x());
  const auto K = static_cast<std::uint32_t>(dmg.options().angle_samples);
  dmg.visit_grid_points_near(p_star, max_distance, [&](std::size_t g) {
    const auto [first, last] = dmg.nodes_at_grid_point(g);
    double best = -std::numeric_limits<double>::infinity();
    double best_tie = std::numeric_limits<double>::infinity();
    for (std::uint32_t n = first; n < last; ++n) {
      const DmgNode& node = dmg.node(n);
      for (std::uint32_t s = 0; s < node.samples.count; ++s) {
        const double theta = dmg.sample_angle((node.samples.first + s) % K);
        const double c = distance(palm_shape(dmg.gripper(), node.p, theta), outline);
        const double tie = angular_distance(theta, normal_angle);
        if (c > best + 1e-12 || (std::abs(c - best) <= 1e-12 && tie < best_tie)) {
          best = c;
          best_tie = tie;
          out.node = n;
          out.theta = wrap_angle(theta);
          out.clearance = c;
        }
      }
    }
    out.status = Status::kOk;
    return true;
  });
  return out;
}

}  // namespace wrench_balancing::planning
