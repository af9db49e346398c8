// `wrench_balancing estimate --samples FILE.csv`: runs the COM Kalman filter (eq. 12-14) with
// change detection over a CSV file of grasp wrenches in the tray frame and prints the estimate as
// JSON. The CSV format is documented in docs/estimation.md ("CSV input"); its reader is
// samples_csv.hpp.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <wrench_balancing/estimation/com_estimator.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"
#include "samples_csv.hpp"

namespace wrench_balancing::cli {
namespace {

using estimation::ComEstimator;
using estimation::ComEstimatorOptions;
using estimation::ComMeasurement;
using estimation::ComUpdateStatus;

struct EstimateArguments {
  std::string samples;
  double observation_noise = 0.1;
  double process_noise = 0.01;
  std::string process_noise_per = "second";
  std::string covariance_update = "information";
  std::string measurement_model = "equilibrium";
  double min_normal_force = estimation::ComKalmanFilterOptions{}.min_normal_force;
  double gate_probability = estimation::ComKalmanFilterOptions{}.gate_probability;
  bool no_change_detection = false;
  std::size_t window = estimation::ChangeDetectorOptions{}.window;
  std::size_t min_reference_samples = estimation::ChangeDetectorOptions{}.min_reference_samples;
  double false_alarm_probability = estimation::ChangeDetectorOptions{}.false_alarm_probability;
  double weight_noise = estimation::ChangeDetectorOptions{}.weight_noise_std;
};

template <typename Derived>
Json to_json_matrix(const Eigen::MatrixBase<Derived>& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(to_json_array(m.row(i)));
  return rows;
}

ComEstimatorOptions make_options(const EstimateArguments& a) {
  ComEstimatorOptions o;
  o.filter.observation_covariance = a.observation_noise * Matrix3::Identity();
  o.filter.process_noise = a.process_noise * Matrix2::Identity();
  o.filter.process_noise_unit = a.process_noise_per == "update"
                                    ? estimation::ProcessNoiseUnit::kPerUpdate
                                    : estimation::ProcessNoiseUnit::kPerSecond;
  o.filter.covariance_update = a.covariance_update == "joseph"
                                   ? estimation::CovarianceUpdate::kJoseph
                                   : estimation::CovarianceUpdate::kInformation;
  o.filter.measurement_model = a.measurement_model == "paper"
                                   ? estimation::MeasurementModel::kPaper
                                   : estimation::MeasurementModel::kEquilibrium;
  o.filter.min_normal_force = a.min_normal_force;
  o.filter.gate_probability = a.gate_probability;
  o.detect_changes = !a.no_change_detection;
  o.detector.window = a.window;
  o.detector.min_reference_samples = a.min_reference_samples;
  o.detector.false_alarm_probability = a.false_alarm_probability;
  o.detector.hold_probability = std::max(o.detector.hold_probability, a.false_alarm_probability);
  o.detector.weight_noise_std = a.weight_noise;
  return o;
}

void run_estimate(const EstimateArguments& args) {
  std::unique_ptr<ComEstimator> estimator;
  try {
    estimator = std::make_unique<ComEstimator>(make_options(args));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::ifstream in(args.samples);
  if (!in) throw UsageError("--samples " + args.samples + ": cannot open the file");
  SampleReader reader(in, args.samples);
  double t = 0.0;
  ComMeasurement m;
  std::size_t samples = 0;
  std::vector<double> change_times;
  while (reader.next(t, m)) {
    ++samples;
    const estimation::ComEstimatorResult r = estimator->update(m, t);
    if (r.filter.status == ComUpdateStatus::kInvalidTimeStep) {
      throw UsageError(args.samples + ":" + std::to_string(reader.line_number()) +
                       ": t = " + format_number(t) + " is earlier than the previous sample");
    }
    if (r.change_detected) change_times.push_back(t);
  }
  const estimation::ComKalmanFilter& filter = estimator->filter();
  Json out;
  out["p_com"] = to_json_array(filter.estimate());
  out["covariance"] = to_json_matrix(filter.covariance());
  out["covariance_3d"] = to_json_matrix(filter.covariance_3d());
  out["mass_kg"] = filter.mass();
  out["measurement_model"] = std::string(to_string(filter.options().measurement_model));
  out["samples"] = samples;
  out["updates"] = filter.accepted();
  Json rejected;
  for (ComUpdateStatus s : {ComUpdateStatus::kNonFinite, ComUpdateStatus::kLowNormalLoad,
                            ComUpdateStatus::kInnovationGate}) {
    rejected[std::string(to_string(s))] = filter.count(s);
  }
  out["rejected"] = rejected;
  Json times = Json::array();
  for (double c : change_times) times.push_back(c);
  out["change_times"] = times;
  print_json(std::cout, out);
}

void setup_estimate(CLI::App& app) {
  auto args = std::make_shared<EstimateArguments>();
  app.add_option("--samples", args->samples,
                 "CSV of grasp wrenches in the tray frame (columns t,f1x..p2z; docs/estimation.md)")
      ->required();
  app.add_option("--observation-noise", args->observation_noise,
                 "R = r I on the observation z, per sample [N^2 m^2] (paper: 0.1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--process-noise", args->process_noise,
                 "Q = q I of the COM random walk [m^2 per second or per update] (paper: 0.01)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--process-noise-per", args->process_noise_per, "unit of --process-noise")
      ->capture_default_str()
      ->check(CLI::IsMember({"second", "update"}));
  app.add_option("--covariance-update", args->covariance_update, "covariance update form")
      ->capture_default_str()
      ->check(CLI::IsMember({"information", "joseph"}));
  app.add_option("--measurement-model", args->measurement_model,
                 "equilibrium: z = tau1 + tau2 + p1 x f1 + p2 x f2, exact for any split of the "
                 "load between the grasps; paper: eq. (13) as printed, exact only for eq. (6)'s "
                 "torques (docs/conventions.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"equilibrium", "paper"}));
  app.add_option("--min-normal-force", args->min_normal_force,
                 "skip samples with |f_com . n| below this [N]")
      ->capture_default_str();
  app.add_option("--gate-probability", args->gate_probability,
                 "chi-square gate: rejection probability of a good sample (0 disables)")
      ->capture_default_str();
  app.add_flag("--no-change-detection", args->no_change_detection,
               "run the paper's filter only, without load-change detection");
  app.add_option("--window", args->window, "change detector window [samples]")
      ->capture_default_str();
  app.add_option("--min-reference-samples", args->min_reference_samples,
                 "samples in the detector's reference before it tests")
      ->capture_default_str();
  app.add_option("--false-alarm-probability", args->false_alarm_probability,
                 "per-test false-alarm probability of the change detector")
      ->capture_default_str();
  app.add_option("--weight-noise", args->weight_noise,
                 "std of |f_com| per sample [N] for the detector's weight channel (<= 0: off)")
      ->capture_default_str();
  app.callback([args] { run_estimate(*args); });
}

const bool kEstimateRegistered = register_command(
    {"estimate",
     "Estimate the load's COM from grasp wrenches, eq. (12)-(14), with change detection (JSON out)",
     setup_estimate});

}  // namespace
}  // namespace wrench_balancing::cli
