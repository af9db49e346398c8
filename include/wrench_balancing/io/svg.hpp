#pragma once
/// @file
/// A small SVG writer for the pictures the tools produce (tray top views, Fig. 3 and Fig. 4-style
/// plots). World coordinates are metres (or any unit) with y up; the document maps them to
/// pixels. Not for real-time use.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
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
              double margin_px = 20.0)
      : width_(width_px), height_(height_px), lo_(lo), margin_(margin_px) {
    const Vector2 span = (hi - lo).cwiseMax(Vector2::Constant(1e-12));
    scale_ =
        std::min((width_px - 2 * margin_px) / span.x(), (height_px - 2 * margin_px) / span.y());
    offset_y_ = height_px - margin_px;
  }

  /// World point to pixel coordinates.
  Vector2 to_px(const Vector2& p) const {
    return Vector2(margin_ + (p.x() - lo_.x()) * scale_, offset_y_ - (p.y() - lo_.y()) * scale_);
  }
  double scale() const noexcept { return scale_; }

  void polygon(const std::vector<Vector2>& points, const SvgStyle& style) {
    body_ << "<polygon points=\"" << points_attr(points) << "\"" << style_attr(style) << "/>\n";
  }
  void polyline(const std::vector<Vector2>& points, const SvgStyle& style) {
    SvgStyle open = style;  // a polyline is never filled
    open.fill = "none";
    body_ << "<polyline points=\"" << points_attr(points) << "\"" << style_attr(open) << "/>\n";
  }
  void line(const Vector2& a, const Vector2& b, const SvgStyle& style) {
    const Vector2 pa = to_px(a), pb = to_px(b);
    body_ << "<line x1=\"" << pa.x() << "\" y1=\"" << pa.y() << "\" x2=\"" << pb.x() << "\" y2=\""
          << pb.y() << "\"" << style_attr(style) << "/>\n";
  }
  /// A circle of radius given in pixels (markers keep their size at any zoom).
  void circle_px(const Vector2& centre, double radius_px, const SvgStyle& style) {
    const Vector2 c = to_px(centre);
    body_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << radius_px << "\""
          << style_attr(style) << "/>\n";
  }
  /// An ellipse with semi-axes (a, b) in world units, the a axis rotated by `angle` [rad].
  void ellipse(const Vector2& centre, double a, double b, double angle, const SvgStyle& style) {
    const Vector2 c = to_px(centre);
    body_ << "<ellipse cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" rx=\"" << a * scale_
          << "\" ry=\"" << b * scale_ << "\" transform=\"rotate("
          << -angle * 180.0 / 3.14159265358979323846 << " " << c.x() << " " << c.y() << ")\""
          << style_attr(style) << "/>\n";
  }
  void arrow(const Vector2& from, const Vector2& to, const SvgStyle& style) {
    line(from, to, style);
    const Vector2 pf = to_px(from), pt = to_px(to);
    const Vector2 d = (pt - pf).normalized();
    const Vector2 n(-d.y(), d.x());
    const double head = 4.0 + 2.0 * style.stroke_width;
    const Vector2 a = pt - head * d + 0.5 * head * n, b = pt - head * d - 0.5 * head * n;
    body_ << "<polygon points=\"" << pt.x() << "," << pt.y() << " " << a.x() << "," << a.y() << " "
          << b.x() << "," << b.y() << "\" fill=\"" << style.stroke << "\"/>\n";
  }
  /// Text at a world point; `anchor` is "start", "middle" or "end".
  void text(const Vector2& at, const std::string& content, double size_px = 12.0,
            const std::string& anchor = "start", const std::string& colour = "#000000") {
    const Vector2 p = to_px(at);
    body_ << "<text x=\"" << p.x() << "\" y=\"" << p.y() << "\" font-size=\"" << size_px
          << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << colour
          << "\">" << escape(content) << "</text>\n";
  }
  /// Text at a pixel position (titles, legends).
  void text_px(const Vector2& px, const std::string& content, double size_px = 12.0,
               const std::string& anchor = "start", const std::string& colour = "#000000") {
    body_ << "<text x=\"" << px.x() << "\" y=\"" << px.y() << "\" font-size=\"" << size_px
          << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << colour
          << "\">" << escape(content) << "</text>\n";
  }
  /// Raw SVG appended to the body (for groups or shapes this class does not cover).
  void raw(const std::string& svg) { body_ << svg << "\n"; }

  std::string str() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\""
        << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
        << body_.str() << "</svg>\n";
    return out.str();
  }

  /// Writes the document; throws std::runtime_error naming the path when it cannot.
  void save(const std::string& path) const {
    std::ofstream file(path);
    if (!file) throw std::runtime_error("cannot write SVG file '" + path + "'");
    file << str();
    if (!file) throw std::runtime_error("error while writing SVG file '" + path + "'");
  }

  static std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
      switch (c) {
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '&':
          out += "&amp;";
          break;
        case '"':
          out += "&quot;";
          break;
        default:
          out += c;
      }
    }
    return out;
  }

 private:
  std::string points_attr(const std::vector<Vector2>& points) const {
    std::ostringstream s;
    for (const auto& p : points) {
      const Vector2 q = to_px(p);
      s << q.x() << "," << q.y() << " ";
    }
    return s.str();
  }
  static std::string style_attr(const SvgStyle& st) {
    std::ostringstream s;
    s << " stroke=\"" << st.stroke << "\" fill=\"" << st.fill << "\" stroke-width=\""
      << st.stroke_width << "\"";
    if (st.opacity < 1.0) s << " opacity=\"" << st.opacity << "\"";
    if (!st.dash.empty()) s << " stroke-dasharray=\"" << st.dash << "\"";
    return s.str();
  }

  double width_, height_;
  Vector2 lo_;
  double margin_;
  double scale_ = 1.0;
  double offset_y_ = 0.0;
  std::ostringstream body_;
};

}  // namespace wrench_balancing::io
