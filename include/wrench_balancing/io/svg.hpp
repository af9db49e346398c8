#pragma once
/// @file
/// A small SVG writer for the pictures the tools produce (tray top views, Fig. 3 and Fig. 4-style
/// plots). World coordinates are metres (or any unit) with y up; the document maps them to
/// pixels. Not for real-time use.

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <wrench_balancing/core/types.hpp>

namespace wrench_balancing::io {

/// Stroke and fill of a shape; colours are SVG colour strings ("#1f77b4", "none").
struct SvgStyle {
  SvgStyle(std::string stroke_colour = "#000000", std::string fill_colour = "none",
           double width = 1.0, double alpha = 1.0, std::string dash_pattern = "")
      : stroke(std::move(stroke_colour)),
        fill(std::move(fill_colour)),
        stroke_width(width),
        opacity(alpha),
        dash(std::move(dash_pattern)) {}

  std::string stroke;
  std::string fill;
  double stroke_width;  ///< [px]
  double opacity;
  std::string dash;  ///< e.g. "4 2"; empty for a solid line
};

class SvgDocument {
 public:
  /// A canvas of `width_px` x `height_px` showing the world box [lo, hi] (y up), with a margin.
  SvgDocument(double width_px, double height_px, const Vector2& lo, const Vector2& hi,
              double margin_px = 20.0);

  /// World point to pixel coordinates.
  Vector2 to_px(const Vector2& p) const {
    return Vector2(margin_ + (p.x() - lo_.x()) * scale_, offset_y_ - (p.y() - lo_.y()) * scale_);
  }
  double scale() const noexcept { return scale_; }

  /// A closed polygon through `points` (world coordinates).
  void polygon(const std::vector<Vector2>& points, const SvgStyle& style);
  /// An open polyline through `points` (world coordinates), never filled.
  void polyline(const std::vector<Vector2>& points, const SvgStyle& style);
  /// A segment from a to b (world coordinates).
  void line(const Vector2& a, const Vector2& b, const SvgStyle& style);
  /// A circle of radius given in pixels (markers keep their size at any zoom).
  void circle_px(const Vector2& centre, double radius_px, const SvgStyle& style);
  /// An ellipse with semi-axes (a, b) in world units, the a axis rotated by `angle` [rad].
  void ellipse(const Vector2& centre, double a, double b, double angle, const SvgStyle& style);
  /// A line from `from` to `to` with an arrow head at `to` in the stroke colour.
  void arrow(const Vector2& from, const Vector2& to, const SvgStyle& style);
  /// Text at a world point; `anchor` is "start", "middle" or "end".
  void text(const Vector2& at, const std::string& content, double size_px = 12.0,
            const std::string& anchor = "start", const std::string& colour = "#000000");
  /// Text at a pixel position (titles, legends).
  void text_px(const Vector2& px, const std::string& content, double size_px = 12.0,
               const std::string& anchor = "start", const std::string& colour = "#000000");
  /// Raw SVG appended to the body (for groups or shapes this class does not cover).
  void raw(const std::string& svg);

  /// The whole document as SVG text.
  std::string str() const;

  /// Writes the document; throws std::runtime_error naming the path when it cannot.
  void save(const std::string& path) const;

  /// `s` with the XML special characters replaced by entities.
  static std::string escape(const std::string& s);

 private:
  std::string points_attr(const std::vector<Vector2>& points) const;
  static std::string style_attr(const SvgStyle& st);

  double width_, height_;
  Vector2 lo_;
  double margin_;
  double scale_ = 1.0;
  double offset_y_ = 0.0;
  std::ostringstream body_;
};

}  // namespace wrench_balancing::io
