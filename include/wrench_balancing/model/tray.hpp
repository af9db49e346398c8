#pragma once
/// @file
/// The tray and what is on it. Tray frame T: origin at the centre of the tray's top surface,
/// z along the top surface's outward normal n, x along the tray's long side. The paper's tray is a
/// 300 x 200 mm aluminium plate of 186 g. Everything in SI units.

#include <cmath>
#include <string>
#include <vector>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/model/polygon.hpp>

namespace wrench_balancing::model {

/// Which face of the tray a feature sits on.
enum class TrayFace { kTop, kBottom };

/// Something rigidly part of the tray that a finger may not lie on: a foot, a handle, a rim.
struct TrayFeature {
  std::string name;
  Polygon2 footprint;  ///< in the tray plane (x, y of T) [m]
  TrayFace face = TrayFace::kBottom;
  double height = 0.0;  ///< how far it protrudes from its face [m]
};

/// A rigid tray of uniform thickness.
struct TrayModel {
  Polygon2 outline;                   ///< outer boundary in the tray plane [m]
  std::vector<Polygon2> holes;        ///< through-holes (no finger can pinch there)
  std::vector<TrayFeature> features;  ///< feet, handles, rims
  double thickness = 0.002;           ///< plate thickness [m]
  double mass = 0.186;                ///< the tray's own mass [kg], COM at the outline centroid

  /// The paper's tray: 300 x 200 mm, 2 mm plate, 186 g, no features.
  static TrayModel paper_tray() {
    TrayModel tray;
    tray.outline = Polygon2::rectangle(-0.15, -0.10, 0.15, 0.10, "paper tray outline");
    return tray;
  }

  /// Unit normal of the top surface in T.
  static Vector3 normal() noexcept { return Vector3::UnitZ(); }

  /// Checks the geometry; throws std::invalid_argument naming the bad field.
  void validate() const {
    if (outline.size() < 3) throw_invalid_argument("TrayModel", "outline", "empty", "is required");
    if (!(thickness > 0.0) || !std::isfinite(thickness)) {
      throw_invalid_argument("TrayModel", "thickness", thickness, "must be positive and finite");
    }
    if (!(mass >= 0.0) || !std::isfinite(mass)) {
      throw_invalid_argument("TrayModel", "mass", mass, "must be non-negative and finite");
    }
    for (std::size_t i = 0; i < holes.size(); ++i) {
      for (const auto& v : holes[i].vertices()) {
        if (!outline.contains(v)) {
          throw_invalid_argument("TrayModel", "holes[" + std::to_string(i) + "]", "outside",
                                 "every hole must lie inside the outline");
        }
      }
    }
    for (const auto& f : features) {
      if (!(f.height >= 0.0) || !std::isfinite(f.height)) {
        throw_invalid_argument("TrayModel", "feature '" + f.name + "' height", f.height,
                               "must be non-negative and finite");
      }
    }
  }
};

/// An object placed on the tray's top face.
struct PlacedObject {
  std::string name;
  Polygon2 footprint;             ///< in the tray plane [m]
  double height = 0.0;            ///< [m]
  double mass = 0.0;              ///< [kg]
  Vector2 com = Vector2::Zero();  ///< COM projected on the tray plane [m] (usually the centroid)

  /// A box-shaped object of the given size centred at `centre` (its COM), rotated by `yaw`.
  static PlacedObject box(std::string name, const Vector2& centre, double length, double width,
                          double height, double mass, double yaw = 0.0) {
    PlacedObject o;
    o.footprint = Polygon2::oriented_rectangle(centre, length, width, yaw, "object '" + name + "'");
    o.name = std::move(name);
    o.height = height;
    o.mass = mass;
    o.com = centre;
    return o;
  }
};

/// Total load on the grasps: the tray's weight plus its objects'. `p_com` is the combined COM
/// projected on the top surface (z = 0 in T); `f_com` the combined weight in T for a tray whose
/// normal makes the given gravity direction (default: level tray, gravity along -n).
struct TrayLoad {
  double mass = 0.0;                ///< [kg]
  Vector3 p_com = Vector3::Zero();  ///< [m]
  Vector3 f_com = Vector3::Zero();  ///< [N]
};

inline TrayLoad combined_load(const TrayModel& tray, const std::vector<PlacedObject>& objects,
                              const Vector3& gravity_T = Vector3(0, 0, -kStandardGravity)) {
  TrayLoad load;
  Vector2 weighted = tray.mass * tray.outline.centroid();
  load.mass = tray.mass;
  for (const auto& o : objects) {
    weighted += o.mass * o.com;
    load.mass += o.mass;
  }
  if (load.mass > 0.0) {
    const Vector2 c = weighted / load.mass;
    load.p_com = Vector3(c.x(), c.y(), 0.0);
  }
  load.f_com = load.mass * gravity_T;
  return load;
}

}  // namespace wrench_balancing::model
