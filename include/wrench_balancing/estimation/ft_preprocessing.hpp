#pragma once
/// @file
/// From a raw wrist force-torque sample to the wrench the tray exerts on the gripper at the grasp
/// point, in the tray frame T (the input of the COM filter, eq. 13). Header-only, noexcept,
/// no allocation.
///
/// Frames (docs/conventions.md): B robot base, S the sensor (origin So = its measurement origin),
/// T the tray, G the grasp point on the tray surface. X_BS comes from forward kinematics, X_BT
/// from vision, p_TG is the grasp point in T.
///
/// Signs. A reading in the kLoadOnSensor convention is the wrench that everything below the
/// sensor (gripper + the tray's share) exerts on the sensor, at So, in S, plus a constant bias.
/// A mass m hanging still below the sensor thus reads force m g_S (pointing down) and torque
/// c_S x m g_S about So. Sensors that report the opposite (the wrench the sensor exerts on its
/// tool) use kSensorOnLoad, and their readings are negated first, before anything else (so bias
/// and tool calibration live in the kLoadOnSensor convention). Steps:
///   1. F_b = F_raw - bias                                   (bias removal)
///   2. F_load = F_b - [m_t g_S ; c_S x m_t g_S], g_S = R_BS^T g_B    (tool gravity)
///      F_load is the wrench the tray exerts on the gripper, carried to the sensor by the rigid,
///      static gripper: the same force, torque about So.
///   3. F_G_S = F_load shifted to G: tau_G = tau_So - p_SoG x f, p_SoG = R_BS^T (X_BT p_TG - p_BS)
///   4. F_G_T = [R_TS f ; R_TS tau_G], R_TS = R_BT^T R_BS
/// F_G_T is (f_i, tau_i) of the paper: what the tray exerts on gripper i about p_i.

#include <cmath>
#include <cstdint>

#include <wrench_balancing/core/status.hpp>
#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/core/wrench.hpp>

namespace wrench_balancing::estimation {

/// Which wrench the sensor reports.
enum class ReadingSign : std::uint8_t {
  kLoadOnSensor,  ///< the wrench the tool side exerts on the sensor (the library's convention)
  kSensorOnLoad,  ///< the wrench the sensor exerts on the tool side: negated on input
};

/// The tool below sensor S (gripper, flange): its weight and the sensor's bias.
struct ToolParameters {
  double mass = 0.0;                ///< tool mass [kg]
  Vector3 p_SoC = Vector3::Zero();  ///< tool COM from the sensor origin So, in S [m]
  Wrench bias_S = Wrench::zero();   ///< reading with no load, at So in S [N, N m]
};

/// Gravity and sign settings of the preprocessing.
struct FtPreprocessingOptions {
  Vector3 gravity_B = Vector3(0.0, 0.0, -kStandardGravity);  ///< gravity in B [m/s^2]
  ReadingSign reading_sign = ReadingSign::kLoadOnSensor;
};

/// One raw sample of one arm with the poses it needs.
struct RawWrenchSample {
  Wrench F_So_S_raw;                                 ///< raw reading at So, in S
  RigidTransform X_BS = RigidTransform::Identity();  ///< sensor pose in B (forward kinematics)
  RigidTransform X_BT = RigidTransform::Identity();  ///< tray pose in B (vision)
  Vector3 p_TG = Vector3::Zero();                    ///< grasp point in T [m]
};

/// Every step of preprocess_wrench(); meaningful only when status == Status::kOk.
struct PreprocessedWrench {
  Status status = Status::kInvalidInput;  ///< kOk or kInvalidInput (NaN/Inf input)
  /// True when status is kOk: the data is valid (core/status.hpp).
  [[nodiscard]] bool ok() const noexcept { return wrench_balancing::ok(status); }
  Wrench F_So_S_unbiased;  ///< step 1: reading (kLoadOnSensor) minus bias, at So in S
  Wrench F_So_S_load;      ///< step 2: minus the tool's weight: the tray's wrench, at So in S
  Vector3 p_SoG_S = Vector3::Zero();  ///< grasp point from So, in S [m]
  Wrench F_G_S;                       ///< step 3: the tray's wrench at G, in S
  Wrench F_G_T;  ///< step 4: the tray's wrench at G, in T: (f_i, tau_i) of eq. (13)
};

/// The wrench the tool's weight exerts on the sensor, at So in S (kLoadOnSensor).
inline Wrench tool_gravity_wrench(const ToolParameters& tool, const RotationMatrix& R_BS,
                                  const Vector3& gravity_B) noexcept {
  const Vector3 f = tool.mass * (R_BS.transpose() * gravity_B);  // m g_S
  return Wrench(f, tool.p_SoC.cross(f));
}

/// Runs steps 1-4 of the file comment for one arm.
inline PreprocessedWrench preprocess_wrench(const RawWrenchSample& sample,
                                            const ToolParameters& tool,
                                            const FtPreprocessingOptions& options = {}) noexcept {
  PreprocessedWrench out;
  if (!sample.F_So_S_raw.all_finite() || !sample.X_BS.matrix().allFinite() ||
      !sample.X_BT.matrix().allFinite() || !sample.p_TG.allFinite() || !std::isfinite(tool.mass) ||
      !tool.p_SoC.allFinite() || !tool.bias_S.all_finite() || !options.gravity_B.allFinite()) {
    out.status = Status::kInvalidInput;
    return out;
  }
  const Wrench reading =
      options.reading_sign == ReadingSign::kSensorOnLoad ? -sample.F_So_S_raw : sample.F_So_S_raw;
  const RotationMatrix R_BS = sample.X_BS.linear();
  out.F_So_S_unbiased = reading - tool.bias_S;  // step 1
  out.F_So_S_load = out.F_So_S_unbiased - tool_gravity_wrench(tool, R_BS, options.gravity_B);  // 2
  const Vector3 p_BG = sample.X_BT * sample.p_TG;
  out.p_SoG_S = R_BS.transpose() * (p_BG - sample.X_BS.translation());
  out.F_G_S = out.F_So_S_load.shifted(out.p_SoG_S);  // step 3
  const RotationMatrix R_TS = sample.X_BT.linear().transpose() * R_BS;
  out.F_G_T = out.F_G_S.rotated(R_TS);  // step 4
  out.status = Status::kOk;
  return out;
}

/// The inverse of preprocess_wrench(): the raw reading a sensor at X_BS would give when the tray
/// exerts F_G_T at p_TG (for simulation and tests). No noise is added.
inline Wrench synthesize_raw_reading(const Wrench& F_G_T, const Vector3& p_TG,
                                     const RigidTransform& X_BS, const RigidTransform& X_BT,
                                     const ToolParameters& tool,
                                     const FtPreprocessingOptions& options = {}) noexcept {
  const RotationMatrix R_BS = X_BS.linear();
  const RotationMatrix R_ST = R_BS.transpose() * X_BT.linear();
  const Wrench F_G_S = F_G_T.rotated(R_ST);
  const Vector3 p_SoG_S = R_BS.transpose() * (X_BT * p_TG - X_BS.translation());
  const Wrench F_So_S = F_G_S.shifted(-p_SoG_S);  // from G back to So
  const Wrench reading = F_So_S + tool_gravity_wrench(tool, R_BS, options.gravity_B) + tool.bias_S;
  return options.reading_sign == ReadingSign::kSensorOnLoad ? -reading : reading;
}

}  // namespace wrench_balancing::estimation
