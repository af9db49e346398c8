#pragma once
/// @file
/// Pieces both simulated cells share (header-only, so the optional MuJoCo library needs nothing
/// compiled into the sim library): the lifecycle of a simulated component, fault look-up, the
/// wrist sensor's signal model (bias, bias drift, noise, spikes, NaN, dropout, stale samples,
/// status faults, sample rate and stamps) and the camera's (noise, rate, dropout, offset).
///
/// What each backend supplies is the noiseless reading: the mock synthesises it from the wrench
/// each grasp carries in the tray's equilibrium (model/grasp_statics.hpp, through
/// estimation::synthesize_raw_reading), the MuJoCo cell measures it with a simulated
/// force/torque sensor and adds only the bias. The components that hand the streams to the
/// Balancer (sensor, camera, clock) are the same for both cells too.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <wrench_balancing/backend/simulated_cell.hpp>
#include <wrench_balancing/estimation/ft_preprocessing.hpp>
#include <wrench_balancing/robot/interfaces.hpp>

namespace wrench_balancing::backend {

/// A component whose lifecycle is a plain state variable.
template <typename Base>
class SimComponent : public Base {
 public:
  explicit SimComponent(std::string name) : name_(std::move(name)) {}
  robot::ReturnType configure() override {
    state_ = robot::LifecycleState::kInactive;
    return robot::ReturnType::kOk;
  }
  robot::ReturnType activate() override {
    if (state_ == robot::LifecycleState::kUnconfigured) return robot::ReturnType::kError;
    state_ = robot::LifecycleState::kActive;
    return robot::ReturnType::kOk;
  }
  robot::ReturnType deactivate() override {
    state_ = robot::LifecycleState::kInactive;
    return robot::ReturnType::kOk;
  }
  robot::LifecycleState lifecycle_state() const noexcept override { return state_; }
  std::string_view name() const noexcept override { return name_; }

 protected:
  bool active() const noexcept { return state_ == robot::LifecycleState::kActive; }

 private:
  std::string name_;
  robot::LifecycleState state_ = robot::LifecycleState::kUnconfigured;
};

/// The first fault of `kind` on `arm` (any arm when arm < 0) active at time t, or nullptr.
inline const Fault* find_active_fault(const std::vector<Fault>& faults, FaultKind kind, int arm,
                                      robot::Time t) noexcept {
  for (const auto& f : faults) {
    if (f.kind == kind && (f.arm == arm || arm < 0) && t >= f.start && t < f.end) return &f;
  }
  return nullptr;
}

/// One wrist sensor's stream: the latest sample and when the next one is due.
struct SensorChannel {
  robot::WrenchSample latest;
  double next_sample = 0.0;
  std::uint32_t sequence = 0;
};

/// Samples sensor `arm` at time t when a sample is due (at most once per call). The reading is
/// `noiseless_reading(tool)`, where `tool` is config.tools[arm] with any bias drift applied, plus
/// noise and the sensor faults of config.faults. Draws 6 normal numbers from `rng` per sample.
template <typename NoiselessReading>
void sample_sensor(SensorChannel& s, int arm, robot::Time t, const SimCellConfig& config,
                   std::mt19937& rng, NoiselessReading&& noiseless_reading) {
  if (t + 1e-12 < s.next_sample) return;
  s.next_sample += 1.0 / config.sensor_rate;
  const auto& faults = config.faults;
  if (find_active_fault(faults, FaultKind::kSensorDropout, arm, t) != nullptr) {
    s.latest.status = robot::SampleStatus::kMissing;
    return;
  }
  if (find_active_fault(faults, FaultKind::kStaleSensor, arm, t) != nullptr) return;
  estimation::ToolParameters tool = config.tools[static_cast<std::size_t>(arm)];
  if (const Fault* drift = find_active_fault(faults, FaultKind::kBiasDrift, arm, t)) {
    tool.bias_S.force().z() += drift->magnitude * (t - drift->start);
  }
  Wrench reading = noiseless_reading(static_cast<const estimation::ToolParameters&>(tool));
  std::normal_distribution<double> n01(0.0, 1.0);
  reading.force() += config.force_noise * Vector3(n01(rng), n01(rng), n01(rng));
  reading.torque() += config.torque_noise * Vector3(n01(rng), n01(rng), n01(rng));
  if (const Fault* spike = find_active_fault(faults, FaultKind::kSensorSpike, arm, t)) {
    reading.force().z() += spike->magnitude;
  }
  if (find_active_fault(faults, FaultKind::kSensorNaN, arm, t) != nullptr) {
    reading.force().x() = std::numeric_limits<double>::quiet_NaN();
  }
  s.latest.stamp = t;
  s.latest.sequence = ++s.sequence;
  s.latest.status = find_active_fault(faults, FaultKind::kSensorFault, arm, t) != nullptr
                        ? robot::SampleStatus::kFault
                        : robot::SampleStatus::kOk;
  s.latest.F_S = reading;
}

/// The camera's stream: the latest tray pose and when the next one is due.
struct VisionChannel {
  robot::TrayPoseSample latest;
  double next_sample = 0.0;
};

/// A wrist sensor that reports the latest sample of its channel.
class SimWrenchSensor final : public SimComponent<robot::WrenchSensor> {
 public:
  SimWrenchSensor(const SensorChannel& channel, std::string name)
      : SimComponent(std::move(name)), channel_(&channel) {}
  robot::ReturnType read(robot::WrenchSample& s) noexcept override {
    if (!active()) return robot::ReturnType::kError;
    s = channel_->latest;
    return robot::ReturnType::kOk;
  }

