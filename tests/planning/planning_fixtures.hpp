#pragma once
// Graphs shared by the planning tests (one test executable): each is built once, on first use,
// and reused by every suite, since a DMG build dominates the tests' time in a Debug build.

#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/planning/dmg.hpp>

namespace wrench_balancing::planning::testing {

/// The YuMi SmartGripper, the gripper of every planning test.
inline const model::GripperModel kGripper = model::GripperModel::yumi_smart_gripper();

/// The paper's 300 x 200 mm tray for the YuMi gripper at 1 cm resolution, 72 angle samples.
inline const Dmg& paper_tray_dmg_1cm() {
  static const Dmg dmg = [] {
    DmgOptions options;
    options.resolution = 0.01;
    return Dmg::build(model::TrayModel::paper_tray(), model::GripperModel::yumi_smart_gripper(),
                      options);
  }();
  return dmg;
}

/// Short name for the graph most tests plan on.
inline const Dmg& paper_dmg() { return paper_tray_dmg_1cm(); }

/// The paper tray with two 2 cm walls on the top face across the edge band at y = 0, from each
/// short end inwards: they cut the band into separate components.
inline model::TrayModel walled_paper_tray() {
  model::TrayModel tray = model::TrayModel::paper_tray();
  tray.features.push_back({"left wall",
                           model::Polygon2::rectangle(-0.15, -0.005, -0.09, 0.005, "left wall"),
                           model::TrayFace::kTop, 0.02});
  tray.features.push_back({"right wall",
                           model::Polygon2::rectangle(0.09, -0.005, 0.15, 0.005, "right wall"),
                           model::TrayFace::kTop, 0.02});
  return tray;
}

}  // namespace wrench_balancing::planning::testing
