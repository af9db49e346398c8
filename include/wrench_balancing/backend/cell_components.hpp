#pragma once
/// @file
/// Pieces both simulated cells share (header-only, so the optional MuJoCo library needs nothing
/// compiled into the sim library): the lifecycle of a simulated component, fault look-up, the
/// wrist sensor's signal model (bias, bias drift, noise, spikes, NaN, dropout, stale samples,
/// status faults, sample rate and stamps) and the camera's (noise, rate, dropout, offset), the
/// arms' joint tracking and the grippers' requests, and the components over them
/// (SimCellComponents).
///
/// What each backend supplies is the noiseless reading: the mock synthesises it from the wrench
/// each grasp carries in the tray's equilibrium (model/grasp_statics.hpp, through
/// estimation::synthesize_raw_reading), the MuJoCo cell measures it with a simulated
/// force/torque sensor and adds only the bias. The components that hand the streams to the
/// Balancer (sensor, camera, clock) are the same for both cells too.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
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

/// The camera's stream: the latest tray pose, the objects it sees, and when the next frame is
/// due.
struct VisionChannel {
  robot::TrayPoseSample latest;
  robot::ObjectsSample objects;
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

/// The camera's view of the objects on the tray: the latest snapshot of its channel.
class SimObjectCamera final : public SimComponent<robot::ObjectSource> {
 public:
  explicit SimObjectCamera(const VisionChannel& channel)
      : SimComponent("object camera"), channel_(&channel) {}
  robot::ReturnType read(robot::ObjectsSample& s) noexcept override {
    if (!active() || channel_->objects.objects == nullptr) return robot::ReturnType::kError;
    s = channel_->objects;  // copies a pointer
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

/// True when two object lists have the same names and footprints, in order.
inline bool same_objects(const std::vector<model::PlacedObject>& a,
                         const std::vector<model::PlacedObject>& b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].footprint.vertices() != b[i].footprint.vertices()) {
      return false;
    }
  }
  return true;
}

