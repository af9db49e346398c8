#include <wrench_balancing/planning/dmg.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <wrench_balancing/core/angles.hpp>

#include "planning/planning_fixtures.hpp"

namespace wrench_balancing::planning {
namespace {

using testing::kGripper;

// The paper tray at 10 mm (the tests run in Debug and under sanitizers; the default is 5 mm).
using testing::paper_dmg;

double depth(const model::TrayModel& tray, const Vector2& p) {
  return -tray.outline.signed_distance(p);
}

std::vector<std::uint32_t> nodes_at(const Dmg& dmg, const Vector2& p) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t n = 0; n < dmg.num_nodes(); ++n) {
    if ((dmg.node(n).p - p).norm() < 1e-9) out.push_back(n);
  }
  return out;
}

TEST(Dmg, NodesFormABandNoDeeperThanTheFingerReaches) {
  const Dmg& dmg = paper_dmg();
  const model::TrayModel tray = model::TrayModel::paper_tray();
  ASSERT_GT(dmg.num_nodes(), 300u);
  double max_depth = 0.0;
  // The palm's front (the finger joints) lies finger_length - tip_beyond_tcp behind the contact.
  const double reach = kGripper.finger_length - kGripper.tip_beyond_tcp;
  for (const DmgNode& n : dmg.nodes()) max_depth = std::max(max_depth, depth(tray, n.p));
  EXPECT_LE(max_depth, reach);
  EXPECT_GT(max_depth, reach - dmg.options().resolution);
  // Every grid point shallower than the reach has a node (straight approach fits).
  for (std::size_t j = 0; j < dmg.grid_ny(); ++j) {
    for (std::size_t i = 0; i < dmg.grid_nx(); ++i) {
      const Vector2 p = dmg.grid_position(i, j);
      const auto [first, last] = dmg.nodes_at_grid_point(j * dmg.grid_nx() + i);
      if (depth(tray, p) < reach - 1e-3) {
        EXPECT_GT(last, first) << p.transpose();
      }
      if (depth(tray, p) > reach) {
        EXPECT_EQ(last, first) << p.transpose();
      }
    }
  }
}

