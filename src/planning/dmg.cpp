#include <wrench_balancing/planning/dmg.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include <wrench_balancing/core/assert.hpp>

namespace wrench_balancing::planning {

namespace {

// Circular runs of set entries, ordered by start index; a run through index 0 is one run.
std::vector<SampleRun> circular_runs(const std::vector<char>& set) {
  std::vector<SampleRun> runs;
  const auto K = static_cast<std::uint32_t>(set.size());
  std::uint32_t unset = K;
  for (std::uint32_t k = 0; k < K; ++k) {
    if (!set[k]) {
      unset = k;
      break;
    }
  }
  if (unset == K) {
    runs.push_back({0, K});
    return runs;
  }
  // Scan once around the circle starting just after an unset entry.
  std::uint32_t count = 0, first = 0;
  for (std::uint32_t s = 1; s <= K; ++s) {
    const std::uint32_t k = (unset + s) % K;
    if (set[k]) {
      if (count == 0) first = k;
      ++count;
    } else if (count > 0) {
      runs.push_back({first, count});
      count = 0;
    }
  }
  std::sort(runs.begin(), runs.end(),
            [](const SampleRun& a, const SampleRun& b) { return a.first < b.first; });
  return runs;
}

}  // namespace

void DmgOptions::validate() const {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw_invalid_argument("DmgOptions", "resolution", resolution, "must be positive and finite");
  }
  if (angle_samples < 4 || angle_samples > 3600) {
    throw_invalid_argument("DmgOptions", "angle_samples", angle_samples, "must be in [4, 3600]");
  }
}

DexterousManipulationGraph DexterousManipulationGraph::build(const model::TrayModel& tray,
                                                             const model::GripperModel& gripper,
                                                             const DmgOptions& options) {
  tray.validate();
  gripper.validate();
  options.validate();
  DexterousManipulationGraph g;
  g.geometry_ = DmgGeometry{tray, gripper};
  g.options_ = options;
  g.build_grid();
  g.build_nodes();
  g.build_edges();
  g.build_components();
  g.build_landmarks();
  return g;
}

bool DexterousManipulationGraph::find_node(const Vector2& p, double theta, double max_distance,
                                           double angle_tolerance, std::uint32_t& node_out) const {
  return visit_grid_points_near(p, max_distance, [&](std::size_t g) {
    for (std::uint32_t n = point_begin_[g]; n < point_begin_[g + 1]; ++n) {
      if (nodes_[n].angles.contains(theta, angle_tolerance)) {
        node_out = n;
        return true;
      }
    }
    return false;
  });
}

bool DexterousManipulationGraph::contact_on_tray(const Vector2& p) const noexcept {
  if (!geometry_.tray.outline.contains(p, 0.0)) return false;
  for (const auto& hole : geometry_.tray.holes) {
    if (hole.contains(p, 0.0)) return false;
  }
  return true;
}

bool DexterousManipulationGraph::segment_on_tray(const Vector2& a,
                                                 const Vector2& b) const noexcept {
  if (!contact_on_tray(a) || !contact_on_tray(b)) return false;
  // Both ends are on the tray, so the segment leaves it only by crossing a boundary.
  auto crosses = [&](const model::Polygon2& boundary) {
    for (std::size_t j = 0; j < boundary.size(); ++j) {
      if (model::segments_intersect(a, b, boundary.vertex(j), boundary.vertex(j + 1))) return true;
    }
    return false;
  };
  // A convex outline contains every segment between two of its points.
  if (!outline_.use_convex && crosses(geometry_.tray.outline)) return false;
  for (const auto& hole : geometry_.tray.holes) {
    if (crosses(hole)) return false;
  }
  return true;
}

bool DexterousManipulationGraph::pose_clear(const Vector2& p, const Vector2& u,
                                            const Vector2& d) const noexcept {
  if (geometry_.tray.thickness > geometry_.gripper.max_opening) return false;
  const ConvexShape palm = swept(palm_shape(geometry_.gripper, p, u), d);
  const Aabb palm_box = palm.bounds();
  if (outline_.touches(palm, palm_box)) return false;
  const ConvexShape finger = swept(finger_shape(geometry_.gripper, p, u), d);
  const Aabb finger_box = finger.bounds();
  for (const PreparedPolygon& f : features_) {
    if (f.touches(finger, finger_box) || f.touches(palm, palm_box)) return false;
  }
  return true;
}