 private:
  const SensorChannel* channel_;
};

/// The camera: reports the latest tray pose of its channel.
class SimTrayCamera final : public SimComponent<robot::TrayPoseSource> {
 public:
  explicit SimTrayCamera(const VisionChannel& channel)
      : SimComponent("camera"), channel_(&channel) {}
  robot::ReturnType read(robot::TrayPoseSample& s) noexcept override {
    if (!active()) return robot::ReturnType::kError;
    s = channel_->latest;
    return robot::ReturnType::kOk;
  }

 private:
  const VisionChannel* channel_;
};

/// Simulated time: sleeping advances the cell's physics to the wake-up time.
class SimClock final : public robot::Clock {
 public:
  explicit SimClock(SimulatedCell& cell) : cell_(cell) {}
  robot::Time now() const noexcept override { return cell_.now(); }
  void sleep_until(robot::Time t) override { cell_.advance_to(t); }
  bool simulated() const noexcept override { return true; }

 private:
  SimulatedCell& cell_;
};

/// Samples the camera at time t when a frame is due: the true tray pose X_BT with the configured
/// noise (6 normal numbers from `rng`), dropouts and offsets.
inline void sample_vision(VisionChannel& v, robot::Time t, const RigidTransform& X_BT,
                          const SimCellConfig& config, std::mt19937& rng) {
  if (t + 1e-12 < v.next_sample) return;
  v.next_sample += 1.0 / config.vision_rate;
  if (find_active_fault(config.faults, FaultKind::kVisionDropout, -1, t) != nullptr) return;
  std::normal_distribution<double> n01(0.0, 1.0);
  RigidTransform X = X_BT;
  X.translation() += config.vision_position_noise * Vector3(n01(rng), n01(rng), n01(rng));
  const Vector3 w = config.vision_rotation_noise * Vector3(n01(rng), n01(rng), n01(rng));
  X.linear() =
      (Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? Vector3(w.normalized()) : Vector3::UnitZ()) *
       X.linear())
          .eval();
  if (const Fault* offset = find_active_fault(config.faults, FaultKind::kTrayPoseOffset, -1, t)) {
    X.translation() += offset->magnitude * offset->direction3.normalized();
  }
  robot::TrayPoseSample& out = v.latest;
  out.stamp = t;
  out.valid = true;
  out.X_BT = X;
  out.covariance.setZero();
  out.covariance.diagonal().head<3>().setConstant(std::pow(config.vision_position_noise, 2));
  out.covariance.diagonal().tail<3>().setConstant(std::pow(config.vision_rotation_noise, 2));
}

}  // namespace wrench_balancing::backend
