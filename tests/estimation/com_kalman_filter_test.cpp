// Tests of the COM Kalman filter, eq. (12)-(14). The data come from the tray's equilibrium with
// arbitrary splits of the load between the grasps (not from the wrench model the paper's form
// inverts); the paper's eq. (13) is checked against its own model and its bias on physical data
// is recorded.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include <wrench_balancing/estimation/com_kalman_filter.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/model/wrench_model.hpp>

namespace wrench_balancing::estimation {
namespace {

// Golden values from scipy.stats.chi2 (python3-scipy): ppf(0.025, 200) / 100 and
// ppf(0.975, 200) / 100, the 95 % band of the mean of 100 chi-square(2) NEES values.
constexpr double kNeesBandLow = 1.6272798250184628;
constexpr double kNeesBandHigh = 2.410578955063109;

// How the load is shared beyond what equilibrium fixes. Any values give wrenches that satisfy
// f1 + f2 = f_com and tau1 + tau2 + p1 x f1 + p2 x f2 = p_com x f_com: gripper 1 takes
// `force_share` of f_com plus a squeeze along the grasp line, and `torque_share` of the moment
// the forces leave plus an internal twist; gripper 2 takes the rest.
struct Split {
  double force_share = 0.5;
  double squeeze = 0.0;  // [N], along p2 - p1 on gripper 1 and opposite on gripper 2
  double torque_share = 0.5;
  Vector3 twist = Vector3::Zero();  // [N m], on gripper 1 and opposite on gripper 2
};
// Deliberately far from even and from eq. (4): the default data of these tests.
const Split kUnevenSplit{0.35, 0.8, 0.7, Vector3(0.01, -0.02, 0.005)};

// Grasp wrenches in equilibrium with f_com at p_com under `split`, plus noise v/2 on each torque
// so that the noise on the equilibrium z = tau1 + tau2 + p1 x f1 + p2 x f2 is exactly v ~ N(0, R).
ComMeasurement simulate(const Vector3& p1, const Vector3& p2, const Vector3& p_com,
                        const Vector3& f_com, const Vector3& v = Vector3::Zero(),
                        const Split& split = kUnevenSplit) {
  ComMeasurement m;
  m.p1 = p1;
  m.p2 = p2;
  m.f1 = split.force_share * f_com + split.squeeze * (p2 - p1).normalized();
  m.f2 = f_com - m.f1;
  const Vector3 moment = p_com.cross(f_com) - p1.cross(m.f1) - p2.cross(m.f2);
  m.tau1 = split.torque_share * moment + split.twist + 0.5 * v;
  m.tau2 = moment - split.torque_share * moment - split.twist + 0.5 * v;
  return m;
}

// The wrenches of the paper's model (eq. 2, 6: each arm carries r_a x f_com), plus the same
// noise sample v on both torques, so that the noise on the paper's z = (tau1 + tau2)/2 - ... is v.
ComMeasurement simulate_paper_model(const Vector3& p1, const Vector3& p2, const Vector3& p_com,
                                    const Vector3& f_com, const Vector3& v = Vector3::Zero()) {
  const model::WrenchModelResult r = model::evaluate(p1, p2, p_com, f_com);
  EXPECT_EQ(r.status, Status::kOk);
  ComMeasurement m;
  m.f1 = r.quantities.f1;
  m.f2 = r.quantities.f2;
  m.tau1 = r.quantities.tau1 + v;
  m.tau2 = r.quantities.tau2 + v;
  m.p1 = p1;
  m.p2 = p2;
  return m;
}

// Draws v ~ N(0, R) with R = L L^T.
Vector3 draw(std::mt19937& rng, const Matrix3& L) {
  std::normal_distribution<double> n(0.0, 1.0);
  return L * Vector3(n(rng), n(rng), n(rng));
}
Vector2 draw2(std::mt19937& rng, const Matrix2& L) {
  std::normal_distribution<double> n(0.0, 1.0);
  return L * Vector2(n(rng), n(rng));
}

// The least-squares solution of C s = z for a 3 x 2 C of full rank, by the normal equations.
Vector2 least_squares(const Matrix32& C, const Vector3& z) {
  return inverse2(C.transpose() * C) * (C.transpose() * z);
}

// The paper's tray (186 g, COM at its centre) with a 200 g object at (0.06, 0.04).
model::TrayLoad paper_load() {
  const model::TrayModel tray = model::TrayModel::paper_tray();
  const std::vector<model::PlacedObject> objects{
      model::PlacedObject::box("cup", Vector2(0.06, 0.04), 0.06, 0.06, 0.1, 0.2)};
  return model::combined_load(tray, objects);
}

const Vector3 kP1(-0.14, -0.02, 0.0);
const Vector3 kP2(0.14, 0.03, 0.0);

TEST(ComObservation, EquilibriumFormIsExactForEverySplit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::uniform_real_distribution<double> share(-0.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vector3 p1(u(rng) - 0.2, u(rng), 0), p2(u(rng) + 0.2, u(rng), 0), c(u(rng), u(rng), 0);
    const Vector3 f_com(3 * u(rng), 3 * u(rng), -4.0 + u(rng));  // tilted tray: in-plane load
    const Split split{share(rng), 10 * u(rng), share(rng), Vector3(u(rng), u(rng), u(rng))};
    const ComObservation o = make_observation(simulate(p1, p2, c, f_com, Vector3::Zero(), split),
                                              0.5, MeasurementModel::kEquilibrium);
    ASSERT_EQ(o.status, ComUpdateStatus::kAccepted);
    // z = C p_com with C = -S(f_com), computed independently here.
    const Vector3 expected_z = -f_com.cross(c);
    EXPECT_LT((o.z - expected_z).norm(), 1e-12);
    EXPECT_LT((o.C * c.head<2>() - expected_z).norm(), 1e-12);
    EXPECT_LT((o.C - (-skew(f_com)).leftCols<2>()).norm(), 1e-14);
    EXPECT_NEAR(o.mass, f_com.norm() / kStandardGravity, 1e-15);
  }
}

TEST(ComObservation, PaperFormMatchesEquation13OnThePapersModel) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (int i = 0; i < 200; ++i) {
    const Vector3 p1(u(rng) - 0.2, u(rng), 0), p2(u(rng) + 0.2, u(rng), 0), c(u(rng), u(rng), 0);
    const Vector3 f_com(3 * u(rng), 3 * u(rng), -4.0 + u(rng));
    const ComObservation o =
        make_observation(simulate_paper_model(p1, p2, c, f_com), 0.5, MeasurementModel::kPaper);
    ASSERT_EQ(o.status, ComUpdateStatus::kAccepted);
    EXPECT_LT((o.z - (-f_com.cross(c))).norm(), 1e-12);
    // eq. (14) equals eq. (3) of the model.
    const model::WrenchModelQuantities q = model::evaluate(p1, p2, c, f_com).quantities;
    EXPECT_NEAR(o.r1_prime, q.r1_prime, 1e-12);
    EXPECT_NEAR(o.r2_prime, q.r2_prime, 1e-12);
  }
}

TEST(ComObservation, PaperFormPutsAPhysicalComHalfwayToTheGraspLine) {
  // Physical wrenches with the forces of eq. (2) (the lever rule) and the load's moment about
  // the grasp line shared in any proportion: eq. (13) sees only tau1 + tau2 = r_a x f_com and
  // halves it, so it reports q + r_a / 2, half the COM's offset from the grasp line.
  const Vector3 p1(-0.15, 0.0, 0.0), p2(0.15, 0.0, 0.0), c(0.02, 0.04, 0.0);
  const Vector3 f_com(0.0, 0.0, -2.0);
  const model::WrenchModelQuantities q = model::evaluate(p1, p2, c, f_com).quantities;
  for (double torque_share : {0.0, 0.3, 0.5, 1.0}) {
    const Split lever{q.r2_prime, 0.0, torque_share, Vector3::Zero()};  // f1 = r'_2 f_com
    const ComMeasurement m = simulate(p1, p2, c, f_com, Vector3::Zero(), lever);
    // The example of docs/conventions.md: eq. (4) would put -0.08 N m about x on each arm.
    EXPECT_NEAR((m.tau1 + m.tau2).x(), -0.08, 1e-12);
    const ComObservation paper = make_observation(m, 0.5, MeasurementModel::kPaper);
    const ComObservation eq = make_observation(m, 0.5, MeasurementModel::kEquilibrium);
    // Both are exact in x (along the grasp line the COM is fixed by the forces) ...
    const Vector2 s_paper = least_squares(paper.C, paper.z);
    const Vector2 s_eq = least_squares(eq.C, eq.z);
    EXPECT_NEAR(s_eq.x(), c.x(), 1e-12);
    EXPECT_NEAR(s_eq.y(), c.y(), 1e-12);
    EXPECT_NEAR(s_paper.x(), c.x(), 1e-12);
    // ... but across it the paper's form halves the offset: 2 cm instead of 4 cm.
    EXPECT_NEAR(s_paper.y(), 0.5 * c.y(), 1e-12);
    // The measured balance: tau_e of eq. (7) is r_a x f_com in the equilibrium form, half of it
    // in the paper's.
    EXPECT_LT((measured_balance(m, 0.5).tau_e - q.tau_e).norm(), 1e-12);
    EXPECT_LT((measured_balance(m, 0.5, MeasurementModel::kPaper).tau_e - 0.5 * q.tau_e).norm(),
              1e-12);
  }
}

TEST(MeasuredBalance, IsFreeOfHowTheGraspsSplitTheLoad) {
  // Random grasps, COMs, tilted loads and splits, including force shares far from the lever
  // rule (grasps that take part of the load's weight as wrist torque). Truth by hand: the COM's
  // offset from the grasp line, r_a = (I - u u^T)(p_com - p1) with u along p2 - p1, and the
  // lever-rule shares of the COM's projection on the line, s = u . (p_com - p1) / |p2 - p1|:
  // f1 = (1 - s) f_com, f2 = s f_com.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::uniform_real_distribution<double> share(-0.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vector3 p1(u(rng) - 0.2, u(rng), 0), p2(u(rng) + 0.2, u(rng), 0), c(u(rng), u(rng), 0);
    const Vector3 f_com(u(rng), u(rng), -4.0 + u(rng));
    const Split split{share(rng), 10 * u(rng), share(rng), Vector3(u(rng), u(rng), u(rng))};
    const ComMeasurement m = simulate(p1, p2, c, f_com, Vector3::Zero(), split);
    const MeasuredBalance b = measured_balance(m, 0.5);
    ASSERT_TRUE(b.valid);
    const Vector3 line = p2 - p1;
    const Vector3 along = line.normalized();
    const Vector3 r_a = (c - p1) - along * along.dot(c - p1);
    const double s = along.dot(c - p1) / line.norm();
    EXPECT_LT((b.p_com - c).norm(), 1e-12);
    EXPECT_LT((b.tau_e - r_a.cross(f_com)).norm(), 1e-12);
    EXPECT_LT((b.f_e_lever - (s * f_com - (1.0 - s) * f_com)).norm(), 1e-12);
    // f_e keeps what the arms physically carry, split and all.
    EXPECT_LT((b.f_e - (m.f2 - m.f1)).norm(), 1e-15);
  }
}

