#pragma once
/// @file
/// The mock backend: a deterministic, seeded, quasi-static simulation of the paper's cell — a
/// YuMi holding a tray with two SmartGrippers and wrist F/T sensors, a camera reporting the tray
/// pose. It implements the robot interfaces (robot/interfaces.hpp), runs on simulated time
/// (SimClock::sleep_until advances the physics), and its payload limits are physics: an arm
/// loaded beyond its limit drops the tray and the episode fails.
///
/// What is simulated, each physics step (4 ms by default):
///  - arms track their joint references with a first-order lag;
///  - gripper requests complete after a latency (RWS commands take hundreds of ms);
///  - contacts: a holding gripper keeps its contact point; a sliding one follows its TCP
///    (forward kinematics, expressed in T); the tray itself stays put (quasi-static);
///  - loads by the wrench model (eq. 1-9) from the true COM of tray + objects;
///  - sensor readings: the inverse of the preprocessing (tool gravity, bias, noise) at 1 kHz;
///  - vision: the tray pose with noise at 30 Hz;
///  - scripted object events and injected faults.

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <wrench_balancing/estimation/ft_preprocessing.hpp>
#include <wrench_balancing/model/gripper.hpp>
#include <wrench_balancing/model/tray.hpp>
#include <wrench_balancing/model/wrench_model.hpp>
#include <wrench_balancing/motion/yumi_model.hpp>
#include <wrench_balancing/pipeline/safety_monitor.hpp>
#include <wrench_balancing/planning/contact_path.hpp>
#include <wrench_balancing/robot/interfaces.hpp>

namespace wrench_balancing::mock {

/// An object placed on or removed from the tray at time t.
struct ObjectEvent {
  robot::Time t = 0.0;
  bool add = true;             ///< true: place `object`; false: remove the object named `name`
  model::PlacedObject object;  ///< for add
  std::string name;            ///< for remove
};

enum class FaultKind : std::uint8_t {
  kSensorDropout,   ///< no samples from `arm`'s sensor (reads report kMissing)
  kSensorNaN,       ///< `arm`'s sensor reports NaN
  kSensorSpike,     ///< adds `magnitude` [N] along the sensor's z to `arm`'s readings
  kBiasDrift,       ///< `arm`'s force bias drifts by `magnitude` [N/s] along the sensor's z
  kStaleSensor,     ///< `arm`'s sensor repeats its last sample with its old stamp
  kSensorFault,     ///< `arm`'s sensor reports a non-zero status word
  kObjectSlides,    ///< the object `object` slides by `direction` * `magnitude` [m/s] while a
                    ///< gripper slides
  kTrayPoseOffset,  ///< vision reports the tray moved by `direction3` * `magnitude` [m]
  kVisionDropout,   ///< no tray pose updates
};

struct Fault {
  /// A fault of `kind` on `arm` between `start` and `end` [s].
  static Fault on_arm(FaultKind kind, robot::Time start, robot::Time end, int arm,
                      double magnitude = 0.0) {
    Fault f;
    f.kind = kind;
    f.start = start;
    f.end = end;
    f.arm = arm;
    f.magnitude = magnitude;
    return f;
  }

  FaultKind kind = FaultKind::kSensorDropout;
  robot::Time start = 0.0;
  robot::Time end = 1e9;
  int arm = 0;  ///< 0 or 1 (arm 1 or 2)
  double magnitude = 0.0;
  Vector2 direction = Vector2::UnitX();
  Vector3 direction3 = Vector3::UnitX();
  std::string object;
};

/// Everything the simulated cell is made of.
struct MockCellConfig {
  model::TrayModel tray = model::TrayModel::paper_tray();
  model::GripperModel gripper = model::GripperModel::yumi_smart_gripper();
  motion::YumiModelOptions yumi;
  /// True tray pose in the base frame.
  RigidTransform X_BT = RigidTransform::Identity();
  /// Initial grasps (arm 1 right at -x, arm 2 left at +x).
  std::array<planning::ContactWaypoint, 2> initial_grasps{};
  std::vector<model::PlacedObject> objects;
  std::vector<ObjectEvent> events;
  std::vector<Fault> faults;

  /// Tool below each sensor (gripper) and the sensor's bias, in the sensor frame.
  std::array<estimation::ToolParameters, 2> tools{};
  double force_noise = 0.02;              ///< sensor force noise std [N]
  double torque_noise = 0.001;            ///< sensor torque noise std [N m]
  double sensor_rate = 1000.0;            ///< [Hz]
  double vision_rate = 30.0;              ///< [Hz]
  double vision_position_noise = 0.0005;  ///< [m] std per axis
  double vision_rotation_noise = 0.002;   ///< [rad] std per axis

  double arm_time_constant = 0.01;  ///< first-order tracking lag [s]
  double max_reference_jump =
      0.2;                       ///< a reference further than this from the state is refused [rad]
  double gripper_latency = 0.3;  ///< time for a grip/slide request to take effect [s]
  double hold_force_min = 10.0;  ///< grip force at/above which a gripper holds rigidly [N]
  double slide_force_max = 8.0;  ///< grip force at/below which fingers can slide [N]

  /// Physics: above these the arm drops the tray and the episode fails.
  std::array<pipeline::ArmLoadLimits, 2> payload{};
  double drag_tolerance =
      0.004;  ///< a holding gripper pulled this far from its contact drags the tray [m]
  double contact_tolerance =
      0.004;  ///< a sliding TCP this far from the tray plane loses contact [m]

  /// Physics step [s]: EGM's 4 ms control period. Sensors are sampled at most once a step
  /// (only the latest sample matters to a 250 Hz loop).
  double physics_dt = 0.004;
  std::uint32_t seed = 1;

  /// The paper's cell: tray at motion::default_tray_pose(), grasps at the middle of the short
  /// edges, SmartGripper tool parameters behind an F/T sensor, no objects.
  static MockCellConfig paper_cell();
};

/// Ground truth of the simulation, for tests and reports (never seen by the Balancer).
struct MockTruth {
  robot::Time t = 0.0;
  std::array<planning::ContactWaypoint, 2> contacts{};
  model::TrayLoad load;                      ///< tray + objects
  model::WrenchModelQuantities wrenches;     ///< eq. (1)-(9) at the true contacts and COM
  std::array<double, 2> arm_force{};         ///< |f_i| [N]
  std::array<double, 2> arm_torque{};        ///< |tau_i| [N m]
  double peak_load_ratio = 0.0;              ///< max over time and arms of load / limit
  bool dropped = false;                      ///< the episode failed
  std::string failure;                       ///< why, when dropped
  std::vector<model::PlacedObject> objects;  ///< on the tray now
};

/// The simulated cell. Owns every component; cell() hands out the interfaces.
class MockCell {
 public:
  explicit MockCell(const MockCellConfig& config);
  ~MockCell();
  MockCell(const MockCell&) = delete;
  MockCell& operator=(const MockCell&) = delete;

  /// Non-owning interfaces for the Balancer; valid while this object lives.
  robot::Cell cell();
  /// Advances the simulation to time t (no-op for t <= now).
  void advance_to(robot::Time t);
  robot::Time now() const noexcept;
  const MockTruth& truth() const noexcept;
  const MockCellConfig& config() const noexcept;
  const motion::YumiModel& yumi() const noexcept;
  /// Joint positions of each arm now [rad].
  std::array<robot::JointVector, 2> joint_positions() const;
  /// Pose of each wrist sensor frame S in B (what the Balancer computes by FK).
  static RigidTransform sensor_pose(const motion::YumiModel& yumi, planning::Arm arm,
                                    const robot::JointVector& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wrench_balancing::mock
