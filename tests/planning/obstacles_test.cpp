#include <wrench_balancing/planning/obstacles.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <wrench_balancing/core/angles.hpp>

namespace wrench_balancing::planning {
namespace {

/// Distance of p from the closed polygon (0 inside).
double distance_from(const model::Polygon2& poly, const Vector2& p) {
  return poly.contains(p, 0.0) ? 0.0 : poly.distance_to_boundary(p);
}

/// Checks grown = grown_hull(poly, c): convex, holds every point within c of poly (sampled on
/// circles of radius c round the vertices and on the edges moved out by c), and no vertex of it
/// is farther than sqrt(2) c from poly.
void expect_grown_by(const model::Polygon2& poly, const model::Polygon2& grown, double c) {
  EXPECT_TRUE(grown.is_convex());
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2 a = poly.vertex(i), b = poly.vertex(i + 1);
    for (int k = 0; k < 72; ++k) {
      const double t = kTwoPi * k / 72.0;
      EXPECT_TRUE(grown.contains(a + 0.999 * c * Vector2(std::cos(t), std::sin(t)), 0.0))
          << "vertex " << i << " angle " << k;
    }
    const Vector2 e = (b - a).normalized();
    const Vector2 out(e.y(), -e.x());  // outward for a counter-clockwise polygon
    for (int k = 0; k <= 20; ++k) {
      const Vector2 q = a + (k / 20.0) * (b - a) + 0.999 * c * out;
      EXPECT_TRUE(grown.contains(q, 0.0)) << "edge " << i << " point " << k;
    }
  }
  for (const Vector2& v : grown.vertices()) {
    EXPECT_LE(distance_from(poly, v), std::sqrt(2.0) * c + 1e-12) << v.transpose();
  }
}

TEST(GrownHull, ABoxGrowsByTheClearanceOnEverySide) {
  const model::Polygon2 box =
      model::Polygon2::oriented_rectangle(Vector2(0.02, -0.01), 0.04, 0.02, 0.3, "box");
  const model::Polygon2 grown = grown_hull(box, 0.003);
  EXPECT_EQ(grown.size(), 4u);  // right-angled corners: one mitre each
  expect_grown_by(box, grown, 0.003);
  // The mitred box: (0.04 + 2c) x (0.02 + 2c).
  EXPECT_NEAR(grown.area(), 0.046 * 0.026, 1e-12);
}

TEST(GrownHull, SharpCornersGetTwoMitres) {
  // A thin triangle: its corners turn by more than 90 degrees.
  const model::Polygon2 spike({{0.0, 0.0}, {0.08, 0.01}, {0.0, 0.02}}, "spike");
  const model::Polygon2 grown = grown_hull(spike, 0.002);
  EXPECT_GT(grown.size(), 3u);
  expect_grown_by(spike, grown, 0.002);
}

TEST(GrownHull, ANonConvexFootprintIsCoveredByItsGrownHull) {
  const model::Polygon2 ell(
      {{0.0, 0.0}, {0.04, 0.0}, {0.04, 0.01}, {0.01, 0.01}, {0.01, 0.04}, {0.0, 0.04}}, "L");
  const model::Polygon2 grown = grown_hull(ell, 0.002);
  expect_grown_by(ell, grown, 0.002);
  EXPECT_TRUE(grown.contains(Vector2(0.02, 0.02), 0.0));  // the hull fills the notch
}

TEST(GrownHull, ObjectsGetTheClearanceAndBadValuesAreRefused) {
  const model::PlacedObject cup =
      model::PlacedObject::box("cup", Vector2(0.05, 0.04), 0.05, 0.05, 0.08, 0.1);
  ObstacleSet set;
  set.add_object(cup, 0.002);
  ASSERT_EQ(set.size(), 1u);
  EXPECT_NEAR(set.obstacles()[0].footprint.area(), 0.054 * 0.054, 1e-12);
  EXPECT_EQ(set.obstacles()[0].name, "cup");
  try {
    set.add_object(cup, -0.001);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clearance"), std::string::npos) << e.what();
  }
  EXPECT_THROW(grown_hull(cup.footprint, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace wrench_balancing::planning