TEST(MeasuredBalance, TooLittleNormalLoadOrNonFiniteDataIsInvalid) {
  ComMeasurement m = simulate(kP1, kP2, Vector3(0.01, 0.02, 0), Vector3(0, 0, -0.2));
  EXPECT_FALSE(measured_balance(m, 0.5).valid);  // 0.2 N of normal load, 0.5 N required
  m = simulate(kP1, kP2, Vector3(0.01, 0.02, 0), Vector3(0, 0, -3.0));
  EXPECT_TRUE(measured_balance(m, 0.5).valid);
  m.tau2.y() = std::nan("");
  EXPECT_FALSE(measured_balance(m, 0.5).valid);
  m = simulate(kP1, kP1, Vector3(0.01, 0.02, 0), Vector3(0, 0, -3.0));  // one grasp point
  EXPECT_FALSE(measured_balance(m, 0.5).valid);
}

TEST(ComKalmanFilter, EquilibriumEstimateLandsWithinAMillimetreForRandomSplits) {
  // Many seeded runs, each with its own random split and noisy data at the paper's noise level:
  // the equilibrium estimate is within 1 mm of the true COM whatever the split.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const model::TrayLoad load = paper_load();
  const Matrix3 L = (0.001 * Matrix3::Identity()).llt().matrixL();
  double worst = 0.0;
  for (int run = 0; run < 20; ++run) {
    const Split split{share(rng), 2.0 * u(rng), share(rng),
                      Vector3(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng))};
    ComKalmanFilterOptions options;
    options.observation_covariance = 0.001 * Matrix3::Identity();
    options.process_noise.setZero();  // a static load
    ComKalmanFilter filter(options);
    for (int k = 0; k < 2000; ++k) {
      filter.update(simulate(kP1, kP2, load.p_com, load.f_com, draw(rng, L), split), 1e-3);
    }
    EXPECT_EQ(filter.accepted(), 2000u) << "run " << run;
    worst = std::max(worst, (filter.estimate() - load.p_com).norm());
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(ComKalmanFilter, ConvergesToTrueComWithPaperNoise) {
  // Paper noise: R = 0.1 I on z, Q = 0.01 I m^2/s; samples at 1 kHz for 5 s; the injected noise
  // is exactly R. For a level tray each in-plane axis sees h = |f_com . n|, and the steady state
  // of the Riccati recursion, prior a = P + q with h^2 a^2 - q h^2 a - q r = 0, gives
  // sigma = sqrt(P) = 1.61 cm per axis for the 386 g load. Bound checked: |error| < 3 sqrt(2) sigma
  // (= 6.8 cm) in each of 10 seeded runs. The paper's Q makes the filter agile, not precise.
  const model::TrayLoad load = paper_load();
  const ComKalmanFilterOptions options;
  const Matrix3 L = options.observation_covariance.llt().matrixL();
  const double h = load.f_com.norm(), r = 0.1, q = 0.01 * 1e-3;
  const double a =
      (q * h * h + std::sqrt(q * q * h * h * h * h + 4.0 * q * r * h * h)) / (2 * h * h);
  const double P_ss = a - q;
  const ComMeasurement clean = simulate(kP1, kP2, load.p_com, load.f_com);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    ComKalmanFilter filter(options);
    for (int k = 0; k < 5000; ++k) {
      ComMeasurement m = clean;
      const Vector3 v = draw(rng, L);
      m.tau1 += 0.5 * v;  // the equilibrium z sums the torques: its noise is exactly v
      m.tau2 += 0.5 * v;
      filter.update(m, 1e-3);
    }
    EXPECT_NEAR(filter.covariance()(0, 0), P_ss, 1e-3 * P_ss);
    EXPECT_NEAR(filter.covariance()(1, 1), P_ss, 1e-3 * P_ss);
    EXPECT_NEAR(std::sqrt(P_ss), 0.0161, 0.0001);
    EXPECT_LT((filter.estimate() - load.p_com).norm(), 3.0 * std::sqrt(2.0 * P_ss))
        << "seed " << seed;
    EXPECT_NEAR(filter.mass(), load.mass, 1e-12);
  }
}

