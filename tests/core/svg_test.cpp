#include <wrench_balancing/io/svg.hpp>

#include <gtest/gtest.h>

namespace wrench_balancing::io {
namespace {

TEST(SvgDocument, MapsWorldToPixelsWithYUp) {
  SvgDocument svg(220, 120, Vector2(0, 0), Vector2(2, 1), 10);
  EXPECT_TRUE(svg.to_px(Vector2(0, 0)).isApprox(Vector2(10, 110)));
  EXPECT_TRUE(svg.to_px(Vector2(2, 1)).isApprox(Vector2(210, 10)));
}

TEST(SvgDocument, WritesShapesAndEscapesText) {
  SvgDocument svg(100, 100, Vector2(0, 0), Vector2(1, 1));
  svg.polygon({{0, 0}, {1, 0}, {1, 1}}, SvgStyle{});
  svg.text(Vector2(0.5, 0.5), "f_e < 1 & tau_e");
  const std::string s = svg.str();
  EXPECT_NE(s.find("<polygon"), std::string::npos);
  EXPECT_NE(s.find("f_e &lt; 1 &amp; tau_e"), std::string::npos);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  EXPECT_THROW(svg.save("/nonexistent-dir/x.svg"), std::runtime_error);
}

}  // namespace
}  // namespace wrench_balancing::io