TEST(Dmg, MidEdgeAngleSetMatchesTheClosedForm) {
  // At the middle of the bottom edge (y = -0.1) at depth d the palm clears the tray exactly when
  // D sin(theta) - palm_width / 2 |cos(theta)| > d, with the palm's front D = finger_length -
  // tip_beyond_tcp behind the contact.
  const Dmg& dmg = paper_dmg();
  const std::uint32_t K = static_cast<std::uint32_t>(dmg.options().angle_samples);
  int checked = 0;
  for (const DmgNode& n : dmg.nodes()) {
    if (std::abs(n.p.x() - 0.005) > 1e-9 || n.p.y() > -0.05) continue;
    const double d = n.p.y() + 0.1;
    for (std::uint32_t k = 0; k < K; ++k) {
      const double t = dmg.sample_angle(k);
      const bool expected = (kGripper.finger_length - kGripper.tip_beyond_tcp) * std::sin(t) -
                                0.5 * kGripper.palm_width * std::abs(std::cos(t)) >
                            d;
      const bool got = (k + K - n.samples.first) % K < n.samples.count;
      EXPECT_EQ(got, expected) << "p = " << n.p.transpose() << ", theta = " << rad_to_deg(t);
    }
    EXPECT_EQ(nodes_at(dmg, n.p).size(), 1u);
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(Dmg, CornersHaveWiderOrSplitAngleSets) {
  const Dmg& dmg = paper_dmg();
  // Same depth (5 mm) from the bottom edge: at the corner the palm may also leave sideways.
  const auto corner = nodes_at(dmg, Vector2(-0.145, -0.095));
  const auto middle = nodes_at(dmg, Vector2(0.005, -0.095));
  ASSERT_EQ(corner.size(), 1u);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_GT(dmg.node(corner[0]).angles.width, dmg.node(middle[0]).angles.width + deg_to_rad(45));
  // Deeper near a corner, approaches from the two edges are separate intervals (two nodes).
  std::size_t split_points = 0, split_mid_edge = 0;
  std::map<std::uint32_t, int> per_point;
  for (const DmgNode& n : dmg.nodes()) ++per_point[n.grid_point];
  for (const auto& [g, count] : per_point) {
    if (count < 2) continue;
    const Vector2 p = dmg.node(dmg.nodes_at_grid_point(g).first).p;
    ++split_points;
    if (std::abs(p.x()) < 0.08 && std::abs(p.y()) < 0.03) ++split_mid_edge;
    EXPECT_GT(std::abs(p.x()), 0.09) << p.transpose();  // only near the corners
    EXPECT_GT(std::abs(p.y()), 0.04) << p.transpose();
  }
  EXPECT_GE(split_points, 4u);
  EXPECT_EQ(split_mid_edge, 0u);
}

TEST(Dmg, RespectsTheTraySymmetry) {
  const Dmg& dmg = paper_dmg();
  const std::uint32_t K = static_cast<std::uint32_t>(dmg.options().angle_samples);
  ASSERT_EQ(K % 2, 0u);
  std::map<std::pair<long, long>, std::vector<SampleRun>> by_point;
  auto key = [](const Vector2& p) {
    return std::pair<long, long>{std::lround(p.x() * 1e5), std::lround(p.y() * 1e5)};
  };
  for (const DmgNode& n : dmg.nodes()) by_point[key(n.p)].push_back(n.samples);
  auto has = [&](const Vector2& p, std::uint32_t first, std::uint32_t count) {
    for (const SampleRun& r : by_point[key(p)]) {
      if (r.count == count && (count == K || r.first == first)) return true;
    }
    return false;
  };
  for (const DmgNode& n : dmg.nodes()) {
    const std::uint32_t last = n.samples.first + n.samples.count - 1;
    // Mirror x -> -x: theta -> pi - theta. Mirror y -> -y: theta -> -theta.
    EXPECT_TRUE(has(Vector2(-n.p.x(), n.p.y()), (K / 2 + 2 * K - last) % K, n.samples.count))
        << n.p.transpose();
    EXPECT_TRUE(has(Vector2(n.p.x(), -n.p.y()), (2 * K - last) % K, n.samples.count))
        << n.p.transpose();
  }
}

TEST(Dmg, IntervalsThroughZeroAreOneNode) {
  // The left edge's inward normal is theta = 0: its angle sets straddle 0 deg.
  const Dmg& dmg = paper_dmg();
  int wrapping = 0;
  for (const DmgNode& n : dmg.nodes()) {
    if (std::abs(n.p.y()) > 0.04 || n.p.x() > -0.11) continue;
    ASSERT_EQ(nodes_at(dmg, n.p).size(), 1u) << n.p.transpose();
    EXPECT_TRUE(n.angles.contains(deg_to_rad(355.0)) || n.angles.width < deg_to_rad(10.0));
    EXPECT_TRUE(n.angles.contains(0.0));
    EXPECT_TRUE(n.angles.contains(deg_to_rad(-5.0)) || n.angles.width < deg_to_rad(10.0));
    EXPECT_NEAR(angular_distance(n.angles.middle(), 0.0), 0.0, 1e-9);
    if (n.angles.start > kPi) ++wrapping;
  }
  EXPECT_GT(wrapping, 20);
}

TEST(Dmg, BottomFeatureRemovesNodesForTheOppositeFinger) {
  model::TrayModel tray = model::TrayModel::paper_tray();
  // Off-grid coordinates, so no finger merely touches the foot's boundary.
  const model::Polygon2 foot = model::Polygon2::rectangle(-0.0213, -0.1, 0.0187, -0.0913, "foot");
  tray.features.push_back({"foot", foot, model::TrayFace::kBottom, 0.01});
  DmgOptions options;
  options.resolution = 0.01;
  const Dmg& plain = paper_dmg();
  const Dmg footed = Dmg::build(tray, kGripper, options);
  const std::uint32_t K = static_cast<std::uint32_t>(options.angle_samples);
  const Aabb foot_box = aabb_of(foot);
  auto count_configurations = [&](const Dmg& dmg, std::size_t& over_foot) {
    std::size_t total = 0;
    over_foot = 0;
    for (const DmgNode& n : dmg.nodes()) {
      for (std::uint32_t s = 0; s < n.samples.count; ++s) {
        const double t = dmg.sample_angle((n.samples.first + s) % K);
        ++total;
        // Cheap reject first: a finger whose box misses the foot's box cannot touch it.
        Aabb finger_box = finger_shape(kGripper, n.p, Vector2(std::cos(t), std::sin(t))).bounds();
        finger_box.lo -= Vector2::Constant(1e-9);  // margin for the two constructions' rounding
        finger_box.hi += Vector2::Constant(1e-9);
        if (!finger_box.overlaps(foot_box)) continue;
        if (gripper_footprint(kGripper, n.p, t)[0].intersects(foot)) ++over_foot;
      }
    }
    return total;
  };
  std::size_t plain_over = 0, footed_over = 0;
  const std::size_t plain_total = count_configurations(plain, plain_over);
  const std::size_t footed_total = count_configurations(footed, footed_over);
  EXPECT_GT(plain_over, 50u);  // without the foot, many fingers lie where it would be
  EXPECT_EQ(footed_over, 0u);  // with it, the opposite finger never does
  EXPECT_EQ(footed_total, plain_total - plain_over);
  // Directly behind the foot the straight approach is gone.
  EXPECT_FALSE(footed.configuration_feasible(Vector2(0.0, -0.08), kPi / 2));
  EXPECT_TRUE(plain.configuration_feasible(Vector2(0.0, -0.08), kPi / 2));
  // A foot on the top face blocks the top finger in the same places.
  tray.features.back().face = model::TrayFace::kTop;
  const Dmg top = Dmg::build(tray, kGripper, options);
  EXPECT_EQ(top.num_nodes(), footed.num_nodes());
}

TEST(Dmg, PointsWithoutFeasibleAngleHaveNoNode) {
  // A hole in the band: no contact there.
  model::TrayModel tray = model::TrayModel::paper_tray();
  tray.holes.push_back(model::Polygon2::rectangle(-0.02, -0.09, 0.02, -0.07, "hole"));
  DmgOptions options;
  options.resolution = 0.01;
  const Dmg holed = Dmg::build(tray, kGripper, options);
  for (const DmgNode& n : holed.nodes()) {
    EXPECT_FALSE(tray.holes[0].contains(n.p)) << n.p.transpose();
  }
  EXPECT_FALSE(holed.configuration_feasible(Vector2(0.0, 0.0), 0.0));  // too deep
  // A tray thicker than the gripper opens: nothing is graspable.
  model::TrayModel thick = model::TrayModel::paper_tray();
  thick.thickness = kGripper.max_opening + 0.001;
  const Dmg none = Dmg::build(thick, kGripper, options);
  EXPECT_EQ(none.num_nodes(), 0u);
  EXPECT_EQ(none.num_edges(), 0u);
  EXPECT_EQ(none.num_components(), 0u);
}

TEST(Dmg, EdgesJoinNeighboursWithFeasibleSlides) {
  DmgOptions options;
  options.resolution = 0.01;
  options.angle_samples = 36;
  const Dmg dmg = Dmg::build(model::TrayModel::paper_tray(), kGripper, options);
  ASSERT_GT(dmg.num_edges(), 100u);
  EXPECT_EQ(dmg.num_arcs(), 2 * dmg.num_edges());
  const std::uint32_t K = 36;
  for (const DmgEdge& e : dmg.edges()) {
    const DmgNode& a = dmg.node(e.a);
    const DmgNode& b = dmg.node(e.b);
    ASSERT_LT(e.a, e.b);
    EXPECT_LE(e.length, options.resolution * std::sqrt(2.0) + 1e-12);
    EXPECT_NEAR(e.length, (a.p - b.p).norm(), 1e-15);
    EXPECT_GT(e.samples.count, 0u);
    for (std::uint32_t s = 0; s < e.samples.count; ++s) {
      const std::uint32_t k = (e.samples.first + s) % K;
      const double t = dmg.sample_angle(k);
      EXPECT_TRUE(a.angles.contains(t) && b.angles.contains(t));
      for (double f : {0.0, 0.3, 0.7, 1.0}) {
        EXPECT_TRUE(dmg.configuration_feasible(a.p + f * (b.p - a.p), t));
      }
    }
  }
  // Every arc's head is reachable back (undirected).
  for (std::uint32_t n = 0; n < dmg.num_nodes(); ++n) {
    for (std::uint32_t arc = dmg.arc_begin(n); arc < dmg.arc_begin(n + 1); ++arc) {
      const DmgEdge& e = dmg.edge(dmg.arc_edge(arc));
      EXPECT_TRUE((e.a == n && e.b == dmg.arc_head(arc)) || (e.b == n && e.a == dmg.arc_head(arc)));
    }
  }
}

TEST(Dmg, WallsAcrossTheBandSplitItIntoComponentsWithStableIds) {
  const model::TrayModel tray = testing::walled_paper_tray();
  DmgOptions options;
  options.resolution = 0.01;
  const Dmg a = Dmg::build(tray, kGripper, options);
  const Dmg b = Dmg::build(tray, kGripper, options);
  ASSERT_EQ(a.num_components(), 2u);
  EXPECT_EQ(a.node(0).component, 0u);
  for (const DmgNode& n : a.nodes()) {
    EXPECT_EQ(n.component, n.p.y() < 0.0 ? 0u : 1u) << n.p.transpose();  // bottom half first
  }
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  for (std::uint32_t n = 0; n < a.num_nodes(); ++n) {
    EXPECT_EQ(a.node(n).p, b.node(n).p);
    EXPECT_EQ(a.node(n).samples.first, b.node(n).samples.first);
  }
  EXPECT_EQ(a.component_sizes()[0], a.component_sizes()[1]);  // the tray's symmetry
}

/// True when some point of the segment [a, b] (sampled every 0.1 mm) lies in the open
/// axis-aligned box (lo, hi).
bool segment_enters_box(const Vector2& a, const Vector2& b, const Vector2& lo, const Vector2& hi) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 1e-4)));
  for (int i = 0; i <= n; ++i) {
    const Vector2 q = a + (static_cast<double>(i) / n) * (b - a);
    if (q.x() > lo.x() && q.x() < hi.x() && q.y() > lo.y() && q.y() < hi.y()) return true;
  }
  return false;
}