TEST(ComKalmanFilter, ConvergesToMillimetresWithoutProcessNoise) {
  // Q = 0 (a static load): per axis sigma^2 = 1 / (1/P0 + N h^2 / r), 1.18 mm after 5000 samples
  // with R = 0.1 I; the error stays inside 3 sqrt(2) sigma (= 5 mm) in each of 10 seeded runs.
  const model::TrayLoad load = paper_load();
  ComKalmanFilterOptions options;
  options.process_noise.setZero();
  const Matrix3 L = options.observation_covariance.llt().matrixL();
  const double h = load.f_com.norm();
  const double P_n = 1.0 / (1.0 / 0.01 + 5000.0 * h * h / 0.1);
  const ComMeasurement clean = simulate(kP1, kP2, load.p_com, load.f_com);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(100 + seed);
    ComKalmanFilter filter(options);
    for (int k = 0; k < 5000; ++k) {
      ComMeasurement m = clean;
      const Vector3 v = draw(rng, L);
      m.tau1 += 0.5 * v;  // the equilibrium z sums the torques: its noise is exactly v
      m.tau2 += 0.5 * v;
      filter.update(m, 1e-3);
    }
    EXPECT_NEAR(filter.covariance()(0, 0), P_n, 1e-9 * P_n);
    EXPECT_NEAR(std::sqrt(P_n), 1.18e-3, 0.01e-3);
    EXPECT_LT((filter.estimate() - load.p_com).norm(), 3.0 * std::sqrt(2.0 * P_n))
        << "seed " << seed;
  }
}

