// Grasp regions of Problem 1: convex pieces, projections and the presets.

#include <wrench_balancing/optimization/grasp_region.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace wrench_balancing::optimization {

Vector2 ConvexPiece::closest_point(const Vector2& p) const noexcept {
  if (violation(p) <= 0.0) return p;
  Vector2 best = p;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector2& a = polygon.vertex(i);
    const Vector2 ab = polygon.vertex(i + 1) - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vector2 q = a + t * ab;
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

GraspRegion::GraspRegion(const std::vector<model::Polygon2>& pieces, const std::string& what) {
  if (pieces.empty()) {
    throw_invalid_argument(what, "pieces", "[]", "a grasp region needs at least one convex piece");
  }
  pieces_.reserve(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string field = "pieces[" + std::to_string(i) + "]";
    const model::Polygon2& polygon = pieces[i];
    if (polygon.size() < 3) {
      throw_invalid_argument(what, field + " vertices", polygon.size(),
                             "a piece needs at least 3 vertices");
    }
    if (!polygon.is_convex()) {
      throw_invalid_argument(what, field, "non-convex",
                             "every piece must be convex (split it into convex pieces)");
    }
    if (!(polygon.area() >= kMinPieceArea)) {
      throw_invalid_argument(what, field + " area", polygon.area(),
                             "piece is degenerate (area below 1 mm^2)");
    }
    ConvexPiece piece;
    piece.polygon = polygon;
    polygon.halfplanes(piece.A, piece.b);
    pieces_.push_back(std::move(piece));
  }
}

GraspRegion GraspRegion::rectangle(double x_min, double y_min, double x_max, double y_max,
                                   const std::string& what) {
  if (!std::isfinite(x_min) || !std::isfinite(y_min) || !std::isfinite(x_max) ||
      !std::isfinite(y_max)) {
    throw_invalid_argument(what, "rectangle", "NaN/Inf", "corners must be finite");
  }
  return GraspRegion({model::Polygon2::rectangle(x_min, y_min, x_max, y_max, what)}, what);
}

std::pair<Vector2, std::size_t> GraspRegion::closest_point(const Vector2& p) const noexcept {
  std::pair<Vector2, std::size_t> best{p, 0};
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Vector2 q = pieces_[i].closest_point(p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {q, i};
    }
  }
  return best;
}

std::pair<Vector2, Vector2> GraspRegion::bounding_box() const noexcept {
  Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity());
  Vector2 hi = -lo;
  for (const auto& piece : pieces_) {
    const auto [plo, phi] = piece.polygon.bounding_box();
    lo = lo.cwiseMin(plo);
    hi = hi.cwiseMax(phi);
  }
  return {lo, hi};
}

GraspRegions rectangle_regions(const model::TrayModel& tray, double depth, double margin) {
  if (tray.outline.size() < 3) {
    throw_invalid_argument("rectangle_regions", "tray.outline", "empty", "is required");
  }
  const auto [lo, hi] = tray.outline.bounding_box();
  const double length = hi.x() - lo.x();
  if (depth <= 0.0) depth = length / 3.0;
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    throw_invalid_argument("rectangle_regions", "margin", margin, "must be non-negative");
  }
  if (!std::isfinite(depth) || depth > 0.5 * length || depth <= margin) {
    throw_invalid_argument("rectangle_regions", "depth", depth,
                           "must be in (margin, half the tray length]");
  }
  GraspRegions regions;
  regions.region1 = GraspRegion::rectangle(lo.x() + margin, lo.y() + margin, lo.x() + depth,
                                           hi.y() - margin, "rectangle_regions region1");
  regions.region2 = GraspRegion::rectangle(hi.x() - depth, lo.y() + margin, hi.x() - margin,
                                           hi.y() - margin, "rectangle_regions region2");
  return regions;
}

