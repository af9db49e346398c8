#pragma once
/// @file
/// Tool calibration: the 10-parameter linear least-squares fit of the tool below a wrist F/T
/// sensor (mass m, first moment m c_S, force bias b_f, torque bias b_tau) from readings taken with
/// the tool alone, held still at several wrist orientations R_BS. The model of each reading
/// (kLoadOnSensor convention, see ft_preprocessing.hpp), with g_S = R_BS^T g_B:
///   f   = m g_S + b_f
///   tau = (m c_S) x g_S + b_tau = -S(g_S) (m c_S) + b_tau
/// is linear in theta = [m, m c_S (3), b_f (3), b_tau (3)]: 6 rows per orientation. Not a
/// real-time function (it allocates); throws std::invalid_argument on bad or unexciting input.

#include <array>
#include <vector>

#include <wrench_balancing/core/types.hpp>
#include <wrench_balancing/core/wrench.hpp>
#include <wrench_balancing/estimation/ft_preprocessing.hpp>

namespace wrench_balancing::estimation {

/// One static reading of the unloaded tool.
struct ToolCalibrationSample {
  Wrench F_So_S;  ///< reading (already sign-corrected) at So, in S
  RotationMatrix R_BS = RotationMatrix::Identity();  ///< sensor orientation in B
};

/// Settings of calibrate_tool().
struct ToolCalibrationOptions {
  Vector3 gravity_B = Vector3(0.0, 0.0, -kStandardGravity);  ///< gravity in B [m/s^2]
  /// Largest accepted condition number of the column-normalised regressor; above it the
  /// orientations do not excite all ten parameters.
  double max_condition_number = 1e4;
};

/// Result of calibrate_tool().
struct ToolCalibrationResult {
  ToolParameters tool;            ///< fitted mass, COM and bias
  double force_rms = 0.0;         ///< RMS force residual per axis [N]
  double torque_rms = 0.0;        ///< RMS torque residual per axis [N m]
  double condition_number = 0.0;  ///< of the column-normalised regressor
  Eigen::Matrix<double, 10, 1> theta = Eigen::Matrix<double, 10, 1>::Zero();  ///< raw fit
};

/// Names of the ten parameters, in the order of theta.
const std::array<const char*, 10>& tool_parameter_names();

/// Fits the ten tool parameters (see the file comment). Needs at least three distinct
/// orientations (gravity directions in S); throws std::invalid_argument naming the problem when
/// the samples are too few, not finite, or do not excite every parameter, or when the fitted
/// mass is not positive.
ToolCalibrationResult calibrate_tool(const std::vector<ToolCalibrationSample>& samples,
                                     const ToolCalibrationOptions& options = {});

}  // namespace wrench_balancing::estimation