TEST(ComKalmanFilter, NeesIsInsideThe95PercentBandOver100Runs) {
  // Matched truth: p_com starts at a draw from N(s0, P0) and random-walks with Q dt; the noise on
  // z is R. The mean NEES over 100 runs must lie in the chi-square(200)/100 95 % band, at three
  // checkpoints, and the mean NIS must be near its expectation 3.
  for (CovarianceUpdate form : {CovarianceUpdate::kInformation, CovarianceUpdate::kJoseph}) {
    ComKalmanFilterOptions options;
    options.covariance_update = form;
    options.gate_probability = 0.0;  // a gate would bias NEES
    const Matrix3 L = options.observation_covariance.llt().matrixL();
    const Matrix2 L0 = options.initial_covariance.llt().matrixL();
    const double dt = 0.01;
    const Matrix2 Lq = (options.process_noise * dt).llt().matrixL();
    const Vector3 f_com(0.0, 0.0, -0.386 * kStandardGravity);
    const std::vector<int> checkpoints{10, 50, 200};
    std::vector<double> nees_sum(checkpoints.size(), 0.0);
    double nis_sum = 0.0;
    int nis_count = 0;
    for (unsigned run = 0; run < 100; ++run) {
      std::mt19937 rng(1000 + run);
      ComKalmanFilter filter(options);
      Vector2 truth = options.initial_estimate + draw2(rng, L0);
      std::size_t next = 0;
      for (int k = 1; k <= 200; ++k) {
        truth += draw2(rng, Lq);
        const Vector3 p_com(truth.x(), truth.y(), 0.0);
        const auto r = filter.update(simulate(kP1, kP2, p_com, f_com, draw(rng, L)), dt);
        ASSERT_EQ(r.status, ComUpdateStatus::kAccepted);
        nis_sum += r.nis;
        ++nis_count;
        if (next < checkpoints.size() && k == checkpoints[next]) {
          const Vector2 e = filter.in_plane_estimate() - truth;
          nees_sum[next] += e.dot(filter.covariance().inverse() * e);
          ++next;
        }
      }
    }
    for (std::size_t i = 0; i < checkpoints.size(); ++i) {
      const double mean_nees = nees_sum[i] / 100.0;
      EXPECT_GT(mean_nees, kNeesBandLow) << "step " << checkpoints[i];
      EXPECT_LT(mean_nees, kNeesBandHigh) << "step " << checkpoints[i];
    }
    // 20 000 NIS values: the mean's standard deviation is sqrt(6 / 20000) = 0.017.
    EXPECT_NEAR(nis_sum / nis_count, 3.0, 0.07);
  }
}