void DexterousManipulationGraph::build_grid() {
  const auto [lo, hi] = geometry_.tray.outline.bounding_box();
  const double h = options_.resolution;
  const Vector2 span = hi - lo;
  nx_ = static_cast<std::size_t>(std::max(1.0, std::floor(span.x() / h + 1e-9)));
  ny_ = static_cast<std::size_t>(std::max(1.0, std::floor(span.y() / h + 1e-9)));
  if (nx_ * ny_ > 20'000'000) {
    throw_invalid_argument("DmgOptions", "resolution", h,
                           "gives more than 2e7 grid points for this tray");
  }
  // Cell centres, symmetric about the bounding box's centre.
  const Vector2 centre = 0.5 * (lo + hi);
  origin_ = centre - 0.5 * h * Vector2(static_cast<double>(nx_ - 1), static_cast<double>(ny_ - 1));
  outline_ = PreparedPolygon(geometry_.tray.outline);
  features_.clear();
  for (const auto& f : geometry_.tray.features) features_.emplace_back(f.footprint);
  sample_dirs_.clear();
  for (std::uint32_t k = 0; k < options_.angle_samples; ++k) {
    const double theta = sample_angle(k);
    sample_dirs_.emplace_back(std::cos(theta), std::sin(theta));
  }
  // Configuration-space regions per angle sample (when every polygon is convex and small):
  // the contact points at which the palm touches the outline or a feature, or the finger body
  // touches a feature (polygon ⊕ -shape). A point test and a segment test replace the shape
  // tests for nodes and slides.
  auto small_convex = [](const PreparedPolygon& q) { return q.use_convex && q.convex.n <= 12; };
  use_regions_ = small_convex(outline_);
  for (const PreparedPolygon& f : features_) use_regions_ = use_regions_ && small_convex(f);
  regions_.clear();
  region_begin_.assign(options_.angle_samples + 1, 0);
  if (use_regions_ && geometry_.tray.thickness <= geometry_.gripper.max_opening) {
    for (std::uint32_t k = 0; k < options_.angle_samples; ++k) {
      region_begin_[k] = static_cast<std::uint32_t>(regions_.size());
      auto reflect = [](ConvexShape shape) {
        for (std::size_t i = 0; i < shape.n; ++i) shape.v[i] = -shape.v[i];
        return shape;
      };
      const ConvexShape palm =
          reflect(palm_shape(geometry_.gripper, Vector2::Zero(), sample_dirs_[k]));
      const ConvexShape finger =
          reflect(finger_shape(geometry_.gripper, Vector2::Zero(), sample_dirs_[k]));
      regions_.push_back(minkowski_sum(outline_.convex.v, outline_.convex.n, palm.v, palm.n));
      for (const PreparedPolygon& f : features_) {
        regions_.push_back(minkowski_sum(f.convex.v, f.convex.n, palm.v, palm.n));
        regions_.push_back(minkowski_sum(f.convex.v, f.convex.n, finger.v, finger.n));
      }
    }
    region_begin_[options_.angle_samples] = static_cast<std::uint32_t>(regions_.size());
  }
}

bool DexterousManipulationGraph::sample_clear(const Vector2& p, std::uint32_t k,
                                              const Vector2& d) const noexcept {
  if (!use_regions_) return pose_clear(p, sample_dirs_[k], d);
  if (geometry_.tray.thickness > geometry_.gripper.max_opening) return false;
  const Vector2 q = p + d;
  Aabb box;
  box.extend(p);
  box.extend(q);
  for (std::uint32_t r = region_begin_[k]; r < region_begin_[k + 1]; ++r) {
    const ConvexRegion& region = regions_[r];
    if (!region.bounds.overlaps(box)) continue;
    if (d.squaredNorm() == 0.0 ? region.contains(p) : region.hits_segment(p, q)) return false;
  }
  return true;
}