namespace {

// The outline's vertices moved inward so that every edge line is offset by `depth` [m].
std::vector<Vector2> inset_vertices(const model::Polygon2& outline, double depth) {
  const std::size_t n = outline.size();
  std::vector<Vector2> inner(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const Vector2 na = -outline.edge_outward_normal(prev);  // inward normals
    const Vector2 nb = -outline.edge_outward_normal(i);
    const double ca = na.dot(outline.vertex(prev)) + depth;
    const double cb = nb.dot(outline.vertex(i)) + depth;
    Matrix2 M;
    M << na.x(), na.y(), nb.x(), nb.y();
    const double det = M.determinant();
    if (std::abs(det) < 1e-12) {
      inner[i] = outline.vertex(i) + depth * nb;  // collinear edges: plain offset
    } else {
      inner[i] = M.inverse() * Vector2(ca, cb);
    }
  }
  return inner;
}

}  // namespace

std::vector<model::Polygon2> edge_band_pieces(const model::Polygon2& outline, double min_depth,
                                              double max_depth) {
  const std::string where = "edge_band_pieces";
  if (outline.size() < 3) throw_invalid_argument(where, "outline", "empty", "is required");
  if (!outline.is_convex()) {
    throw_invalid_argument(where, "outline", "non-convex",
                           "the band preset needs a convex outline; supply the pieces instead");
  }
  if (!(min_depth >= 0.0) || !std::isfinite(min_depth)) {
    throw_invalid_argument(where, "min_depth", min_depth, "must be non-negative and finite");
  }
  if (!(max_depth > min_depth) || !std::isfinite(max_depth)) {
    throw_invalid_argument(where, "max_depth", max_depth, "must be finite and above min_depth");
  }
  const std::vector<Vector2> outer = inset_vertices(outline, min_depth);
  const std::vector<Vector2> inner = inset_vertices(outline, max_depth);
  const std::size_t n = outline.size();
  // The inset must keep every edge's direction, otherwise the band does not fit.
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 e = outline.vertex(i + 1) - outline.vertex(i);
    if ((inner[(i + 1) % n] - inner[i]).dot(e) <= 0.0) {
      throw_invalid_argument(where, "max_depth", max_depth,
                             "the band is deeper than the outline allows");
    }
  }
  std::vector<model::Polygon2> pieces;
  pieces.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    pieces.emplace_back(std::vector<Vector2>{outer[i], outer[j], inner[j], inner[i]},
                        "edge band piece " + std::to_string(i));
  }
  return pieces;
}

std::vector<model::Polygon2> clip_pieces(const std::vector<model::Polygon2>& pieces,
                                         const Vector2& normal, double offset) {
  std::vector<model::Polygon2> out;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto& v = pieces[k].vertices();
    auto side = [&](const Vector2& p) { return normal.dot(p) - offset; };
    std::vector<Vector2> clipped;  // Sutherland-Hodgman against one line
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vector2& a = v[i];
      const Vector2& b = v[(i + 1) % v.size()];
      const double sa = side(a);
      const double sb = side(b);
      if (sa <= 0.0) clipped.push_back(a);
      if ((sa <= 0.0) != (sb <= 0.0)) clipped.push_back(a + (sa / (sa - sb)) * (b - a));
    }
    // Drop repeated vertices left where the line passes through a vertex.
    std::vector<Vector2> unique;
    for (const auto& p : clipped) {
      if (unique.empty() || (p - unique.back()).norm() > 1e-12) unique.push_back(p);
    }
    while (unique.size() > 1 && (unique.front() - unique.back()).norm() <= 1e-12) unique.pop_back();
    if (unique.size() < 3) continue;
    model::Polygon2 polygon(unique, "clipped piece " + std::to_string(k), 0.0);
    if (polygon.area() >= GraspRegion::kMinPieceArea) out.push_back(std::move(polygon));
  }
  return out;
}

std::vector<model::Polygon2> clip_pieces_x(const std::vector<model::Polygon2>& pieces,
                                           double x_split, bool lower) {
  return lower ? clip_pieces(pieces, Vector2(1.0, 0.0), x_split)
               : clip_pieces(pieces, Vector2(-1.0, 0.0), -x_split);
}