TEST(ComKalmanFilter, WithZeroProcessNoiseEqualsBatchLeastSquares) {
  // Q = 0: the filter's estimate is the minimiser of
  //   (s - s0)^T P0^-1 (s - s0) + sum_k (z_k - C_k s)^T R^-1 (z_k - C_k s),
  // solved here in one batch by its normal equations N s = b, N = P0^-1 + sum C^T R^-1 C (whose
  // inverse is the posterior covariance), not recursively as the filter does.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  ComKalmanFilterOptions options;
  options.process_noise.setZero();
  options.gate_probability = 0.0;
  options.initial_estimate = Vector2(0.02, -0.01);
  options.initial_covariance << 0.02, 0.004, 0.004, 0.01;
  options.observation_covariance << 0.1, 0.01, 0.0, 0.01, 0.2, 0.02, 0.0, 0.02, 0.15;
  for (CovarianceUpdate form : {CovarianceUpdate::kInformation, CovarianceUpdate::kJoseph}) {
    options.covariance_update = form;
    ComKalmanFilter filter(options);
    const Matrix3 L = options.observation_covariance.llt().matrixL();
    const int n = 300;
    const Matrix2 W0 = options.initial_covariance.llt().matrixL().solve(Matrix2::Identity());
    Matrix2 N = W0.transpose() * W0;
    Vector2 b = N * options.initial_estimate;
    const Matrix3 W = L.inverse();  // whitening: W^T W = R^-1
    const Vector3 c(0.04, -0.03, 0.0);
    std::mt19937 rng2(5);
    for (int k = 0; k < n; ++k) {
      const Vector3 p1(-0.14 + u(rng), u(rng), 0), p2(0.14 + u(rng), u(rng), 0);
      const Vector3 f_com(5 * u(rng), 5 * u(rng), -3.0 + 5 * u(rng));
      const ComMeasurement m = simulate(p1, p2, c, f_com, draw(rng2, L));
      const auto r = filter.update(m, 0.01);
      ASSERT_EQ(r.status, ComUpdateStatus::kAccepted);
      const Matrix32 A = W * r.observation.C;
      N += A.transpose() * A;
      b += A.transpose() * (W * r.observation.z);
    }
    const Matrix2 batch_cov = inverse2(N);
    const Vector2 batch = batch_cov * b;
    EXPECT_LT((filter.in_plane_estimate() - batch).norm(), 1e-10);
    EXPECT_LT((filter.covariance() - batch_cov).norm(), 1e-10 * batch_cov.norm());
  }
}

