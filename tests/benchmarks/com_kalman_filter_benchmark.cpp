// One COM Kalman filter update (eq. 12-14: observation, prediction, gate, update), in the
// information form (the default) and the Joseph form, plus the change detector and the F/T
// preprocessing of one arm. Goals (docs/performance.md): <= 60 ns per update,
// <= 150 ns for the Joseph form.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <wrench_balancing/estimation/com_estimator.hpp>
#include <wrench_balancing/estimation/ft_preprocessing.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace {

using namespace wrench_balancing;
using estimation::ComMeasurement;

std::vector<ComMeasurement> measurements() {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.3);
  const Vector3 p1(-0.14, 0, 0), p2(0.14, 0, 0);
  const auto q = model::evaluate(p1, p2, Vector3(0.02, 0.01, 0), Vector3(0, 0, -3.3)).quantities;
  std::vector<ComMeasurement> ms(1024);
  for (auto& m : ms) {
    const Vector3 v(n(rng), n(rng), n(rng));
    m = ComMeasurement{q.f1, q.tau1 + v, q.f2, q.tau2 + v, p1, p2};
  }
  return ms;
}

void run_filter(benchmark::State& state, estimation::CovarianceUpdate form) {
  const std::vector<ComMeasurement> ms = measurements();
  estimation::ComKalmanFilterOptions options;
  options.covariance_update = form;
  estimation::ComKalmanFilter filter(options);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = filter.update(ms[i++ & 1023], 0.01);
    benchmark::DoNotOptimize(r);
  }
}

void BM_ComKalmanFilterUpdate(benchmark::State& state) {
  run_filter(state, estimation::CovarianceUpdate::kInformation);
}
BENCHMARK(BM_ComKalmanFilterUpdate);

void BM_ComKalmanFilterUpdateJoseph(benchmark::State& state) {
  run_filter(state, estimation::CovarianceUpdate::kJoseph);
}
BENCHMARK(BM_ComKalmanFilterUpdateJoseph);

// A textbook covariance-form update with the same fixed-size Eigen types (the "plain fixed-size
// Eigen" peer of performance.md), 3 states, 3 measurements, C = -S(f_com).
void BM_PeerPlainFixedSizeEigenKalmanUpdate(benchmark::State& state) {
  const std::vector<ComMeasurement> ms = measurements();
  Vector3 x = Vector3::Zero();
  Matrix3 P = 0.01 * Matrix3::Identity();
  const Matrix3 R = 0.1 * Matrix3::Identity(), Q = 1e-4 * Matrix3::Identity();
  std::size_t i = 0;
  for (auto _ : state) {
    const ComMeasurement& m = ms[i++ & 1023];
    const Vector3 f = m.f1 + m.f2;
    const double r1 = m.f2.z() / f.z(), r2 = m.f1.z() / f.z();
    const Vector3 z = 0.5 * (m.tau1 + m.tau2) - f.cross(r1 * m.p2 + r2 * m.p1);
    const Matrix3 C = -skew(f);
    P += Q;
    const Matrix3 S = C * P * C.transpose() + R;
    const Matrix3 K = P * C.transpose() * S.inverse();
    x += K * (z - C * x);
    P = (Matrix3::Identity() - K * C) * P;
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(P);
  }
}
BENCHMARK(BM_PeerPlainFixedSizeEigenKalmanUpdate);

void BM_ComEstimatorUpdateWithChangeDetection(benchmark::State& state) {
  const std::vector<ComMeasurement> ms = measurements();
  estimation::ComEstimator estimator;
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    auto r = estimator.update(ms[i++ & 1023], t);
    t += 0.01;
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ComEstimatorUpdateWithChangeDetection);

void BM_PreprocessWrench(benchmark::State& state) {
  estimation::RawWrenchSample s;
  s.X_BS.linear() = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  s.X_BS.translation() = Vector3(0.3, 0.2, 0.4);
  s.X_BT.translation() = Vector3(0.35, 0.0, 0.25);
  s.p_TG = Vector3(-0.14, 0, 0);
  s.F_So_S_raw = Wrench(Vector3(0.1, 0.2, -4.0), Vector3(0.01, 0.02, 0.0));
  estimation::ToolParameters tool;
  tool.mass = 0.58;
  tool.p_SoC = Vector3(0.008, 0.012, 0.118);
  for (auto _ : state) {
    auto r = estimation::preprocess_wrench(s, tool);
    benchmark::DoNotOptimize(r);
    s.F_So_S_raw.force().x() += 1e-9;
  }
}
BENCHMARK(BM_PreprocessWrench);

}  // namespace
