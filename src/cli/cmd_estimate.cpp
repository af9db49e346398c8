// `wrench_balancing estimate --samples FILE.csv`: runs the COM Kalman filter (eq. 12-14) with
// change detection over a CSV file of grasp wrenches in the tray frame and prints the estimate as
// JSON. The CSV format is documented in docs/estimation.md ("CSV input").

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <wrench_balancing/estimation/com_estimator.hpp>

#include "command_registry.hpp"
#include "json_util.hpp"

namespace wrench_balancing::cli {
namespace {

using estimation::ComEstimator;
using estimation::ComEstimatorOptions;
using estimation::ComMeasurement;
using estimation::ComUpdateStatus;

// The columns of a preprocessed sample (tray frame T, SI units), in the order they are read.
const std::array<const char*, 19> kColumns{"t",   "f1x", "f1y", "f1z",   "tau1x", "tau1y", "tau1z",
                                           "f2x", "f2y", "f2z", "tau2x", "tau2y", "tau2z", "p1x",
                                           "p1y", "p1z", "p2x", "p2y",   "p2z"};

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

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  for (auto& f : fields) {  // trim spaces
    const auto b = f.find_first_not_of(" \t");
    const auto e = f.find_last_not_of(" \t");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  return fields;
}

/// A strict CSV reader: one header row naming exactly the 19 columns (any order), then one
/// sample per row; blank lines and lines starting with '#' are skipped. Errors name the file,
/// line and column.
class SampleReader {
 public:
  explicit SampleReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw UsageError("--samples " + path + ": cannot open the file");
    std::string line;
    while (next_line(line)) {
      const std::vector<std::string> names = split(line);
      std::map<std::string, std::size_t> seen;
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (seen.count(names[i])) {
          throw error(i, "duplicate column '" + names[i] + "'");
        }
        seen[names[i]] = i;
      }
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        const auto it = seen.find(kColumns[k]);
        if (it == seen.end()) {
          throw UsageError(path_ + ":" + std::to_string(line_number_) + ": the header has no '" +
                           kColumns[k] + "' column (expected " + expected_header() + ")");
        }
        index_[k] = it->second;
        seen.erase(it);
      }
      if (!seen.empty()) {
        throw error(seen.begin()->second, "unknown column '" + seen.begin()->first +
                                              "' (expected " + expected_header() + ")");
      }
      width_ = names.size();
      return;
    }
    throw UsageError(path_ + ": the file is empty (expected a header " + expected_header() + ")");
  }

  /// Reads the next sample; false at the end of the file.
  bool next(double& t, ComMeasurement& m) {
    std::string line;
    if (!next_line(line)) return false;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != width_) {
      throw UsageError(path_ + ":" + std::to_string(line_number_) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(width_));
    }
    std::array<double, 19> v{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const std::string& text = fields[index_[k]];
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
        throw error(index_[k], "'" + text + "' is not a number (column '" + kColumns[k] + "')");
      }
    }
    t = v[0];
    if (!std::isfinite(t)) throw error(index_[0], "the time t must be finite");
    m.f1 = Vector3(v[1], v[2], v[3]);
    m.tau1 = Vector3(v[4], v[5], v[6]);
    m.f2 = Vector3(v[7], v[8], v[9]);
    m.tau2 = Vector3(v[10], v[11], v[12]);
    m.p1 = Vector3(v[13], v[14], v[15]);
    m.p2 = Vector3(v[16], v[17], v[18]);
    return true;
  }

  std::size_t line_number() const { return line_number_; }

 private:
  static std::string expected_header() {
    std::string h;
    for (const char* c : kColumns) h += (h.empty() ? "" : ",") + std::string(c);
    return h;
  }
  UsageError error(std::size_t column, const std::string& what) const {
    return UsageError(path_ + ":" + std::to_string(line_number_) + ": column " +
                      std::to_string(column + 1) + ": " + what);
  }
  bool next_line(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_number_;
      const auto b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos || line[b] == '#') continue;
      return true;
    }
    return false;
  }

  std::string path_;
  std::ifstream in_;
  std::size_t line_number_ = 0;
  std::size_t width_ = 0;
  std::array<std::size_t, 19> index_{};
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
  SampleReader reader(args.samples);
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
