#include <wrench_balancing/io/svg.hpp>

#include <gtest/gtest.h>

#include "support/xml_check.hpp"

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

TEST(SvgDocument, EveryPrimitiveGivesWellFormedXml) {
  SvgDocument svg(200, 100, Vector2(0, 0), Vector2(2, 1));
  const SvgStyle filled("#1f77b4", "#aec7e8", 2.0);
  svg.polygon({{0, 0}, {1, 0}, {1, 1}}, filled);
  svg.polyline({{0, 0}, {1, 0.5}, {2, 1}}, filled);  // a filled style: the line stays open
  svg.line(Vector2(0, 0), Vector2(2, 1), filled);
  svg.text(Vector2(0.5, 0.5), "a < b");
  const std::string s = svg.str();
  EXPECT_EQ(testing::xml_problem(s), "") << s;
  EXPECT_NE(s.find("fill=\"none\""), std::string::npos);  // the polyline
  // The checker itself catches what it is for.
  EXPECT_NE(testing::xml_problem("<svg><a x=\"1\" x=\"2\"/></svg>"), "");
  EXPECT_NE(testing::xml_problem("<svg><g></svg>"), "");
}

}  // namespace
}  // namespace wrench_balancing::io