void DexterousManipulationGraph::build_nodes() {
  const auto K = static_cast<std::uint32_t>(options_.angle_samples);
  std::vector<char> feasible(K);
  point_begin_.assign(nx_ * ny_ + 1, 0);
  const double reach_limit = geometry_.gripper.max_grasp_depth() * (1.0 + 1e-9) + 1e-12;
  for (std::size_t j = 0; j < ny_; ++j) {
    for (std::size_t i = 0; i < nx_; ++i) {
      const std::size_t g = j * nx_ + i;
      point_begin_[g] = static_cast<std::uint32_t>(nodes_.size());
      const Vector2 p = grid_position(i, j);
      if (!contact_on_tray(p)) continue;
      // Deeper than the fingers reach: the palm's front edge (at p - max_grasp_depth() u) lies
      // inside the outline for every angle, so no angle fits (skips the interior's tests).
      if (geometry_.tray.outline.distance_to_boundary(p) > reach_limit) continue;
      for (std::uint32_t k = 0; k < K; ++k) {
        feasible[k] = sample_clear(p, k, Vector2::Zero()) ? 1 : 0;
      }
      for (const SampleRun& run : circular_runs(feasible)) {
        DmgNode n;
        n.p = p;
        n.samples = run;
        n.angles = run_interval(run);
        n.grid_point = static_cast<std::uint32_t>(g);
        nodes_.push_back(n);
      }
    }
  }
  point_begin_[nx_ * ny_] = static_cast<std::uint32_t>(nodes_.size());
}

AngleInterval DexterousManipulationGraph::run_interval(const SampleRun& run) const noexcept {
  if (run.count >= options_.angle_samples) return AngleInterval::full();
  return AngleInterval::from_start_width(sample_angle(run.first), sample_angle(run.count - 1));
}

bool DexterousManipulationGraph::run_contains(const SampleRun& run,
                                              std::uint32_t k) const noexcept {
  const auto K = static_cast<std::uint32_t>(options_.angle_samples);
  return (k + K - run.first) % K < run.count;
}

void DexterousManipulationGraph::try_edge(std::uint32_t a, std::uint32_t b, std::vector<char>& ok) {
  const DmgNode& na = nodes_[a];
  const DmgNode& nb = nodes_[b];
  const auto K = static_cast<std::uint32_t>(options_.angle_samples);
  const Vector2 d = nb.p - na.p;
  std::fill(ok.begin(), ok.end(), 0);
  if (!segment_on_tray(na.p, nb.p)) return;  // the contact would leave the tray part-way
  bool any = false;
  for (std::uint32_t s = 0; s < na.samples.count; ++s) {
    const std::uint32_t k = (na.samples.first + s) % K;
    if (!run_contains(nb.samples, k)) continue;
    if (sample_clear(na.p, k, d)) {
      ok[k] = 1;
      any = true;
    }
  }
  if (!any) return;
  SampleRun best{};
  for (const SampleRun& run : circular_runs(ok)) {
    if (run.count > best.count) best = run;
  }
  DmgEdge e;
  e.a = a;
  e.b = b;
  e.length = d.norm();
  e.samples = best;
  e.sweep = run_interval(best);
  e.block_first = static_cast<std::uint32_t>(edge_blocks_.size());
  for (std::uint32_t s = 0; s < best.count; ++s) {
    if (s % kSamplesPerBlock == 0) edge_blocks_.emplace_back();
    const Aabb box = swept_bounds(na.p, sample_dirs_[(best.first + s) % K], d);
    edge_blocks_.back().extend(box);
    e.bounds.extend(box);
  }
  edges_.push_back(e);
}

