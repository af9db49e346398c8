#include <wrench_balancing/model/polygon.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/model/tray.hpp>

namespace wrench_balancing::model {
namespace {

TEST(Polygon2, StoresCounterClockwiseAndComputesArea) {
  const Polygon2 cw({{0, 0}, {0, 1}, {2, 1}, {2, 0}});  // clockwise input
  EXPECT_GT(cw.signed_area(), 0.0);
  EXPECT_DOUBLE_EQ(cw.area(), 2.0);
  EXPECT_TRUE(cw.centroid().isApprox(Vector2(1.0, 0.5)));
  EXPECT_TRUE(cw.is_convex());
}

TEST(Polygon2, ContainsAndSignedDistance) {
  const Polygon2 r = Polygon2::rectangle(-0.15, -0.1, 0.15, 0.1);
  EXPECT_TRUE(r.contains(Vector2(0, 0)));
  EXPECT_TRUE(r.contains(Vector2(0.15, 0.0)));  // on the boundary
  EXPECT_FALSE(r.contains(Vector2(0.16, 0.0)));
  EXPECT_NEAR(r.signed_distance(Vector2(0.0, 0.0)), -0.1, 1e-15);
  EXPECT_NEAR(r.signed_distance(Vector2(0.2, 0.0)), 0.05, 1e-15);
  EXPECT_EQ(r.closest_edge(Vector2(0.14, 0.0)), 1u);  // the x = 0.15 edge
  EXPECT_TRUE(r.edge_outward_normal(1).isApprox(Vector2(1, 0)));
}

TEST(Polygon2, NonConvexLShape) {
  const Polygon2 l({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_FALSE(l.is_convex());
  EXPECT_TRUE(l.contains(Vector2(0.5, 1.5)));
  EXPECT_FALSE(l.contains(Vector2(1.5, 1.5)));
  EXPECT_DOUBLE_EQ(l.area(), 3.0);
}

TEST(Polygon2, HalfplanesDescribeTheConvexPolygon) {
  const Polygon2 tri({{0, 0}, {1, 0}, {0, 1}});
  Eigen::Matrix<double, Eigen::Dynamic, 2> A;
  Eigen::VectorXd b;
  tri.halfplanes(A, b);
  ASSERT_EQ(A.rows(), 3);
  for (const Vector2& p : {Vector2(0.2, 0.2), Vector2(0.9, 0.9), Vector2(-0.1, 0.5)}) {
    const bool inside = ((A * p - b).array() <= 1e-12).all();
    EXPECT_EQ(inside, tri.contains(p)) << p.transpose();
  }
}

TEST(Polygon2, IntersectionTests) {
  const Polygon2 a = Polygon2::rectangle(0, 0, 1, 1);
  EXPECT_TRUE(a.intersects(Polygon2::rectangle(0.5, 0.5, 2, 2)));
  EXPECT_TRUE(a.intersects(Polygon2::rectangle(0.2, 0.2, 0.3, 0.3)));  // contained
  EXPECT_FALSE(a.intersects(Polygon2::rectangle(1.1, 0, 2, 1)));
  EXPECT_TRUE(a.intersects_segment(Vector2(-1, 0.5), Vector2(2, 0.5)));
  EXPECT_FALSE(a.intersects_segment(Vector2(-1, 1.5), Vector2(2, 1.5)));
  const Polygon2 moved = a.transformed(kPi / 2, Vector2(5, 0));
  EXPECT_TRUE(moved.contains(Vector2(4.5, 0.5)));
}

TEST(Polygon2, DistanceBetweenPolygons) {
  const Polygon2 unit = Polygon2::rectangle(0, 0, 1, 1);
  EXPECT_DOUBLE_EQ(unit.distance_to(Polygon2::rectangle(2, 0, 3, 1)), 1.0);  // side by side
  EXPECT_DOUBLE_EQ(unit.distance_to(Polygon2::rectangle(2, 2, 3, 3)), std::sqrt(2.0));  // corners
  EXPECT_DOUBLE_EQ(Polygon2::rectangle(2, 0, 3, 1).distance_to(unit), 1.0);             // symmetric
  EXPECT_EQ(unit.distance_to(Polygon2::rectangle(0.5, 0.5, 2, 2)), 0.0);      // overlapping
  EXPECT_EQ(unit.distance_to(Polygon2::rectangle(0.2, 0.2, 0.4, 0.4)), 0.0);  // inside
  // A vertex of one against an edge of the other (not vertex to vertex): the triangle's apex
  // is 0.5 above the square's top edge.
  const Polygon2 triangle({{-1.0, 3.0}, {0.5, 1.5}, {2.0, 3.0}});
  EXPECT_DOUBLE_EQ(unit.distance_to(triangle), 0.5);
}

TEST(Polygon2, InvalidGeometryIsRejectedWithItsName) {
  try {
    Polygon2({{0, 0}, {1, 1}}, "region1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("region1"), std::string::npos);
  }
  EXPECT_THROW(Polygon2({{0, 0}, {1, 0}, {2, 0}}), std::invalid_argument);  // zero area
  try {
    Polygon2({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "bowtie");  // self-intersecting
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("self-intersecting"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Polygon2::rectangle(1, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(Polygon2({{0, 0}, {1, std::nan("")}, {0, 1}}), std::invalid_argument);
}

TEST(TrayModel, PaperTrayAndCombinedLoad) {
  const TrayModel tray = TrayModel::paper_tray();
  EXPECT_NO_THROW(tray.validate());
  EXPECT_NEAR(tray.outline.area(), 0.06, 1e-15);
  const PlacedObject cup = PlacedObject::box("cup", Vector2(0.1, 0.05), 0.06, 0.06, 0.1, 0.186);
  const TrayLoad load = combined_load(tray, {cup});
  EXPECT_NEAR(load.mass, 0.372, 1e-15);
  EXPECT_TRUE(load.p_com.isApprox(Vector3(0.05, 0.025, 0.0)));
  EXPECT_NEAR(load.f_com.z(), -0.372 * kStandardGravity, 1e-12);
  TrayModel bad = tray;
  bad.thickness = -1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace wrench_balancing::model
