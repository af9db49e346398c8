#pragma once
/// @file
/// Top view of a DMG as an SVG picture (tray frame T, x right, y up): the tray outline, holes,
/// features (top face filled, bottom face dashed), objects, the DMG nodes coloured by connected
/// component with a tick along each node's middle approach angle, and optionally a plan of
/// Algorithm 1 (each gripper's path, its start and goal footprints, the targets p*).

#include <string>
#include <vector>

#include <wrench_balancing/io/svg.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/planning/dmg.hpp>
#include <wrench_balancing/planning/in_hand_planner.hpp>

namespace wrench_balancing::io {

/// Options of render_dmg_svg().
struct DmgSvgOptions {
  double width_px = 900.0;
  bool angle_ticks = true;  ///< a short line from each node toward its palm (middle of A_n)
  std::string title;        ///< drawn at the top when not empty
};

/// Draws the DMG; `objects`, `problem` and `plan` may be null. Not for real-time use.
SvgDocument render_dmg_svg(const planning::Dmg& dmg,
                           const std::vector<model::PlacedObject>* objects = nullptr,
                           const planning::InHandProblem* problem = nullptr,
                           const planning::InHandPlan* plan = nullptr,
                           const DmgSvgOptions& options = {});

}  // namespace wrench_balancing::io