void DexterousManipulationGraph::build_edges() {
  std::vector<char> ok(options_.angle_samples);
  edges_.reserve(4 * nodes_.size());
  edge_blocks_.reserve(4 * nodes_.size() * (options_.angle_samples / (2 * kSamplesPerBlock) + 1));
  const long offsets[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
  const int num_offsets = options_.eight_connected ? 4 : 2;
  for (std::size_t j = 0; j < ny_; ++j) {
    for (std::size_t i = 0; i < nx_; ++i) {
      const std::size_t g = j * nx_ + i;
      if (point_begin_[g] == point_begin_[g + 1]) continue;
      for (int o = 0; o < num_offsets; ++o) {
        const long ni = static_cast<long>(i) + offsets[o][0];
        const long nj = static_cast<long>(j) + offsets[o][1];
        if (ni < 0 || nj < 0 || ni >= static_cast<long>(nx_) || nj >= static_cast<long>(ny_)) {
          continue;
        }
        const std::size_t h = static_cast<std::size_t>(nj) * nx_ + static_cast<std::size_t>(ni);
        for (std::uint32_t a = point_begin_[g]; a < point_begin_[g + 1]; ++a) {
          for (std::uint32_t b = point_begin_[h]; b < point_begin_[h + 1]; ++b) {
            try_edge(std::min(a, b), std::max(a, b), ok);
          }
        }
      }
    }
  }
  // CSR adjacency, arcs of each node sorted by head for a deterministic order.
  const std::size_t V = nodes_.size();
  arc_begin_.assign(V + 1, 0);
  for (const DmgEdge& e : edges_) {
    ++arc_begin_[e.a + 1];
    ++arc_begin_[e.b + 1];
  }
  for (std::size_t n = 0; n < V; ++n) arc_begin_[n + 1] += arc_begin_[n];
  arc_head_.assign(2 * edges_.size(), 0);
  arc_edge_.assign(2 * edges_.size(), 0);
  arc_weight_.assign(2 * edges_.size(), 0.0);
  std::vector<std::uint32_t> fill(arc_begin_.begin(), arc_begin_.end() - 1);
  for (std::uint32_t id = 0; id < edges_.size(); ++id) {
    const DmgEdge& e = edges_[id];
    for (const auto& [from, to] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
      const std::uint32_t arc = fill[from]++;
      arc_head_[arc] = to;
      arc_edge_[arc] = id;
      arc_weight_[arc] = e.length;
    }
  }
  for (std::size_t n = 0; n < V; ++n) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
    for (std::uint32_t arc = arc_begin_[n]; arc < arc_begin_[n + 1]; ++arc) {
      arcs.emplace_back(arc_head_[arc], arc_edge_[arc]);
    }
    std::sort(arcs.begin(), arcs.end());
    for (std::size_t k = 0; k < arcs.size(); ++k) {
      const std::uint32_t arc = arc_begin_[n] + static_cast<std::uint32_t>(k);
      arc_head_[arc] = arcs[k].first;
      arc_edge_[arc] = arcs[k].second;
      arc_weight_[arc] = edges_[arcs[k].second].length;
    }
  }
}

void DexterousManipulationGraph::build_components() {
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> component(nodes_.size(), kUnset);
  std::vector<std::uint32_t> stack;
  component_sizes_.clear();
  for (std::uint32_t s = 0; s < nodes_.size(); ++s) {
    if (component[s] != kUnset) continue;
    const auto c = static_cast<std::uint32_t>(component_sizes_.size());
    component_sizes_.push_back(0);
    stack.push_back(s);
    component[s] = c;
    while (!stack.empty()) {
      const std::uint32_t n = stack.back();
      stack.pop_back();
      ++component_sizes_[c];
      for (std::uint32_t arc = arc_begin_[n]; arc < arc_begin_[n + 1]; ++arc) {
        if (component[arc_head_[arc]] == kUnset) {
          component[arc_head_[arc]] = c;
          stack.push_back(arc_head_[arc]);
        }
      }
    }
  }
  for (std::uint32_t n = 0; n < nodes_.size(); ++n) nodes_[n].component = component[n];
}

void DexterousManipulationGraph::distances_from(std::uint32_t source,
                                                std::vector<double>& dist) const {
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[source] = 0.0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const auto [d, n] = heap.top();
    heap.pop();
    if (d > dist[n]) continue;
    for (std::uint32_t arc = arc_begin_[n]; arc < arc_begin_[n + 1]; ++arc) {
      const std::uint32_t m = arc_head_[arc];
      const double dm = d + arc_weight_[arc];
      if (dm < dist[m]) {
        dist[m] = dm;
        heap.push({dm, m});
      }
    }
  }
}

