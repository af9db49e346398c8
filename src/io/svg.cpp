#include <wrench_balancing/io/svg.hpp>

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace wrench_balancing::io {

SvgDocument::SvgDocument(double width_px, double height_px, const Vector2& lo, const Vector2& hi,
                         double margin_px)
    : width_(width_px), height_(height_px), lo_(lo), margin_(margin_px) {
  const Vector2 span = (hi - lo).cwiseMax(Vector2::Constant(1e-12));
  scale_ = std::min((width_px - 2 * margin_px) / span.x(), (height_px - 2 * margin_px) / span.y());
  offset_y_ = height_px - margin_px;
}

void SvgDocument::polygon(const std::vector<Vector2>& points, const SvgStyle& style) {
  body_ << "<polygon points=\"" << points_attr(points) << "\"" << style_attr(style) << "/>\n";
}

void SvgDocument::polyline(const std::vector<Vector2>& points, const SvgStyle& style) {
  SvgStyle open = style;  // a polyline is never filled
  open.fill = "none";
  body_ << "<polyline points=\"" << points_attr(points) << "\"" << style_attr(open) << "/>\n";
}

void SvgDocument::line(const Vector2& a, const Vector2& b, const SvgStyle& style) {
  const Vector2 pa = to_px(a), pb = to_px(b);
  body_ << "<line x1=\"" << pa.x() << "\" y1=\"" << pa.y() << "\" x2=\"" << pb.x() << "\" y2=\""
        << pb.y() << "\"" << style_attr(style) << "/>\n";
}

void SvgDocument::circle_px(const Vector2& centre, double radius_px, const SvgStyle& style) {
  const Vector2 c = to_px(centre);
  body_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << radius_px << "\""
        << style_attr(style) << "/>\n";
}

void SvgDocument::ellipse(const Vector2& centre, double a, double b, double angle,
                          const SvgStyle& style) {
  const Vector2 c = to_px(centre);
  body_ << "<ellipse cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" rx=\"" << a * scale_
        << "\" ry=\"" << b * scale_ << "\" transform=\"rotate("
        << -angle * 180.0 / 3.14159265358979323846 << " " << c.x() << " " << c.y() << ")\""
        << style_attr(style) << "/>\n";
}

void SvgDocument::arrow(const Vector2& from, const Vector2& to, const SvgStyle& style) {
  line(from, to, style);
  const Vector2 pf = to_px(from), pt = to_px(to);
  const Vector2 d = (pt - pf).normalized();
  const Vector2 n(-d.y(), d.x());
  const double head = 4.0 + 2.0 * style.stroke_width;
  const Vector2 a = pt - head * d + 0.5 * head * n, b = pt - head * d - 0.5 * head * n;
  body_ << "<polygon points=\"" << pt.x() << "," << pt.y() << " " << a.x() << "," << a.y() << " "
        << b.x() << "," << b.y() << "\" fill=\"" << style.stroke << "\"/>\n";
}

void SvgDocument::text(const Vector2& at, const std::string& content, double size_px,
                       const std::string& anchor, const std::string& colour) {
  const Vector2 p = to_px(at);
  body_ << "<text x=\"" << p.x() << "\" y=\"" << p.y() << "\" font-size=\"" << size_px
        << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << colour
        << "\">" << escape(content) << "</text>\n";
}

void SvgDocument::text_px(const Vector2& px, const std::string& content, double size_px,
                          const std::string& anchor, const std::string& colour) {
  body_ << "<text x=\"" << px.x() << "\" y=\"" << px.y() << "\" font-size=\"" << size_px
        << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << colour
        << "\">" << escape(content) << "</text>\n";
}

void SvgDocument::raw(const std::string& svg) { body_ << svg << "\n"; }

std::string SvgDocument::str() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
      << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

void SvgDocument::save(const std::string& path) const {
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write SVG file '" + path + "'");
  file << str();
  if (!file) throw std::runtime_error("error while writing SVG file '" + path + "'");
}

std::string SvgDocument::escape(const std::string& s) {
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

std::string SvgDocument::points_attr(const std::vector<Vector2>& points) const {
  std::ostringstream s;
  for (const auto& p : points) {
    const Vector2 q = to_px(p);
    s << q.x() << "," << q.y() << " ";
  }
  return s.str();
}

std::string SvgDocument::style_attr(const SvgStyle& st) {
  std::ostringstream s;
  s << " stroke=\"" << st.stroke << "\" fill=\"" << st.fill << "\" stroke-width=\""
    << st.stroke_width << "\"";
  if (st.opacity < 1.0) s << " opacity=\"" << st.opacity << "\"";
  if (!st.dash.empty()) s << " stroke-dasharray=\"" << st.dash << "\"";
  return s.str();
}

}  // namespace wrench_balancing::io