/// The edge between the nodes at grid points p and q (any run), or nullptr.
const DmgEdge* edge_between_points(const Dmg& dmg, const Vector2& p, const Vector2& q) {
  for (const DmgEdge& e : dmg.edges()) {
    const Vector2& a = dmg.node(e.a).p;
    const Vector2& b = dmg.node(e.b).p;
    if (((a - p).norm() < 1e-9 && (b - q).norm() < 1e-9) ||
        ((a - q).norm() < 1e-9 && (b - p).norm() < 1e-9)) {
      return &e;
    }
  }
  return nullptr;
}

DmgOptions centimetre_grid() {
  DmgOptions options;
  options.resolution = 0.01;
  return options;
}

TEST(Dmg, NoEdgeCutsAcrossAHoleBetweenGridPoints) {
  // A 4 mm square hole at (0, -0.09), in the middle of four grid points of the 10 mm grid
  // (x = +-0.005, y = -0.095 and -0.085): no grid point is in it, the four axis-aligned edges
  // around it pass 3 mm from it, and both diagonals run through its centre.
  model::TrayModel tray = model::TrayModel::paper_tray();
  tray.holes.push_back(model::Polygon2::rectangle(-0.002, -0.092, 0.002, -0.088, "hole"));
  const Dmg dmg = Dmg::build(tray, kGripper, centimetre_grid());
  const Vector2 lo(-0.002, -0.092), hi(0.002, -0.088);
  for (const DmgEdge& e : dmg.edges()) {
    EXPECT_FALSE(segment_enters_box(dmg.node(e.a).p, dmg.node(e.b).p, lo, hi))
        << dmg.node(e.a).p.transpose() << " -> " << dmg.node(e.b).p.transpose();
  }
  // The band stays connected around the hole.
  EXPECT_NE(edge_between_points(dmg, Vector2(-0.005, -0.095), Vector2(0.005, -0.095)), nullptr);
  EXPECT_NE(edge_between_points(dmg, Vector2(-0.005, -0.085), Vector2(0.005, -0.085)), nullptr);
  EXPECT_EQ(edge_between_points(dmg, Vector2(-0.005, -0.095), Vector2(0.005, -0.085)), nullptr);
}