/// Samples the camera at time t when a frame is due: the true tray pose X_BT with the configured
/// noise (6 normal numbers from `rng`), dropouts and offsets, and the objects on the tray (a new
/// snapshot only when they changed, so that the planner regrows its obstacles only then).
inline void sample_vision(VisionChannel& v, robot::Time t, const RigidTransform& X_BT,
                          const std::vector<model::PlacedObject>& objects,
                          const SimCellConfig& config, std::mt19937& rng) {
  if (t + 1e-12 < v.next_sample) return;
  v.next_sample += 1.0 / config.vision_rate;
  if (find_active_fault(config.faults, FaultKind::kVisionDropout, -1, t) != nullptr) return;
  if (v.objects.objects == nullptr || !same_objects(*v.objects.objects, objects)) {
    v.objects.objects = std::make_shared<const std::vector<model::PlacedObject>>(objects);
  }
  v.objects.stamp = t;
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

/// One simulated arm's joints and reference. The joints follow the reference as a first-order
/// lag (SimCellConfig::arm_time_constant), as a stiff position controller does.
struct SimArmState {
  robot::JointVector q, qd;  ///< joints now [rad, rad/s]
  robot::JointVector q_ref;  ///< the last accepted reference (a velocity one is checked, unused)
  /// A protective stop (the mock's answer to a collision): the arm holds where it is and refuses
  /// every reference from then on, as a real controller does until an operator resets it.
  bool stopped = false;

  /// At rest at joints q0, holding there.
  void start_at(const robot::JointVector& q0) {
    q = q_ref = q0;
    qd = robot::JointVector::Zero(q0.size());
  }
  /// One step of dt [s] of q' = (q_ref - q) / time_constant (exact for a constant reference).
  void follow_reference(double dt, double time_constant) noexcept {
    const double alpha = 1.0 - std::exp(-dt / std::max(time_constant, 1e-9));
    const robot::JointVector q_old = q;  // inline storage: no allocation
    q += alpha * (q_ref - q);
    qd = (q - q_old) / dt;
  }
};

/// One simulated gripper's force and mode. A request takes SimCellConfig::gripper_latency; the
/// force the fingers apply changes linearly meanwhile (a step change would lock the impact's
/// friction forces into the tray in MuJoCo, docs/mujoco.md), and the mode follows the new force
/// when the request completes.
struct SimGripperState {
  robot::GripperMode mode = robot::GripperMode::kHolding;
  double force = 20.0;             ///< of the last completed request [N]
  double target_force = 20.0;      ///< of the pending request [N]
  double start_force = 20.0;       ///< applied when the pending request was made [N]
  robot::Time requested_at = 0.0;  ///< when it was made
  robot::Time done_at = -1.0;      ///< when it completes (< 0: no request pending)

  bool busy() const noexcept { return done_at >= 0.0; }
  bool sliding() const noexcept { return mode == robot::GripperMode::kSliding && !busy(); }
  /// The force the fingers apply at time `now` [N].
  double applied_force(robot::Time now) const noexcept {
    if (!busy()) return force;
    const double span = done_at - requested_at;
    const double s = span > 0.0 ? std::clamp((now - requested_at) / span, 0.0, 1.0) : 1.0;
    return start_force + s * (target_force - start_force);
  }
  /// Starts a request for `new_force` at time `now`; false, changing nothing, for a force
  /// outside the gripper's range.
  bool request(double new_force, robot::Time now, const SimCellConfig& config) noexcept {
    if (!std::isfinite(new_force) || new_force < config.gripper.min_grip_force ||
        new_force > config.gripper.max_grip_force) {
      return false;
    }
    start_force = applied_force(now);
    requested_at = now;
    target_force = new_force;
    done_at = now + config.gripper_latency;
    return true;
  }
  /// Completes the pending request when it is due at time t: its force, and the mode that force
  /// gives (SimCellConfig::hold_force_min, slide_force_max).
  void complete_if_due(robot::Time t, const SimCellConfig& config) noexcept {
    if (!busy() || t < done_at) return;
    force = target_force;
    done_at = -1.0;
    if (force >= config.hold_force_min) {
      mode = robot::GripperMode::kHolding;
    } else if (force <= config.slide_force_max && force > 0.0) {
      mode = robot::GripperMode::kSliding;
    } else if (force == 0.0) {
      mode = robot::GripperMode::kOpen;
    } else {
      mode = robot::GripperMode::kHolding;  // between: treated as a (weak) hold
    }
  }
};

/// An arm over its SimArmState: reads the joints, takes references within the joint limits and
/// SimCellConfig::max_reference_jump of the joints (one value per joint, velocity optional),
/// refuses everything once stopped.
class SimArm final : public SimComponent<robot::Arm> {
 public:
  SimArm(std::string name, SimArmState& state, const motion::KinematicChain& chain,
         const robot::Time& now, const SimCellConfig& config)
      : SimComponent(std::move(name)),
        state_(&state),
        chain_(&chain),
        now_(&now),
        config_(&config) {}
  robot::ReturnType read(robot::JointState& s) noexcept override {
    if (!active()) return robot::ReturnType::kError;
    s.stamp = *now_;
    s.position = state_->q;
    s.velocity = state_->qd;
    return robot::ReturnType::kOk;
  }
  robot::ReturnType write(const robot::JointCommand& c) noexcept override {
    if (!active() || state_->stopped) return robot::ReturnType::kError;
    // within_limits() also refuses a reference without one value per joint.
    const bool feed_forward = c.velocity.size() != 0;
    if ((feed_forward && c.velocity.size() != chain_->size()) ||
        !chain_->within_limits(c.position) || !c.position.allFinite() || !c.velocity.allFinite() ||
        (c.position - state_->q).cwiseAbs().maxCoeff() > config_->max_reference_jump) {
      return robot::ReturnType::kError;
    }
    state_->q_ref = c.position;
    return robot::ReturnType::kOk;
  }
  robot::ReturnType hold() noexcept override {
    state_->q_ref = state_->q;
    return robot::ReturnType::kOk;
  }

 private:
  SimArmState* state_;
  const motion::KinematicChain* chain_;
  const robot::Time* now_;
  const SimCellConfig* config_;
};

/// A gripper over its SimGripperState: reports the applied force and the fingers' opening
/// (`width`, e.g. measured by the physics; by default the tray's thickness, closed on it).
class SimGripper final : public SimComponent<robot::Gripper> {
 public:
  SimGripper(std::string name, SimGripperState& state, const robot::Time& now,
             const SimCellConfig& config, std::function<double()> width = {})
      : SimComponent(std::move(name)),
        state_(&state),
        now_(&now),
        config_(&config),
        width_(std::move(width)) {}
  robot::ReturnType read(robot::GripperState& s) noexcept override {
    if (!active()) return robot::ReturnType::kError;
    s.stamp = *now_;
    s.busy = state_->busy();
    s.mode = s.busy ? robot::GripperMode::kMoving : state_->mode;
    s.force = state_->applied_force(*now_);
    s.width = width_ ? width_() : config_->tray.thickness;
    return robot::ReturnType::kOk;
  }
  robot::ReturnType request_grip(double force) noexcept override { return request(force); }
  robot::ReturnType request_slide(double force) noexcept override { return request(force); }

 private:
  robot::ReturnType request(double force) noexcept {
    return active() && state_->request(force, *now_, *config_) ? robot::ReturnType::kOk
                                                               : robot::ReturnType::kError;
  }
  SimGripperState* state_;
  const robot::Time* now_;
  const SimCellConfig* config_;
  std::function<double()> width_;
};

/// What a simulated cell keeps of its arms, grippers and streams, and the components it hands to
/// the Balancer over them (cell()). Not movable: the components point into it.
struct SimCellComponents {
  /// @param config the cell's own copy (the components keep pointers to it)
  /// @param now the cell's clock [s]
  /// @param widths per gripper, the fingers' opening when the backend measures it
  SimCellComponents(const SimCellConfig& config, const robot::Time& now, SimulatedCell& cell,
                    std::array<std::function<double()>, 2> widths = {})
      : arm_components{SimArm(arm_name(config, 0) + " arm", arms[0],
                              config.kinematics.chain(planning::Arm::kFirst), now, config),
                       SimArm(arm_name(config, 1) + " arm", arms[1],
                              config.kinematics.chain(planning::Arm::kSecond), now, config)},
        gripper_components{SimGripper(arm_name(config, 0) + " gripper", grippers[0], now, config,
                                      std::move(widths[0])),
                           SimGripper(arm_name(config, 1) + " gripper", grippers[1], now, config,
                                      std::move(widths[1]))},
        sensor_components{SimWrenchSensor(sensors[0], arm_name(config, 0) + " F/T sensor"),
                          SimWrenchSensor(sensors[1], arm_name(config, 1) + " F/T sensor")},
        camera(vision),
        object_camera(vision),
        clock(cell),
        config_(&config) {}
  SimCellComponents(const SimCellComponents&) = delete;
  SimCellComponents& operator=(const SimCellComponents&) = delete;

  /// The interfaces of robot/interfaces.hpp over these components.
  robot::Cell cell() {
    robot::Cell c;
    for (std::size_t i = 0; i < 2; ++i) {
      c.arms[i] = &arm_components[i];
      c.grippers[i] = &gripper_components[i];
      c.sensors[i] = &sensor_components[i];
    }
    c.tray_pose = &camera;
    c.clock = &clock;
    if (config_->object_camera) c.objects = &object_camera;
    return c;
  }

  std::array<SimArmState, 2> arms{};
  std::array<SimGripperState, 2> grippers{};
  std::array<SensorChannel, 2> sensors{};
  VisionChannel vision;
  std::array<SimArm, 2> arm_components;
  std::array<SimGripper, 2> gripper_components;
  std::array<SimWrenchSensor, 2> sensor_components;
  SimTrayCamera camera;
  SimObjectCamera object_camera;
  SimClock clock;

 private:
  const SimCellConfig* config_;
};

/// The joints of arm `arm` at its initial grasp (SimCellConfig::initial_grasps) by IK.
/// @throws std::invalid_argument naming the grasp when it is off the tray or unreachable
inline robot::JointVector initial_joints(const SimCellConfig& config, int arm) {
  const auto& grasp = config.initial_grasps[static_cast<std::size_t>(arm)];
  const std::string field = "initial_grasps[" + std::to_string(arm) + "]";
  if (!config.tray.outline.contains(grasp.p_T)) {
    throw_invalid_argument(
        "SimCellConfig", field,
        "(" + std::to_string(grasp.p_T.x()) + ", " + std::to_string(grasp.p_T.y()) + ")",
        "must lie on the tray");
  }
  const motion::GraspIkResult ik =
      joints_at_grasp(config.kinematics, static_cast<planning::Arm>(arm), grasp, config.X_BT,
                      config.tray.thickness);
  if (!ik.ok()) {
    throw_invalid_argument("SimCellConfig", field, "unreachable",
                           "no IK solution for this grasp at this tray pose");
  }
  return ik.q;
}

}  // namespace wrench_balancing::backend