void DexterousManipulationGraph::build_landmarks() {
  const std::size_t V = nodes_.size();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  landmark_dist_.assign(V * kLandmarks, 0.0);
  std::vector<double> dist(V, kInf), nearest(V, kInf);
  std::vector<std::uint32_t> members;
  std::vector<std::uint32_t> first_of(component_sizes_.size(), 0);
  std::vector<char> seen(component_sizes_.size(), 0);
  for (std::uint32_t n = 0; n < V; ++n) {
    if (!seen[nodes_[n].component]) {
      seen[nodes_[n].component] = 1;
      first_of[nodes_[n].component] = n;
    }
  }
  for (std::size_t c = 0; c < component_sizes_.size(); ++c) {
    if (component_sizes_[c] < 2) continue;  // a lone node: every bound is 0
    // Members of the component (one traversal from its first node gives them all).
    std::fill(dist.begin(), dist.end(), kInf);
    distances_from(first_of[c], dist);
    members.clear();
    for (std::uint32_t n = 0; n < V; ++n) {
      if (dist[n] < kInf) members.push_back(n);
    }
    for (std::uint32_t n : members) nearest[n] = kInf;
    std::uint32_t next = first_of[c];
    double far = -1.0;
    for (std::uint32_t n : members) {
      if (dist[n] > far) {
        far = dist[n];
        next = n;
      }
    }
    for (std::size_t l = 0; l < kLandmarks; ++l) {
      for (std::uint32_t n : members) dist[n] = kInf;
      distances_from(next, dist);
      far = -1.0;
      for (std::uint32_t n : members) {
        landmark_dist_[static_cast<std::size_t>(n) * kLandmarks + l] = dist[n];
        nearest[n] = std::min(nearest[n], dist[n]);
        if (nearest[n] > far) {
          far = nearest[n];
          next = n;
        }
      }
    }
  }
}

std::vector<model::Polygon2> graspable_band_pieces(const model::TrayModel& tray,
                                                   const model::GripperModel& gripper) {
  tray.validate();
  gripper.validate();
  const model::Polygon2& outline = tray.outline;
  const std::size_t n = outline.size();
  const double depth = gripper.max_grasp_depth();
  std::vector<model::Polygon2> pieces;
  // Inward unit normals of the edges (counter-clockwise polygon: edge direction turned left).
  std::vector<Vector2> inward(n);
  for (std::size_t i = 0; i < n; ++i) inward[i] = -outline.edge_outward_normal(i);
  auto clip = [](std::vector<Vector2> poly, const Vector2& normal, double offset) {
    // Keeps the part with normal . x <= offset (Sutherland-Hodgman).
    std::vector<Vector2> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vector2& a = poly[k];
      const Vector2& b = poly[(k + 1) % poly.size()];
      const double da = normal.dot(a) - offset, db = normal.dot(b) - offset;
      if (da <= 0.0) out.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
        out.push_back(a + (da / (da - db)) * (b - a));
      }
    }
    return out;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 a = outline.vertex(i), b = outline.vertex(i + 1);
    std::vector<Vector2> strip{a, b, b + depth * inward[i], a + depth * inward[i]};
    // Bisector at a (between edge i-1 and i) and at b (between edge i and i+1): keep edge i's side.
    const Vector2 bis_a = (inward[(i + n - 1) % n] + inward[i]).normalized();
    const Vector2 bis_b = (inward[i] + inward[(i + 1) % n]).normalized();
    // Line through a along bis_a; edge i's side contains b.
    Vector2 na(-bis_a.y(), bis_a.x());
    if (na.dot(b - a) > 0.0) na = -na;
    strip = clip(strip, na, na.dot(a));
    Vector2 nb(-bis_b.y(), bis_b.x());
    if (nb.dot(a - b) > 0.0) nb = -nb;
    strip = clip(strip, nb, nb.dot(b));
    if (strip.size() >= 3) {
      pieces.emplace_back(strip, "graspable band piece " + std::to_string(i), 1e-12);
    }
  }
  return pieces;
}

}  // namespace wrench_balancing::planning