TEST(ComKalmanFilter, InformationAndJosephFormsAgree) {
  const model::TrayLoad load = paper_load();
  ComKalmanFilterOptions a, b;
  b.covariance_update = CovarianceUpdate::kJoseph;
  ComKalmanFilter fa(a), fb(b);
  const Matrix3 L = a.observation_covariance.llt().matrixL();
  std::mt19937 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const ComMeasurement m = simulate(kP1, kP2, load.p_com, load.f_com, draw(rng, L));
    const auto ra = fa.update(m, 1e-3);
    const auto rb = fb.update(m, 1e-3);
    ASSERT_EQ(ra.status, rb.status);
    EXPECT_NEAR(ra.nis, rb.nis, 1e-9 * (1.0 + ra.nis));
  }
  EXPECT_LT((fa.in_plane_estimate() - fb.in_plane_estimate()).norm(), 1e-12);
  EXPECT_LT((fa.covariance() - fb.covariance()).norm(), 1e-12 * fa.covariance().norm());
}

TEST(ComKalmanFilter, EstimateStaysOnTheTraySurface) {
  const model::TrayLoad load = paper_load();
  ComKalmanFilter filter;
  std::mt19937 rng(9);
  const Matrix3 L = filter.options().observation_covariance.llt().matrixL();
  for (int k = 0; k < 1000; ++k) {
    filter.update(simulate(kP1, kP2, load.p_com, load.f_com, draw(rng, L)), 1e-3);
  }
  EXPECT_EQ(filter.estimate().z(), 0.0);
  const Matrix3 P3 = filter.covariance_3d();
  EXPECT_EQ(P3.row(2).norm(), 0.0);
  EXPECT_EQ(P3.col(2).norm(), 0.0);
  EXPECT_EQ((P3.topLeftCorner<2, 2>() - filter.covariance()).norm(), 0.0);
}

