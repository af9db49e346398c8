#include <wrench_balancing/estimation/tool_calibration.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/math.hpp>

namespace wrench_balancing::estimation {

const std::array<const char*, 10>& tool_parameter_names() {
  static const std::array<const char*, 10> names{
      "mass",    "mass*com_x", "mass*com_y", "mass*com_z", "bias_fx",
      "bias_fy", "bias_fz",    "bias_tx",    "bias_ty",    "bias_tz"};
  return names;
}

ToolCalibrationResult calibrate_tool(const std::vector<ToolCalibrationSample>& samples,
                                     const ToolCalibrationOptions& options) {
  const char* where = "calibrate_tool";
  if (samples.size() < 3) {
    throw_invalid_argument(where, "samples.size()", samples.size(),
                           "needs at least 3 static orientations to separate 10 parameters");
  }
  if (!options.gravity_B.allFinite() || !(options.gravity_B.norm() > 0.0)) {
    throw_invalid_argument(where, "gravity_B", options.gravity_B.transpose(),
                           "must be finite and non-zero");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 * n, 10);
  Eigen::VectorXd y(6 * n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const ToolCalibrationSample& s = samples[static_cast<std::size_t>(k)];
    if (!s.F_So_S.all_finite() || !s.R_BS.allFinite()) {
      throw_invalid_argument(where, "samples[" + std::to_string(k) + "]", "NaN/Inf",
                             "every reading and orientation must be finite");
    }
    const Vector3 g_S = s.R_BS.transpose() * options.gravity_B;
    A.block<3, 1>(6 * k, 0) = g_S;                      // f = m g_S ...
    A.block<3, 3>(6 * k, 4) = Matrix3::Identity();      // ... + b_f
    A.block<3, 3>(6 * k + 3, 1) = -skew(g_S);           // tau = -S(g_S) m c ...
    A.block<3, 3>(6 * k + 3, 7) = Matrix3::Identity();  // ... + b_tau
    y.segment<3>(6 * k) = s.F_So_S.force();
    y.segment<3>(6 * k + 3) = s.F_So_S.torque();
  }
  // Column normalisation makes the condition number independent of units.
  const Eigen::VectorXd scale = A.colwise().norm().transpose();
  Eigen::MatrixXd A_scaled = A;
  for (Eigen::Index j = 0; j < 10; ++j) {
    if (scale(j) > 0.0) A_scaled.col(j) /= scale(j);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A_scaled, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double condition = sv(9) > 0.0 ? sv(0) / sv(9) : std::numeric_limits<double>::infinity();
  if (!(condition <= options.max_condition_number)) {
    Eigen::Index worst = 0;
    svd.matrixV().col(9).cwiseAbs().maxCoeff(&worst);
    throw_invalid_argument(
        where, "regressor condition number", condition,
        "the " + std::to_string(n) +
            " orientations do not excite all 10 parameters (least excited: " +
            tool_parameter_names()[static_cast<std::size_t>(worst)] +
            "); use at least 3 orientations whose gravity directions in the sensor frame differ "
            "widely (max_condition_number = " +
            std::to_string(options.max_condition_number) + ")");
  }
  Eigen::VectorXd theta_scaled = svd.solve(y);
  ToolCalibrationResult result;
  for (Eigen::Index j = 0; j < 10; ++j) {
    result.theta(j) = scale(j) > 0.0 ? theta_scaled(j) / scale(j) : 0.0;
  }
  result.condition_number = condition;
  const double mass = result.theta(0);
  if (!(mass > 0.0)) {
    throw_invalid_argument(where, "fitted mass", mass,
                           "must be positive: check the reading sign (ReadingSign) and gravity_B");
  }
  result.tool.mass = mass;
  result.tool.p_SoC = result.theta.segment<3>(1) / mass;
  result.tool.bias_S = Wrench(result.theta.segment<3>(4), result.theta.segment<3>(7));
  const Eigen::VectorXd residual = A * result.theta - y;
  double f2 = 0.0, t2 = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    f2 += residual.segment<3>(6 * k).squaredNorm();
    t2 += residual.segment<3>(6 * k + 3).squaredNorm();
  }
  result.force_rms = std::sqrt(f2 / static_cast<double>(3 * n));
  result.torque_rms = std::sqrt(t2 / static_cast<double>(3 * n));
  return result;
}

}  // namespace wrench_balancing::estimation
