#pragma once
/// @file
/// The Dexterous Manipulation Graph (DMG) of a tray for one parallel gripper (Section III-C-2 of
/// the paper, after Cruciani et al. 2018). Contact points p are sampled on a grid over the tray
/// (cell centres, spacing `resolution` [m]); at each point the approach angles theta at which
/// the gripper fits are sampled (`angle_samples` per turn). A configuration (p, theta) fits when
///   - p is on the tray (inside the outline, not in a hole),
///   - the finger body clears every feature: top-face features block the top finger, bottom-face
///     features the opposite finger (both fingers share the footprint of footprint.hpp),
///   - the palm clears the tray outline and every feature (so the finger joints are off the tray
///     and the contact is no deeper than max_grasp_depth()),
///   - the tray is thinner than the gripper's maximum opening.
/// Each point's feasible angles split into circular runs; each run is one node <p_n, A_n>.
/// Runs that pass through theta = 0 are one node. Points with no feasible angle have no node.
/// An edge joins nodes at neighbouring grid points (8-neighbourhood) when the contact stays on the
/// tray along the whole slide (a diagonal edge cannot cut across a notch or a hole between grid
/// points) and the gripper can slide between them at a common angle with the swept finger and
/// palm feasible; the edge keeps the
/// longest run of such angles (its `sweep`) and the slide length as its cost.
/// build() also stores, for A*, the obstacle-free distances from kLandmarks landmark nodes per
/// component to every node (landmark_bound()).
/// The graph is constant after build(): queries take a separate workspace (shortest_path.hpp).
/// Node ids are stable: grid points row by row (y, then x, increasing), runs by start angle.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/polygon.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/planning/angle_interval.hpp>
#include <wrench_balancing/planning/footprint.hpp>

namespace wrench_balancing::planning {

/// Discretisation of the DMG.
struct DmgOptions {
  double resolution = 0.005;       ///< grid spacing of contact points [m]
  std::size_t angle_samples = 72;  ///< approach angles per full turn (72: every 5 deg)
  bool eight_connected = true;     ///< also join diagonal neighbours

  /// @throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// A run of consecutive angle samples: first index and count (count == K is the full circle).
struct SampleRun {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

/// A DMG node <p_n, A_n>.
struct DmgNode {
  Vector2 p = Vector2::Zero();   ///< contact point p_n in the tray plane [m]
  AngleInterval angles;          ///< A_n: the approach angles of the run [rad]
  SampleRun samples;             ///< A_n as angle-sample indices
  std::uint32_t grid_point = 0;  ///< index of p_n in the contact grid
  std::uint32_t component = 0;   ///< connected component id (0 = the one with node 0)
};

/// An undirected DMG edge e_nm.
struct DmgEdge {
  std::uint32_t a = 0, b = 0;     ///< node ids, a < b
  double length = 0.0;            ///< |p_a - p_b| [m], the edge cost
  AngleInterval sweep;            ///< angles at which the slide is feasible (subset of A_a ∩ A_b)
  SampleRun samples;              ///< `sweep` as angle-sample indices
  Aabb bounds;                    ///< bounding box of the swept finger and palm over `sweep` [m]
  std::uint32_t block_first = 0;  ///< first of the edge's per-block bounds (edge_block_bounds)
};

/// Graph queries that need the geometry (obstacle tests) share this context.
struct DmgGeometry {
  model::TrayModel tray;
  model::GripperModel gripper;
};

class DexterousManipulationGraph {
 public:
  DexterousManipulationGraph() = default;

  /// Builds the DMG. @throws std::invalid_argument for an invalid tray, gripper or options.
  static DexterousManipulationGraph build(const model::TrayModel& tray,
                                          const model::GripperModel& gripper,
                                          const DmgOptions& options = {});

  // ---- size and elements -------------------------------------------------------------------
  std::size_t num_nodes() const noexcept { return nodes_.size(); }
  std::size_t num_edges() const noexcept { return edges_.size(); }
  /// Directed arcs in the CSR adjacency (twice the edges).
  std::size_t num_arcs() const noexcept { return arc_head_.size(); }
  std::size_t num_components() const noexcept { return component_sizes_.size(); }
  const DmgNode& node(std::uint32_t id) const noexcept { return nodes_[id]; }
  const DmgEdge& edge(std::uint32_t id) const noexcept { return edges_[id]; }
  const std::vector<DmgNode>& nodes() const noexcept { return nodes_; }
  const std::vector<DmgEdge>& edges() const noexcept { return edges_; }
  /// Nodes in each component, indexed by component id.
  const std::vector<std::uint32_t>& component_sizes() const noexcept { return component_sizes_; }