TEST(ComKalmanFilter, ProcessNoisePerSecondScalesWithDtAndPerUpdateDoesNot) {
  ComKalmanFilterOptions options;
  ComKalmanFilter per_second(options);
  per_second.predict(0.5);
  EXPECT_NEAR(per_second.covariance()(0, 0), 0.01 + 0.01 * 0.5, 1e-15);
  options.process_noise_unit = ProcessNoiseUnit::kPerUpdate;
  ComKalmanFilter per_update(options);
  per_update.predict(0.5);
  EXPECT_NEAR(per_update.covariance()(0, 0), 0.01 + 0.01, 1e-15);
}

TEST(ComKalmanFilter, ReportsTheLoadMass) {
  const model::TrayLoad load = paper_load();
  ComKalmanFilter filter;
  const auto r = filter.update(simulate(kP1, kP2, load.p_com, load.f_com), 0.0);
  ASSERT_EQ(r.status, ComUpdateStatus::kAccepted);
  EXPECT_NEAR(r.mass, 0.386, 1e-12);
  EXPECT_NEAR(filter.mass(), 0.386, 1e-12);
}

class ComKalmanFilterGating : public ::testing::Test {
 protected:
  model::TrayLoad load = paper_load();
  ComMeasurement good = simulate(kP1, kP2, load.p_com, load.f_com);
  ComKalmanFilter filter;

  void expect_unchanged(const Vector2& s, const Matrix2& P) {
    EXPECT_EQ(filter.in_plane_estimate(), s);
    EXPECT_EQ(filter.covariance(), P);
  }
};

TEST_F(ComKalmanFilterGating, NonFiniteDataIsSkipped) {
  for (int field = 0; field < 6; ++field) {
    ComMeasurement m = good;
    Vector3* fields[] = {&m.f1, &m.tau1, &m.f2, &m.tau2, &m.p1, &m.p2};
    (*fields[field])(field % 3) = field % 2 == 0 ? std::nan("") : INFINITY;
    const Vector2 s = filter.in_plane_estimate();
    const Matrix2 P = filter.covariance();
    EXPECT_EQ(filter.update(m, 0.0).status, ComUpdateStatus::kNonFinite);
    expect_unchanged(s, P);
  }
  EXPECT_EQ(filter.count(ComUpdateStatus::kNonFinite), 6u);
  EXPECT_EQ(filter.accepted(), 0u);
}

TEST_F(ComKalmanFilterGating, InvalidTimeStepChangesNothing) {
  const Vector2 s = filter.in_plane_estimate();
  const Matrix2 P = filter.covariance();
  EXPECT_EQ(filter.update(good, -1e-3).status, ComUpdateStatus::kInvalidTimeStep);
  EXPECT_EQ(filter.update(good, std::nan("")).status, ComUpdateStatus::kInvalidTimeStep);
  EXPECT_EQ(filter.update(good, INFINITY).status, ComUpdateStatus::kInvalidTimeStep);
  expect_unchanged(s, P);
  EXPECT_EQ(filter.count(ComUpdateStatus::kInvalidTimeStep), 3u);
}

