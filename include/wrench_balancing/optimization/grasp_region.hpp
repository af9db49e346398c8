#pragma once
/// @file
/// Grasp regions g_i(p_i) <= 0 of Problem 1 (eq. 10): a union of convex polygons in the tray
/// plane (x, y of T) [m]. Each convex piece is the set A p - b <= 0 (rows of A are outward unit
/// normals, so a constraint value is a signed distance to an edge line in metres and its Jacobian
/// is A). Presets: two rectangles as in Fig. 3, each grasp on its own side of the tray (the force
/// balancing experiments), and any list of convex pieces (the hook for the DMG's graspable band).

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/polygon.hpp>
#include <wrench_balancing/model/tray.hpp>

namespace wrench_balancing::optimization {

/// One convex piece of a grasp region with its half-planes A p <= b.
struct ConvexPiece {
  model::Polygon2 polygon;
  Eigen::Matrix<double, Eigen::Dynamic, 2> A;  ///< outward unit normals, one row per edge
  Eigen::VectorXd b;                           ///< offsets [m]

  /// max_k (A_k p - b_k): <= 0 inside, the distance beyond the worst edge line outside [m].
  double violation(const Vector2& p) const noexcept { return (A * p - b).maxCoeff(); }
  /// The point of the piece nearest to p (p itself when inside).
  Vector2 closest_point(const Vector2& p) const noexcept;
};

/// A grasp region: the union of convex pieces.
class GraspRegion {
 public:
  /// Smallest area a piece may have [m^2] (1 mm^2): anything thinner is degenerate.
  static constexpr double kMinPieceArea = 1e-6;

  GraspRegion() = default;

  /// The union of the given convex pieces (the hook the DMG uses to supply the graspable band).
  /// @throws std::invalid_argument naming `what` and the piece when the list is empty, a piece
  ///         has fewer than 3 vertices, is not convex, or has an area below kMinPieceArea.
  explicit GraspRegion(const std::vector<model::Polygon2>& pieces,
                       const std::string& what = "grasp region");

  /// The axis-aligned rectangle [x_min, x_max] x [y_min, y_max] [m].
  static GraspRegion rectangle(double x_min, double y_min, double x_max, double y_max,
                               const std::string& what = "grasp region");

  const std::vector<ConvexPiece>& pieces() const noexcept { return pieces_; }
  std::size_t size() const noexcept { return pieces_.size(); }
  bool empty() const noexcept { return pieces_.empty(); }

  /// min over pieces of the piece violation: <= 0 inside the region [m].
  double violation(const Vector2& p) const noexcept {
    double v = std::numeric_limits<double>::infinity();
    for (const auto& piece : pieces_) v = std::min(v, piece.violation(p));
    return v;
  }
  /// True when p lies in the region within `tolerance` [m].
  bool contains(const Vector2& p, double tolerance = 1e-9) const noexcept {
    return violation(p) <= tolerance;
  }
  /// The region's point nearest to p, and the index of its piece.
  std::pair<Vector2, std::size_t> closest_point(const Vector2& p) const noexcept;
  /// Lower-left and upper-right corners of the region's bounding box [m].
  std::pair<Vector2, Vector2> bounding_box() const noexcept;

 private:
  std::vector<ConvexPiece> pieces_;
};

/// The two regions of Problem 1: grasp 1 (right arm, the tray's -x side), grasp 2 (left arm, +x).
struct GraspRegions {
  GraspRegion region1;
  GraspRegion region2;
};

/// Fig. 3's preset: one rectangle at each short end of the tray's bounding box, `depth` deep
/// along x from the end and inset by `margin` from every side [m]. depth <= 0 means a third of
/// the tray's length.
GraspRegions rectangle_regions(const model::TrayModel& tray, double depth = 0.0,
                               double margin = 0.005);

/// The graspable band along a convex tray outline: grasp points between `min_depth` and
/// `max_depth` inward from the edge [m], one convex trapezoid per outline edge.
/// @throws std::invalid_argument when the outline is not convex or the depths are not
///         0 <= min_depth < max_depth with the band fitting inside the outline.
std::vector<model::Polygon2> edge_band_pieces(const model::Polygon2& outline, double min_depth,
                                              double max_depth);

/// The force-balancing experiments' preset: each grasp stays on its side of the tray (grasp 1 at
/// x <= 0, grasp 2 at x >= 0 in T), inside the graspable band of depth [min_depth, max_depth];
/// max_depth <= 0 means the gripper's deepest grasp (GripperModel::max_grasp_depth()).
/// `exclude_edges` lists outline edges (edge i joins vertex i to i+1) whose band piece is left
/// out, e.g. an edge the arms cannot reach with the approach the planner chooses.
GraspRegions side_regions(const model::TrayModel& tray, const model::GripperModel& gripper,
                          double min_depth = 0.005, double max_depth = 0.0,
                          const std::vector<std::size_t>& exclude_edges = {});

/// `pieces` without the entries whose index is listed in `exclude` (indices past the end are
/// ignored).
std::vector<model::Polygon2> without_pieces(const std::vector<model::Polygon2>& pieces,
                                            const std::vector<std::size_t>& exclude);

/// Keeps the part of each piece with normal . p <= offset (normal need not be unit), dropping
/// pieces left with less than GraspRegion::kMinPieceArea.
std::vector<model::Polygon2> clip_pieces(const std::vector<model::Polygon2>& pieces,
                                         const Vector2& normal, double offset);

/// The parts of a region near allowed grid points (e.g. the DMG nodes an arm can reach), for
/// Problem 1 to pick only targets the planner can execute: every point of the result lies
/// within half a diagonal cell of an allowed point. In each piece's axes (along its longest
/// edge, for an edge band the tray's edge, and across it) the points within half a `spacing` of
/// the piece fall into rows one spacing apart; each row's runs without a gap wider than 1.5
/// `spacing` keep the piece's slice one spacing wide across the row, from half a spacing before
/// the run's first point to half a spacing after its last; runs of consecutive rows whose ends
/// agree within 1.5 spacings merge into one slice over their common extent (Problem 1 runs its
/// starts for every pair of pieces, so fewer pieces plan faster). Pieces without a point are
/// dropped; the result may be empty. Grid points should lie on the rows (an axis-aligned grid for
/// axis-aligned edges); elsewhere the slices still cover the points, with gaps between rows.
/// @throws std::invalid_argument for a non-positive spacing.
std::vector<model::Polygon2> cut_to_points(const GraspRegion& region,
                                           const std::vector<Vector2>& points, double spacing);

/// Keeps the part of each piece on one side of the line x = x_split (x <= x_split when `lower`),
/// dropping pieces left with less than GraspRegion::kMinPieceArea.
std::vector<model::Polygon2> clip_pieces_x(const std::vector<model::Polygon2>& pieces,
                                           double x_split, bool lower);

}  // namespace wrench_balancing::optimization
