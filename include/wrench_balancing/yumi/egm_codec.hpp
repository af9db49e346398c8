#pragma once
/// @file
/// Externally Guided Motion (EGM) messages in SI units and chain order, and their wire codec.
/// The codec hides protobuf (pimpl): EgmRobot bytes -> EgmRobotMessage, EgmSensorMessage ->
/// EgmSensor bytes. Units: the wire carries degrees (and deg/s); these structs carry radians in
/// the chain order of motion::YumiModel (ABB axes 1, 2, 7, 3, 4, 5, 6). On the wire joints[0..5]
/// are ABB axes 1-6 and externalJoints[0] is ABB axis 7 (docs/yumi_facts.md §3).

#include <cstddef>
#include <cstdint>
#include <memory>

#include <wrench_balancing/motion/yumi_model.hpp>
#include <wrench_balancing/robot/interfaces.hpp>

namespace wrench_balancing::yumi {

/// EgmMotorState.state.
enum class EgmMotorState : std::uint8_t { kUndefined = 0, kOn = 1, kOff = 2 };
/// EgmMCIState.state (the motion control interface of the EGM session).
enum class EgmMciState : std::uint8_t { kUndefined = 0, kError = 1, kStopped = 2, kRunning = 3 };
/// EgmRapidCtrlExecState.state.
enum class EgmRapidExecState : std::uint8_t { kUndefined = 0, kStopped = 1, kRunning = 2 };

/// Wire axis values [deg] of one arm: axes_1_6[k] is ABB axis k+1, axis_7 is ABB axis 7.
struct AbbAxes {
  std::array<double, 6> axes_1_6{};
  double axis_7 = 0.0;
};

/// Wire [deg] -> chain order [rad], by motion::kYumiAbbAxis.
robot::JointVector abb_degrees_to_chain_radians(const AbbAxes& abb) noexcept;
/// Chain order [rad] -> wire [deg], by motion::kYumiAbbAxis.
AbbAxes chain_radians_to_abb_degrees(const robot::JointVector& q) noexcept;

/// A decoded EgmRobot (robot -> PC), converted to SI units and chain order.
struct EgmRobotMessage {
  std::uint32_t seqno = 0;    ///< header.seqno
  std::uint32_t time_ms = 0;  ///< header.tm [ms]
  robot::JointVector q;       ///< feedBack joints [rad], chain order
  bool has_feedback_time = false;
  double feedback_time = 0.0;  ///< feedBack.time as sec + usec [s], robot clock
  bool has_planned = false;
  robot::JointVector q_planned;  ///< planned joints [rad], chain order (when has_planned)
  EgmMotorState motor_state = EgmMotorState::kUndefined;
  EgmMciState mci_state = EgmMciState::kUndefined;
  EgmRapidExecState rapid_exec_state = EgmRapidExecState::kUndefined;
  bool mci_convergence_met = false;
  bool has_utilization_rate = false;
  double utilization_rate = 0.0;  ///< [%]
};

/// Outcome of decoding one datagram.
enum class EgmDecodeStatus : std::uint8_t {
  kOk = 0,
  kMalformed,        ///< not a parseable EgmRobot (truncated, garbage)
  kMissingHeader,    ///< no header.seqno
  kMissingFeedback,  ///< feedBack lacks 6 joints and 1 external joint
  kNotFinite,        ///< a feedback value is NaN or infinite
};

/// A reference for one EGM cycle (PC -> robot), SI units and chain order.
struct EgmSensorMessage {
  std::uint32_t seqno = 0;    ///< header.seqno
  std::uint32_t time_ms = 0;  ///< header.tm [ms]
  robot::JointVector q;       ///< position reference [rad], chain order
  robot::JointVector qd;      ///< feed-forward speed [rad/s], chain order
};

/// Largest EgmSensor encode_sensor() writes; a buffer this size always suffices.
inline constexpr std::size_t kEgmSensorMaxBytes = 512;

/// Encoder/decoder of EGM datagrams. Reuses one message object per direction, so decoding
/// allocates only until protobuf's repeated fields have grown once. Not thread-safe: one per
/// thread.
class EgmCodec {
 public:
  EgmCodec();
  ~EgmCodec();
  EgmCodec(const EgmCodec&) = delete;
  EgmCodec& operator=(const EgmCodec&) = delete;

  /// Decodes one EgmRobot datagram; `out` is written only when the result is kOk. Unknown
  /// fields (testSignals, measuredForce, RobotWare 7 additions) are skipped; repeated doubles
  /// are accepted packed and unpacked.
  EgmDecodeStatus decode_robot(const std::uint8_t* data, std::size_t size,
                               EgmRobotMessage& out) noexcept;
  /// Encodes an EgmSensor (header with mtype CORRECTION, planned joints and speedRef) into
  /// `buffer`; returns the byte count, or 0 if `capacity` is too small.
  std::size_t encode_sensor(const EgmSensorMessage& in, std::uint8_t* buffer,
                            std::size_t capacity) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wrench_balancing::yumi
