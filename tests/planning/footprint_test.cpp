#include <wrench_balancing/planning/footprint.hpp>

#include <gtest/gtest.h>

#include <random>

#include <wrench_balancing/core/angles.hpp>

namespace wrench_balancing::planning {
namespace {

model::Polygon2 to_polygon(const ConvexShape& s) {
  return model::Polygon2(std::vector<Vector2>(s.v.begin(), s.v.begin() + static_cast<long>(s.n)),
                         "shape", 0.0);
}

// Independent truth for a slide: the finger rectangle at several intermediate positions.
bool slide_hits_by_sampling(const model::GripperModel& g, const Vector2& p, double theta,
                            const Vector2& d, const model::Polygon2& obstacle, int steps) {
  for (int i = 0; i <= steps; ++i) {
    const Vector2 q = p + (static_cast<double>(i) / steps) * d;
    const auto fp = gripper_footprint(g, q, theta);
    if (fp[0].intersects(obstacle) || fp[1].intersects(obstacle)) return true;
  }
  return false;
}

TEST(Footprint, FingerAndPalmFollowTheConvention) {
  const model::GripperModel g;
  // theta = 90 deg: z_G = +y points into the tray. The contact is the TCP, the pads' centre: the
  // fingertips lie 6 mm beyond it (docs/motion.md), the finger joints 52 - 6 = 46 mm behind it,
  // the palm behind the joints.
  const double tip = 0.006, joint = 0.052 - 0.006;
  const ConvexShape f = finger_shape(g, Vector2(0, 0), kPi / 2);
  const Aabb fb = f.bounds();
  EXPECT_NEAR(fb.lo.y(), -joint, 1e-15);
  EXPECT_NEAR(fb.hi.y(), tip, 1e-15);
  EXPECT_NEAR(fb.hi.x() - fb.lo.x(), g.finger_width, 1e-15);
  const Aabb pb = palm_shape(g, Vector2(0, 0), kPi / 2).bounds();
  EXPECT_NEAR(pb.hi.y(), -joint, 1e-15);
  EXPECT_NEAR(pb.lo.y(), -joint - g.palm_length, 1e-15);
  EXPECT_NEAR(pb.hi.x() - pb.lo.x(), g.palm_width, 1e-15);
  EXPECT_NEAR(g.max_grasp_depth(), joint, 1e-15);
  EXPECT_TRUE(to_polygon(f).is_convex());
}

TEST(Footprint, GripperFootprintIsTheShapesTheDmgTests) {
  // One geometry: the polygons a simulated cell checks for collisions (gripper_footprint) are
  // the DMG's finger and palm rectangles, at any angle and with a tip offset other than 6 mm.
  model::GripperModel g;
  g.tip_beyond_tcp = 0.011;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pos(-0.1, 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    const double theta = angle(rng);
    const Vector2 p(pos(rng), pos(rng));
    const auto polygons = gripper_footprint(g, p, theta);
    const ConvexShape shapes[2] = {finger_shape(g, p, theta), palm_shape(g, p, theta)};
    for (int s = 0; s < 2; ++s) {
      ASSERT_EQ(polygons[static_cast<std::size_t>(s)].size(), shapes[s].n);
      for (std::size_t i = 0; i < shapes[s].n; ++i) {
        EXPECT_TRUE(polygons[static_cast<std::size_t>(s)].contains(shapes[s].v[i], 1e-12));
      }
      EXPECT_NEAR(polygons[static_cast<std::size_t>(s)].area(), to_polygon(shapes[s]).area(),
                  1e-15);
    }
    // The fingertips' middle lies tip_beyond_tcp along u from the contact.
    const Vector2 u(std::cos(theta), std::sin(theta));
    EXPECT_TRUE(polygons[0].contains(p + 0.011 * u, 1e-12));
    EXPECT_FALSE(polygons[0].contains(p + 0.0115 * u, 0.0));
  }
}

TEST(Footprint, SweptHullContainsBothEndsAndIsConvex) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), len(-0.02, 0.02);
  const model::GripperModel g;
  for (int trial = 0; trial < 200; ++trial) {
    const double theta = angle(rng);
    const Vector2 d(len(rng), len(rng));
    const ConvexShape s = palm_shape(g, Vector2(0.01, -0.02), theta);
    const ConvexShape h = swept(s, d);
    const model::Polygon2 hull = to_polygon(h);
    EXPECT_TRUE(hull.is_convex());
    for (std::size_t i = 0; i < s.n; ++i) {
      EXPECT_TRUE(hull.contains(s.v[i], 1e-12));
      EXPECT_TRUE(hull.contains(s.v[i] + d, 1e-12));
    }
    // Area of rectangle swept by d: l*w + |d x (extent across d)| -- check against the formula
    // area = A + |d| * (width of s across d).
    const Vector2 n(-d.y(), d.x());
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < s.n; ++i) {
      lo = std::min(lo, n.normalized().dot(s.v[i]));
      hi = std::max(hi, n.normalized().dot(s.v[i]));
    }
    EXPECT_NEAR(hull.area(), g.palm_length * g.palm_width + d.norm() * (hi - lo), 1e-12);
  }
}