TEST_F(ComKalmanFilterGating, LowNormalLoadIsSkipped) {
  // A tray held vertically: the load lies in the plane, f_com . n = 0.
  ComMeasurement m = simulate(kP1, kP2, load.p_com, Vector3(0.0, -3.0, 0.0));
  const Vector2 s = filter.in_plane_estimate();
  const Matrix2 P = filter.covariance();
  EXPECT_EQ(filter.update(m, 0.0).status, ComUpdateStatus::kLowNormalLoad);
  // An empty gripper pair: 40 g, 0.39 N < 0.5 N.
  m = simulate(kP1, kP2, load.p_com, Vector3(0.0, 0.0, -0.04 * kStandardGravity));
  const auto r = filter.update(m, 0.0);
  EXPECT_EQ(r.status, ComUpdateStatus::kLowNormalLoad);
  EXPECT_NEAR(r.mass, 0.04, 1e-12);  // the mass is still reported
  expect_unchanged(s, P);
  EXPECT_EQ(filter.count(ComUpdateStatus::kLowNormalLoad), 2u);
}

TEST_F(ComKalmanFilterGating, InnovationOutlierIsRejected) {
  ComMeasurement m = good;
  m.tau1 += Vector3(3.0, 0.0, 0.0);  // 3 N m: NIS of about 22 / (0.1 + ...) far above the gate
  m.tau2 += Vector3(3.0, 0.0, 0.0);
  const Vector2 s = filter.in_plane_estimate();
  const Matrix2 P = filter.covariance();
  const auto r = filter.update(m, 0.0);
  EXPECT_EQ(r.status, ComUpdateStatus::kInnovationGate);
  EXPECT_GT(r.nis, filter.gate_threshold());
  expect_unchanged(s, P);
  // The gate threshold is the chi-square(3) quantile of gate_probability = 1e-6 (scipy: 30.6648).
  EXPECT_NEAR(filter.gate_threshold(), 30.664849706213598, 1e-6);
  EXPECT_EQ(filter.update(good, 0.0).status, ComUpdateStatus::kAccepted);
  EXPECT_EQ(filter.count(ComUpdateStatus::kInnovationGate), 1u);
  EXPECT_EQ(filter.accepted(), 1u);
  EXPECT_EQ(to_status(ComUpdateStatus::kInnovationGate), Status::kRejected);
}

TEST(ComKalmanFilterOptions, BadFieldsAreNamedInTheMessage) {
  auto message = [](const ComKalmanFilterOptions& o) {
    try {
      ComKalmanFilter f(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  ComKalmanFilterOptions o;
  o.min_normal_force = -1.0;
  EXPECT_EQ(message(o),
            "ComKalmanFilterOptions: min_normal_force = -1: must be positive and finite [N]");
  o = {};
  o.observation_covariance(1, 1) = -0.1;
  EXPECT_NE(message(o).find("observation_covariance"), std::string::npos);
  EXPECT_NE(message(o).find("positive definite"), std::string::npos);
  o = {};
  o.process_noise(0, 0) = -1.0;
  EXPECT_NE(message(o).find("process_noise"), std::string::npos);
  o = {};
  o.initial_covariance.setZero();
  EXPECT_NE(message(o).find("initial_covariance"), std::string::npos);
  o = {};
  o.initial_estimate.x() = std::nan("");
  EXPECT_NE(message(o).find("initial_estimate"), std::string::npos);
  o = {};
  o.gate_probability = 1.0;
  EXPECT_EQ(
      message(o),
      "ComKalmanFilterOptions: gate_probability = 1: must be in [0, 1) (0 disables the gate)");
}

TEST(ComKalmanFilter, RestartCovarianceKeepsTheEstimate) {
  const model::TrayLoad load = paper_load();
  ComKalmanFilter filter;
  for (int k = 0; k < 100; ++k) filter.update(simulate(kP1, kP2, load.p_com, load.f_com), 1e-3);
  const Vector2 s = filter.in_plane_estimate();
  filter.restart_covariance();
  EXPECT_EQ(filter.in_plane_estimate(), s);
  EXPECT_EQ(filter.covariance(), filter.options().initial_covariance);
  filter.inflate_covariance(4.0);
  EXPECT_EQ(filter.covariance(), 4.0 * filter.options().initial_covariance);
}

}  // namespace
}  // namespace wrench_balancing::estimation