  // ---- CSR adjacency: arcs of node n are [arc_begin(n), arc_begin(n + 1)) --------------------
  std::uint32_t arc_begin(std::uint32_t n) const noexcept { return arc_begin_[n]; }
  std::uint32_t arc_head(std::uint32_t arc) const noexcept { return arc_head_[arc]; }
  std::uint32_t arc_edge(std::uint32_t arc) const noexcept { return arc_edge_[arc]; }
  double arc_weight(std::uint32_t arc) const noexcept { return arc_weight_[arc]; }
  const std::vector<std::uint32_t>& arc_begins() const noexcept { return arc_begin_; }
  const std::vector<std::uint32_t>& arc_heads() const noexcept { return arc_head_; }
  const std::vector<double>& arc_weights() const noexcept { return arc_weight_; }

  // ---- landmarks (ALT lower bounds for goal-directed search) --------------------------------
  /// Landmarks per component: each component has up to this many landmark nodes, chosen by
  /// farthest-point selection; slot l of a node holds its distance from its component's l-th
  /// landmark (obstacle-free edge lengths) [m].
  static constexpr std::size_t kLandmarks = 8;
  /// Obstacle-free distances of node n from the landmarks of its component: kLandmarks values [m].
  const double* landmark_distances(std::uint32_t n) const noexcept {
    return landmark_dist_.data() + static_cast<std::size_t>(n) * kLandmarks;
  }
  /// A lower bound on the obstacle-free distance between nodes n and m of one component,
  /// max_l |d(l, n) - d(l, m)| (triangle inequality) [m]. Obstacles only raise costs, so it
  /// bounds every query's cost too.
  double landmark_bound(std::uint32_t n, std::uint32_t m) const noexcept {
    const double* a = landmark_distances(n);
    const double* b = landmark_distances(m);
    double h = 0.0;
    for (std::size_t l = 0; l < kLandmarks; ++l) h = std::max(h, std::abs(a[l] - b[l]));
    return h;
  }

  // ---- discretisation ------------------------------------------------------------------------
  const DmgOptions& options() const noexcept { return options_; }
  const model::TrayModel& tray() const noexcept { return geometry_.tray; }
  const model::GripperModel& gripper() const noexcept { return geometry_.gripper; }
  std::size_t grid_nx() const noexcept { return nx_; }
  std::size_t grid_ny() const noexcept { return ny_; }
  /// Angle of sample k [rad].
  double sample_angle(std::uint32_t k) const noexcept {
    return kTwoPi * static_cast<double>(k) / static_cast<double>(options_.angle_samples);
  }
  /// Position of grid point (i, j) [m].
  Vector2 grid_position(std::size_t i, std::size_t j) const noexcept {
    return origin_ + options_.resolution * Vector2(static_cast<double>(i), static_cast<double>(j));
  }
  /// Nodes at grid point g: ids [first, last).
  std::pair<std::uint32_t, std::uint32_t> nodes_at_grid_point(std::size_t g) const noexcept {
    return {point_begin_[g], point_begin_[g + 1]};
  }

  /// True when the gripper fits at (p, theta) on the tray (the node test above).
  bool configuration_feasible(const Vector2& p, double theta) const noexcept {
    return contact_on_tray(p) && pose_clear(p, theta, Vector2::Zero());
  }

  /// Grid points with at least one node, nearest first, within `max_distance` of p [m]; calls
  /// visit(grid_point) until it returns true. Returns false when nothing accepted.
  template <typename Visitor>
  bool visit_grid_points_near(const Vector2& p, double max_distance, Visitor&& visit) const {
    if (nodes_.empty() || !p.allFinite()) return false;
    const double h = options_.resolution;
    const long ci = std::lround((p.x() - origin_.x()) / h);
    const long cj = std::lround((p.y() - origin_.y()) / h);
    const long r = static_cast<long>(std::ceil(max_distance / h)) + 1;
    struct Candidate {
      double d;
      std::size_t g;
    };
    std::vector<Candidate> candidates;
    for (long j = std::max(0L, cj - r); j <= std::min(static_cast<long>(ny_) - 1, cj + r); ++j) {
      for (long i = std::max(0L, ci - r); i <= std::min(static_cast<long>(nx_) - 1, ci + r); ++i) {
        const std::size_t g = static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i);
        if (point_begin_[g] == point_begin_[g + 1]) continue;
        const double d =
            (grid_position(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) - p).norm();
        if (d <= max_distance) candidates.push_back({d, g});
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return a.d < b.d || (a.d == b.d && a.g < b.g);
    });
    for (const auto& c : candidates) {
      if (visit(c.g)) return true;
    }
    return false;
  }