TEST(Dmg, NoEdgeCutsAcrossANotchInTheOutline) {
  // A slot 2 mm wide and 30 mm deep cut into the -y edge at x = 0, between the grid columns
  // x = +-0.005: a slide across it below y = -0.07 would take the contact off the tray.
  model::TrayModel tray;
  tray.outline = model::Polygon2({{-0.15, -0.10},
                                  {-0.001, -0.10},
                                  {-0.001, -0.07},
                                  {0.001, -0.07},
                                  {0.001, -0.10},
                                  {0.15, -0.10},
                                  {0.15, 0.10},
                                  {-0.15, 0.10}},
                                 "slotted tray");
  const Dmg dmg = Dmg::build(tray, kGripper, centimetre_grid());
  const Vector2 lo(-0.001, -0.10), hi(0.001, -0.07);
  for (const DmgEdge& e : dmg.edges()) {
    EXPECT_FALSE(segment_enters_box(dmg.node(e.a).p, dmg.node(e.b).p, lo, hi))
        << dmg.node(e.a).p.transpose() << " -> " << dmg.node(e.b).p.transpose();
  }
  // Nodes on both sides of the slot, and the slide across it above the slot's end.
  EXPECT_FALSE(nodes_at(dmg, Vector2(-0.005, -0.085)).empty());
  EXPECT_FALSE(nodes_at(dmg, Vector2(0.005, -0.085)).empty());
  EXPECT_NE(edge_between_points(dmg, Vector2(-0.005, -0.065), Vector2(0.005, -0.065)), nullptr);
}

