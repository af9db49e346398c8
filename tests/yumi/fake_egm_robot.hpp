#pragma once
// A scripted EGM robot for the adapter's unit tests: a UDP client (loopback::UdpPeer, which the
// physics-driven fake controller of src/loopback/ uses too) that sends EgmRobot datagrams
// (hand-built wire bytes or protobuf-serialised) to the adapter's port and reads the EgmSensor
// replies. Optionally streams every `period` on its own thread, like the controller at 250 Hz.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "egm.pb.h"
#include "loopback/udp_peer.hpp"
#include "yumi/protobuf_wire.hpp"

namespace wrench_balancing::yumi::test {

/// What the robot reports in one packet (wire units: degrees, ABB axis order).
struct RobotPacket {
  std::uint32_t seqno = 1;
  std::uint32_t tm = 0;              ///< [ms]
  std::array<double, 6> axes_1_6{};  ///< feedback ABB axes 1-6 [deg]
  double axis_7 = 0.0;               ///< feedback ABB axis 7 [deg]
  bool with_time = true;             ///< feedBack.time = tm
  bool packed = false;               ///< repeated doubles packed
  bool with_unknown_fields = false;  ///< testSignals, measuredForce, fields 11-15
  std::uint32_t motor_state = 1;     ///< ON
  std::uint32_t mci_state = 3;       ///< RUNNING
  double utilization = 42.5;         ///< [%]
};

/// EgmRobot built byte by byte from the field numbers in docs/yumi_facts.md §3.
inline std::vector<std::uint8_t> wire_robot_packet(const RobotPacket& p) {
  auto doubles = [&p](Wire& w, const std::vector<double>& v) {
    if (p.packed) {
      w.packed_doubles(1, v);
    } else {
      w.unpacked_doubles(1, v);
    }
  };
  Wire header;
  header.varint_field(1, p.seqno).varint_field(2, p.tm).varint_field(3, 2);  // mtype DATA
  Wire joints, external, clock, feedback;
  doubles(joints, std::vector<double>(p.axes_1_6.begin(), p.axes_1_6.end()));
  doubles(external, {p.axis_7});
  clock.varint_field(1, p.tm / 1000).varint_field(2, 1000ull * (p.tm % 1000));
  feedback.message_field(1, joints).message_field(3, external);
  if (p.with_time) feedback.message_field(4, clock);
  Wire motor, mci, robot;
  motor.varint_field(1, p.motor_state);
  mci.varint_field(1, p.mci_state);
  robot.message_field(1, header).message_field(2, feedback);
  if (p.with_unknown_fields) {
    Wire test_signals, force;
    test_signals.unpacked_doubles(1, {1.0, 2.0, 3.0});
    force.varint_field(1, 1).packed_doubles(2, {0.5, -0.5, 9.81, 0.0, 0.0, 0.1});
    robot.message_field(7, test_signals).message_field(9, force);
    robot.varint_field(11, 7).fixed32_field(12, 0xDEADBEEF).double_field(13, 3.5);
    robot.bytes_field(15, {1, 2, 3, 4, 5});
    robot.message_field(2000, header);  // a far-future field number
  }
  robot.message_field(4, motor).message_field(5, mci).double_field(10, p.utilization);
  return robot.bytes;
}

/// The same packet through protobuf's serialiser (our egm.proto).
inline std::vector<std::uint8_t> protobuf_robot_packet(const RobotPacket& p) {
  abb::egm::EgmRobot m;
  m.mutable_header()->set_seqno(p.seqno);
  m.mutable_header()->set_tm(p.tm);
  m.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_DATA);
  auto* fb = m.mutable_feedback();
  for (double v : p.axes_1_6) fb->mutable_joints()->add_joints(v);
  fb->mutable_externaljoints()->add_joints(p.axis_7);
  if (p.with_time) {
    fb->mutable_time()->set_sec(p.tm / 1000);
    fb->mutable_time()->set_usec(1000ull * (p.tm % 1000));
  }
  m.mutable_motorstate()->set_state(
      static_cast<abb::egm::EgmMotorState::MotorStateType>(p.motor_state));
  m.mutable_mcistate()->set_state(static_cast<abb::egm::EgmMCIState::MCIStateType>(p.mci_state));
  m.set_utilizationrate(p.utilization);
  std::vector<std::uint8_t> bytes(m.ByteSizeLong());
  m.SerializeToArray(bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

/// An EgmSensor reply read with the hand-written wire reader (field numbers from the facts).
struct SensorReply {
  bool ok = false;
  std::uint32_t seqno = 0;
  std::uint32_t tm = 0;
  std::uint64_t mtype = 0;
  std::vector<double> planned_1_6, planned_7, speed_1_6, speed_7;  // [deg], [deg/s]
};

inline SensorReply parse_sensor_reply(const std::vector<std::uint8_t>& bytes) {
  SensorReply r;
  std::multimap<std::uint32_t, WireField> top;
  if (!parse_wire(bytes, top)) return r;
  const auto header = wire_sub(top, 1);
  const auto planned = wire_sub(top, 2);
  const auto speed = wire_sub(top, 3);
  if (header.count(1) != 1) return r;
  r.seqno = static_cast<std::uint32_t>(header.find(1)->second.value);
  if (header.count(2) == 1) r.tm = static_cast<std::uint32_t>(header.find(2)->second.value);
  if (header.count(3) == 1) r.mtype = header.find(3)->second.value;
  r.planned_1_6 = wire_doubles(wire_sub(planned, 1), 1);
  r.planned_7 = wire_doubles(wire_sub(planned, 3), 1);
  r.speed_1_6 = wire_doubles(wire_sub(speed, 1), 1);
  r.speed_7 = wire_doubles(wire_sub(speed, 3), 1);
  r.ok = true;
  return r;
}

class FakeEgmRobot {
 public:
  explicit FakeEgmRobot(std::uint16_t target_port) : peer_("FakeEgmRobot") {
    peer_.set_destination(target_port);
  }
  ~FakeEgmRobot() { stop_streaming(); }
  FakeEgmRobot(const FakeEgmRobot&) = delete;
  FakeEgmRobot& operator=(const FakeEgmRobot&) = delete;

  void send(const std::vector<std::uint8_t>& bytes) { peer_.send(bytes); }
  /// Waits up to timeout_ms for one reply.
  std::optional<std::vector<std::uint8_t>> receive(int timeout_ms = 1000) {
    return peer_.receive(timeout_ms);
  }
  /// Sends and waits for the reply.
  std::optional<SensorReply> exchange(const std::vector<std::uint8_t>& bytes,
                                      int timeout_ms = 1000) {
    send(bytes);
    auto reply = receive(timeout_ms);
    if (!reply) return std::nullopt;
    return parse_sensor_reply(*reply);
  }

  /// Streams `packet` (seqno incremented) every `period` on a thread; replies are kept.
  void start_streaming(RobotPacket packet, std::chrono::microseconds period) {
    stop_streaming();
    set_stream_position(packet.axes_1_6, packet.axis_7);
    running_ = true;
    thread_ = std::thread([this, packet, period]() mutable {
      auto next = std::chrono::steady_clock::now();
      while (running_) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          packet.axes_1_6 = stream_axes_;
          packet.axis_7 = stream_axis_7_;
        }
        send(wire_robot_packet(packet));
        ++packet.seqno;
        packet.tm += static_cast<std::uint32_t>(period.count() / 1000);
        if (auto r = receive(static_cast<int>(period.count() / 1000) + 1)) {
          std::lock_guard<std::mutex> lock(mutex_);
          last_reply_ = parse_sensor_reply(*r);
          ++replies_;
        }
        next += period;
        std::this_thread::sleep_until(next);
      }
    });
  }
  void set_stream_position(const std::array<double, 6>& axes_1_6, double axis_7) {
    std::lock_guard<std::mutex> lock(mutex_);
    stream_axes_ = axes_1_6;
    stream_axis_7_ = axis_7;
  }
  void stop_streaming() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  SensorReply last_reply() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_reply_;
  }
  std::uint64_t replies() {
    std::lock_guard<std::mutex> lock(mutex_);
    return replies_;
  }

 private:
  loopback::UdpPeer peer_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::array<double, 6> stream_axes_{};
  double stream_axis_7_ = 0.0;
  SensorReply last_reply_;
  std::uint64_t replies_ = 0;
};

}  // namespace wrench_balancing::yumi::test