  /// The node at the grid point nearest to p (within max_distance [m]) whose A_n contains theta
  /// within `angle_tolerance` [rad]; returns false when there is none.
  bool find_node(const Vector2& p, double theta, double max_distance, double angle_tolerance,
                 std::uint32_t& node_out) const;

  /// Angle samples per precomputed bounding box of an edge's sweep (coarse obstacle culling).
  static constexpr std::uint32_t kSamplesPerBlock = 8;
  /// Bounding box of the swept finger and palm of edge e for sweep samples
  /// [b * kSamplesPerBlock, (b + 1) * kSamplesPerBlock) counted from the sweep's first sample.
  const Aabb& edge_block_bounds(std::uint32_t e, std::uint32_t b) const noexcept {
    return edge_blocks_[edges_[e].block_first + b];
  }

  /// Bounding box of the finger body and palm at (p, u = (cos theta, sin theta)), slid by d [m].
  Aabb swept_bounds(const Vector2& p, const Vector2& u, const Vector2& d) const noexcept {
    Aabb box = finger_shape(geometry_.gripper, p, u).bounds();
    box.extend(palm_shape(geometry_.gripper, p, u).bounds());
    box.extend(Aabb{box.lo + d, box.hi + d});
    return box;
  }

  /// True when the contact point is on the tray: inside the outline and not in a hole.
  bool contact_on_tray(const Vector2& p) const noexcept;
  /// True when the contact stays on the tray along the whole slide from a to b: both ends on it
  /// and the segment crosses neither the outline (a notch) nor a hole's boundary [m].
  bool segment_on_tray(const Vector2& a, const Vector2& b) const noexcept;

  /// True when the gripper at (p, theta), slid by d [m] at that angle, keeps its finger body clear
  /// of all features and its palm clear of the outline and features (the swept hull when d != 0).
  bool pose_clear(const Vector2& p, double theta, const Vector2& d) const noexcept {
    return pose_clear(p, Vector2(std::cos(theta), std::sin(theta)), d);
  }
  /// pose_clear() for the approach direction u = (cos theta, sin theta).
  bool pose_clear(const Vector2& p, const Vector2& u, const Vector2& d) const noexcept;

  /// Unit approach direction of angle sample k.
  const Vector2& sample_direction(std::uint32_t k) const noexcept { return sample_dirs_[k]; }

 private:
  void build_grid();
  /// pose_clear() at angle sample k, through the configuration-space regions when available.
  bool sample_clear(const Vector2& p, std::uint32_t k, const Vector2& d) const noexcept;
  void build_nodes();
  AngleInterval run_interval(const SampleRun& run) const noexcept;
  bool run_contains(const SampleRun& run, std::uint32_t k) const noexcept;
  void try_edge(std::uint32_t a, std::uint32_t b, std::vector<char>& ok);
  void build_edges();
  void build_components();
  /// Obstacle-free single-source distances (lazy binary heap; build time only).
  void distances_from(std::uint32_t source, std::vector<double>& dist) const;
  /// Farthest-point landmarks per component (first: farthest from the component's first node).
  void build_landmarks();

  DmgGeometry geometry_;
  DmgOptions options_;
  std::size_t nx_ = 0, ny_ = 0;
  Vector2 origin_ = Vector2::Zero();
  PreparedPolygon outline_;
  std::vector<PreparedPolygon> features_;
  std::vector<Vector2> sample_dirs_;
  bool use_regions_ = false;
  std::vector<ConvexRegion> regions_;
  std::vector<std::uint32_t> region_begin_;
  std::vector<DmgNode> nodes_;
  std::vector<std::uint32_t> point_begin_;
  std::vector<DmgEdge> edges_;
  std::vector<Aabb> edge_blocks_;
  std::vector<std::uint32_t> arc_begin_, arc_head_, arc_edge_;
  std::vector<double> arc_weight_;
  std::vector<std::uint32_t> component_sizes_;
  std::vector<double> landmark_dist_;  // kLandmarks per node, node-major
};

using Dmg = DexterousManipulationGraph;

/// The part of the tray a gripper can pinch, as convex pieces for the optimiser's region
/// constraint g_i(p_i) <= 0 (one trapezoid per outline edge: the strip of depth max_grasp_depth()
/// along the edge, cut at each vertex by the angle bisector). Features and holes are not
/// subtracted, as in the paper's optimiser step. For non-convex outlines a strip may reach past a
/// reflex vertex into the tray's interior; pieces are always convex and inside the strip.
std::vector<model::Polygon2> graspable_band_pieces(const model::TrayModel& tray,
                                                   const model::GripperModel& gripper);

}  // namespace wrench_balancing::planning