TEST(Dmg, RejectsBadOptionsNamingTheField) {
  DmgOptions options;
  options.resolution = -1.0;
  try {
    Dmg::build(model::TrayModel::paper_tray(), kGripper, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("resolution = -1"), std::string::npos) << e.what();
  }
  options = DmgOptions{};
  options.angle_samples = 2;
  EXPECT_THROW(Dmg::build(model::TrayModel::paper_tray(), kGripper, options),
               std::invalid_argument);
}

TEST(GraspableBand, RectanglePiecesAreConvexTrapezoidsCoveringTheBand) {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const auto pieces = graspable_band_pieces(tray, kGripper);
  ASSERT_EQ(pieces.size(), 4u);
  double area = 0.0;
  for (const auto& p : pieces) {
    EXPECT_TRUE(p.is_convex());
    area += p.area();
  }
  // Band area: outer rectangle minus the inner one inset by the deepest grasp.
  const double L = kGripper.finger_length - kGripper.tip_beyond_tcp;
  EXPECT_NEAR(area, 0.3 * 0.2 - (0.3 - 2 * L) * (0.2 - 2 * L), 1e-12);
  // Every DMG node lies in some piece.
  for (const DmgNode& n : paper_dmg().nodes()) {
    bool inside = false;
    for (const auto& p : pieces) inside = inside || p.contains(n.p, 1e-12);
    EXPECT_TRUE(inside) << n.p.transpose();
  }
}

}  // namespace
}  // namespace wrench_balancing::planning
