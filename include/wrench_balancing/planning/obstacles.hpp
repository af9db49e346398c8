#pragma once
/// @file
/// Obstacles for DMG queries: objects placed on the tray and the other gripper's footprint
/// (ADDGRIPPEROBSTACLE / REMOVEGRIPPEROBSTACLE of Algorithm 1). An obstacle is a footprint in
/// the tray plane [m]; an edge of the DMG "crosses" it when the swept finger body or palm
/// (footprint.hpp) touches it at every angle of the edge's sweep. Heights are not used: an
/// object on the top face blocks the top finger wherever its footprint is, and the palm where the
/// footprint overhangs the tray (conservative: a low object under a raised palm still counts).
/// The obstacle set is passed to each query; the graph itself is never modified.

#include <cstddef>
#include <string>
#include <vector>

#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/polygon.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/planning/footprint.hpp>

namespace wrench_balancing::planning {

/// What an obstacle is, for reports.
enum class ObstacleKind { kObject, kGripper };

struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::kObject;
  model::Polygon2 footprint;  ///< in the tray plane [m]
  Aabb bounds;                ///< bounding box of `footprint` [m]
  PreparedPolygon prepared;   ///< `footprint` prepared for the collision tests
};

/// How a query treats an edge that crosses an obstacle.
enum class ObstaclePolicy {
  kRemove,   ///< strict: the edge is not traversable
  kPenalize  ///< the paper's choice: the edge's cost is multiplied by `penalty_factor`
};

/// The convex hull of `polygon` grown by `clearance` [m]: it contains every point within
/// `clearance` of the polygon (edges moved out by it, corners mitred, a corner turning by more
/// than 90 degrees with two mitres) and no point farther than sqrt(2) x clearance from the hull.
/// clearance = 0 gives the hull.
model::Polygon2 grown_hull(const model::Polygon2& polygon, double clearance);

/// A set of obstacles for one query.
class ObstacleSet {
 public:
  /// Adds an arbitrary footprint [m].
  void add(std::string name, ObstacleKind kind, model::Polygon2 footprint);
  /// Adds an object standing on the tray's top face; with a clearance [m], its footprint's
  /// convex hull grown by it (grown_hull()), so that paths keep that far from it.
  /// @throws std::invalid_argument for a negative or non-finite clearance.
  void add_object(const model::PlacedObject& object, double clearance = 0.0);
  void add_objects(const std::vector<model::PlacedObject>& objects, double clearance = 0.0) {
    for (const auto& o : objects) add_object(o, clearance);
  }
  /// ADDGRIPPEROBSTACLE: the holding gripper's finger body and palm at grasp (p, theta), grown
  /// by `clearance` [m].
  /// @throws std::invalid_argument for a negative or non-finite clearance.
  void add_gripper(const model::GripperModel& gripper, const Vector2& p, double theta,
                   double clearance = 0.0);
  /// REMOVEGRIPPEROBSTACLE: drops every gripper obstacle, keeps the objects.
  void remove_grippers();

  std::size_t size() const noexcept { return obstacles_.size(); }
  bool empty() const noexcept { return obstacles_.empty(); }
  const std::vector<Obstacle>& obstacles() const noexcept { return obstacles_; }

  /// True when the convex shape touches any obstacle.
  bool hits(const ConvexShape& shape) const noexcept {
    const Aabb box = shape.bounds();
    for (const Obstacle& o : obstacles_) {
      if (o.prepared.touches(shape, box)) return true;
    }
    return false;
  }
  /// True when some obstacle's bounding box overlaps `box`.
  bool may_hit(const Aabb& box) const noexcept {
    for (const Obstacle& o : obstacles_) {
      if (box.overlaps(o.bounds)) return true;
    }
    return false;
  }

 private:
  std::vector<Obstacle> obstacles_;
};

}  // namespace wrench_balancing::planning
