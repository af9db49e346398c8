#include <wrench_balancing/planning/angle_interval.hpp>

#include <gtest/gtest.h>

#include <random>

namespace wrench_balancing::planning {
namespace {

TEST(AngleInterval, ArcThroughZeroContainsBothSides) {
  // [350 deg, 20 deg]: wraps through 0 (the reference code split such arcs in two).
  const AngleInterval a = AngleInterval::from_endpoints(deg_to_rad(350.0), deg_to_rad(20.0));
  EXPECT_NEAR(a.width, deg_to_rad(30.0), 1e-12);
  EXPECT_TRUE(a.contains(deg_to_rad(355.0)));
  EXPECT_TRUE(a.contains(0.0));
  EXPECT_TRUE(a.contains(deg_to_rad(-5.0)));
  EXPECT_TRUE(a.contains(deg_to_rad(19.0)));
  EXPECT_FALSE(a.contains(deg_to_rad(21.0)));
  EXPECT_FALSE(a.contains(deg_to_rad(180.0)));
  EXPECT_NEAR(a.middle(), deg_to_rad(5.0), 1e-12);
}

TEST(AngleInterval, NearestIsTheCloserEndInCircularDistance) {
  const AngleInterval a = AngleInterval::from_endpoints(deg_to_rad(350.0), deg_to_rad(20.0));
  EXPECT_NEAR(a.nearest(deg_to_rad(40.0)), deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(a.nearest(deg_to_rad(300.0)), deg_to_rad(350.0), 1e-12);
  EXPECT_NEAR(a.nearest(deg_to_rad(5.0)), deg_to_rad(5.0), 1e-12);
  EXPECT_NEAR(a.distance(deg_to_rad(40.0)), deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(a.distance(deg_to_rad(181.0)), deg_to_rad(161.0), 1e-12);  // to the 20 deg end
}

TEST(AngleInterval, IntersectionMatchesSampledMembership) {
  // Independent truth: membership sampled on a fine grid of angles.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-10.0, 10.0), width(0.0, kTwoPi);
  for (int trial = 0; trial < 500; ++trial) {
    const AngleInterval a = AngleInterval::from_start_width(angle(rng), width(rng));
    const AngleInterval b = AngleInterval::from_start_width(angle(rng), width(rng));
    const AngleIntervalIntersection x = intersect(a, b);
    for (int s = 0; s < 720; ++s) {
      const double t = kTwoPi * (s + 0.5) / 720.0;
      const bool truth = a.contains(t, 0.0) && b.contains(t, 0.0);
      bool got = false;
      for (std::size_t i = 0; i < x.count; ++i) got = got || x.pieces[i].contains(t, 1e-9);
      ASSERT_EQ(truth, got) << "trial " << trial << " angle " << t;
    }
  }
}

TEST(AngleInterval, TwoPieceIntersection) {
  // a = [300, 60] deg, b = [40, 320] deg: overlap [300, 320] and [40, 60].
  const AngleInterval a = AngleInterval::from_endpoints(deg_to_rad(300.0), deg_to_rad(60.0));
  const AngleInterval b = AngleInterval::from_endpoints(deg_to_rad(40.0), deg_to_rad(320.0));
  const AngleIntervalIntersection x = intersect(a, b);
  ASSERT_EQ(x.count, 2u);
  EXPECT_NEAR(x.pieces[0].start, deg_to_rad(300.0), 1e-12);
  EXPECT_NEAR(x.pieces[0].width, deg_to_rad(20.0), 1e-12);
  EXPECT_NEAR(x.pieces[1].start, deg_to_rad(40.0), 1e-12);
  EXPECT_NEAR(x.pieces[1].width, deg_to_rad(20.0), 1e-12);
}

TEST(AngleInterval, FullCircle) {
  const AngleInterval f = AngleInterval::full();
  EXPECT_TRUE(f.is_full());
  EXPECT_TRUE(f.contains(3.0));
  EXPECT_DOUBLE_EQ(f.nearest(-2.0), -2.0);
  const AngleInterval b = AngleInterval::from_start_width(1.0, 0.5);
  const auto x = intersect(f, b);
  ASSERT_EQ(x.count, 1u);
  EXPECT_DOUBLE_EQ(x.pieces[0].start, 1.0);
}

}  // namespace
}  // namespace wrench_balancing::planning