std::vector<model::Polygon2> cut_to_points(const GraspRegion& region,
                                           const std::vector<Vector2>& points, double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw_invalid_argument("cut_to_points", "spacing", spacing, "must be positive and finite");
  }
  std::vector<model::Polygon2> out;
  const double h = 0.5 * spacing;
  for (const ConvexPiece& piece : region.pieces()) {
    // The piece's axes: d along its longest edge (for an edge band, the tray's edge), e across.
    const auto& v = piece.polygon.vertices();
    Vector2 d = Vector2::UnitX();
    double longest = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vector2 edge = v[(i + 1) % v.size()] - v[i];
      if (edge.norm() > longest) {
        longest = edge.norm();
        d = edge / edge.norm();
      }
    }
    const Vector2 e(-d.y(), d.x());
    // The points in (or within half a cell of) the piece, as (row across, position along).
    std::vector<std::pair<long, double>> cells;
    for (const Vector2& p : points) {
      if (!p.allFinite() || piece.violation(p) > h) continue;
      cells.emplace_back(std::lround(e.dot(p) / spacing), d.dot(p));
    }
    std::sort(cells.begin(), cells.end());
    // Each row's runs: no gap wider than 1.5 cells.
    struct Run {
      long row;
      double lo, hi;
    };
    constexpr double kOpen = 1e3;  // [m]: past any tray
    std::vector<Run> runs;
    std::size_t first = 0;
    for (std::size_t i = 1; i <= cells.size(); ++i) {
      if (i < cells.size() && cells[i].first == cells[i - 1].first &&
          cells[i].second - cells[i - 1].second <= 1.5 * spacing) {
        continue;
      }
      Run run{cells[first].first, cells[first].second, cells[i - 1].second};
      // An end one cell from the piece's own boundary is open: the piece ends there anyway, so
      // rows cut only by the piece's slanted ends (an edge band's corners) still merge.
      const Vector2 row_point = e * (static_cast<double>(run.row) * spacing);
      if (piece.violation(row_point + d * (run.hi + spacing)) > 0.0) run.hi = kOpen;
      if (piece.violation(row_point + d * (run.lo - spacing)) > 0.0) run.lo = -kOpen;
      runs.push_back(run);
      first = i;
    }
    // Runs of consecutive rows whose ends agree within 1.5 cells merge into one slice over
    // their common extent (fewer pieces: Problem 1 runs its starts per pair of pieces).
    std::vector<bool> used(runs.size(), false);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (used[i]) continue;
      used[i] = true;
      double lo = runs[i].lo, hi = runs[i].hi;
      long row_hi = runs[i].row;
      for (std::size_t j = i + 1; j < runs.size(); ++j) {
        if (used[j] || runs[j].row > row_hi + 1) continue;
        if (runs[j].row != row_hi + 1) continue;
        if (std::abs(runs[j].lo - lo) > 1.5 * spacing ||
            std::abs(runs[j].hi - hi) > 1.5 * spacing) {
          continue;
        }
        used[j] = true;
        lo = std::max(lo, runs[j].lo);
        hi = std::min(hi, runs[j].hi);
        row_hi = runs[j].row;
      }
      std::vector<model::Polygon2> slice{piece.polygon};
      slice = clip_pieces(slice, d, hi + h);
      slice = clip_pieces(slice, -d, -(lo - h));
      slice = clip_pieces(slice, e, static_cast<double>(row_hi) * spacing + h);
      slice = clip_pieces(slice, -e, -(static_cast<double>(runs[i].row) * spacing - h));
      out.insert(out.end(), slice.begin(), slice.end());
    }
  }
  return out;
}

std::vector<model::Polygon2> without_pieces(const std::vector<model::Polygon2>& pieces,
                                            const std::vector<std::size_t>& exclude) {
  std::vector<model::Polygon2> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (std::find(exclude.begin(), exclude.end(), i) == exclude.end()) out.push_back(pieces[i]);
  }
  return out;
}

GraspRegions side_regions(const model::TrayModel& tray, const model::GripperModel& gripper,
                          double min_depth, double max_depth,
                          const std::vector<std::size_t>& exclude_edges) {
  if (max_depth <= 0.0) max_depth = gripper.max_grasp_depth();
  const std::vector<model::Polygon2> band =
      without_pieces(edge_band_pieces(tray.outline, min_depth, max_depth), exclude_edges);
  GraspRegions regions;
  regions.region1 = GraspRegion(clip_pieces_x(band, 0.0, true), "side_regions region1");
  regions.region2 = GraspRegion(clip_pieces_x(band, 0.0, false), "side_regions region2");
  return regions;
}

}  // namespace wrench_balancing::optimization
