// How to estimate the tray's centre of mass from the two wrist force-torque sensors (the paper's
// Kalman filter, eq. 12-14, plus load-change detection): simulate 6 s of readings of the paper's
// tray with a cup on it, add a 100 g block after 4 s, and print the estimate as it converges.
// In your own code, replace simulate() by preprocess_wrench() on each sensor's raw sample
// (ft_preprocessing.hpp): the filter wants both grasp wrenches in the tray frame.

#include <cmath>
#include <cstdio>
#include <random>

#include <wrench_balancing/estimation/com_estimator.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace {

using wrench_balancing::Vector2;
using wrench_balancing::Vector3;
namespace estimation = wrench_balancing::estimation;
namespace model = wrench_balancing::model;

// What the two arms would measure (tray frame T), with the paper's observation noise.
estimation::ComMeasurement simulate(const model::TrayLoad& load, const Vector3& p1,
                                    const Vector3& p2, std::mt19937& rng) {
  const model::WrenchModelQuantities q = model::evaluate(p1, p2, load.p_com, load.f_com).quantities;
  std::normal_distribution<double> noise(0.0, std::sqrt(0.1));
  const Vector3 v(noise(rng), noise(rng), noise(rng));
  return estimation::ComMeasurement{q.f1, q.tau1 + v, q.f2, q.tau2 + v, p1, p2};
}

}  // namespace

int main() {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const auto cup = model::PlacedObject::box("cup", Vector2(0.06, 0.04), 0.06, 0.06, 0.1, 0.15);
  const auto block =
      model::PlacedObject::box("block", Vector2(-0.08, -0.06), 0.04, 0.04, 0.04, 0.1);
  const model::TrayLoad before = model::combined_load(tray, {cup});
  const model::TrayLoad after = model::combined_load(tray, {cup, block});
  const Vector3 p1(-0.14, 0.0, 0.0), p2(0.14, 0.0, 0.0);  // grasp points in T [m]

  // Defaults: the paper's noise (R = 0.1 I per sample, Q = 0.01 I per second) and the change
  // detector of docs/estimation.md.
  estimation::ComEstimator estimator;
  std::mt19937 rng(1);
  std::printf("true COM before: (%.3f, %.3f) m, %.3f kg; after t = 4 s: (%.3f, %.3f) m, %.3f kg\n",
              before.p_com.x(), before.p_com.y(), before.mass, after.p_com.x(), after.p_com.y(),
              after.mass);
  for (int k = 0; k < 600; ++k) {  // 100 Hz
    const double t = k / 100.0;
    const estimation::ComEstimatorResult r =
        estimator.update(simulate(t < 4.0 ? before : after, p1, p2, rng), t);
    if (r.filter.status != estimation::ComUpdateStatus::kAccepted) {
      std::printf("t = %.2f s: sample skipped (%s)\n", t,
                  estimation::to_string(r.filter.status).data());
    }
    if (r.change_detected) {
      std::printf("t = %.2f s: load change detected, covariance restarted\n", t);
    }
    if (k % 100 == 99) {
      const Vector3 p = estimator.filter().estimate();
      const double sigma = std::sqrt(estimator.filter().covariance().trace());
      std::printf("t = %.2f s: p_com = (%.3f, %.3f) m +- %.3f m, load %.3f kg\n", t, p.x(), p.y(),
                  sigma, estimator.filter().mass());
    }
  }
  const double error = (estimator.filter().estimate() - after.p_com).norm();
  std::printf(
      "final error %.3f m. The paper's process noise (0.01 m^2/s) keeps the filter agile but\n"
      "noisy at 100 Hz; for a static load set options.filter.process_noise smaller (see\n"
      "docs/estimation.md).\n",
      error);
  return estimator.changes() == 1 && error < 0.15 ? 0 : 1;
}