TEST(Footprint, ConfigurationSpaceRegionMatchesSampledSlides) {
  // A slide hits an obstacle exactly when the contact-point segment crosses obstacle ⊕ (-shape).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pos(-0.2, 0.2), step(-0.01, 0.01);
  const model::GripperModel g;
  const model::Polygon2 obstacle =
      model::Polygon2::oriented_rectangle(Vector2(0.0, 0.0), 0.05, 0.03, 0.4, "obstacle");
  ConvexShape o;
  o.n = 4;
  for (std::size_t i = 0; i < 4; ++i) o.v[i] = obstacle.vertex(i);
  int hits = 0, agree = 0, trials = 400;
  for (int t = 0; t < trials; ++t) {
    const double theta = angle(rng);
    const Vector2 p(pos(rng), pos(rng)), d(step(rng), step(rng));
    const Vector2 u(std::cos(theta), std::sin(theta));
    bool region_hit = false;
    for (const ConvexShape& s :
         {finger_shape(g, Vector2::Zero(), u), palm_shape(g, Vector2::Zero(), u)}) {
      ConvexShape r = s;
      for (std::size_t i = 0; i < r.n; ++i) r.v[i] = -s.v[i];
      const ConvexRegion c = minkowski_sum(o.v, o.n, r.v, r.n);
      ASSERT_EQ(c.n, 8u);
      region_hit = region_hit || c.hits_segment(p, p + d);
    }
    const bool exact = intersects(swept(finger_shape(g, p, u), d), obstacle) ||
                       intersects(swept(palm_shape(g, p, u), d), obstacle);
    EXPECT_EQ(region_hit, exact) << "trial " << t;
    // Sampling can only miss a hit (between samples), never invent one.
    const bool sampled = slide_hits_by_sampling(g, p, theta, d, obstacle, 10);
    if (sampled) {
      EXPECT_TRUE(exact) << "trial " << t;
    }
    hits += exact ? 1 : 0;
    agree += (sampled == exact) ? 1 : 0;
  }
  EXPECT_GT(hits, 20);  // the test exercises both outcomes
  EXPECT_LT(hits, trials - 20);
  EXPECT_GT(agree, trials - 10);
}

TEST(Footprint, SeparatingAxisAgreesWithPolygonIntersection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pos(-0.15, 0.15);
  const model::GripperModel g;
  for (int t = 0; t < 2000; ++t) {
    const ConvexShape a = finger_shape(g, Vector2(pos(rng), pos(rng)), angle(rng));
    const ConvexShape b = palm_shape(g, Vector2(pos(rng), pos(rng)), angle(rng));
    EXPECT_EQ(intersects(a, b), to_polygon(a).intersects(to_polygon(b))) << t;
    EXPECT_EQ(intersects(a, to_polygon(b)), to_polygon(a).intersects(to_polygon(b))) << t;
  }
}

}  // namespace
}  // namespace wrench_balancing::planning
