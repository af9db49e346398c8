#include <wrench_balancing/yumi/egm_arm.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "yumi/fake_egm_robot.hpp"
#include "yumi/test_util.hpp"

namespace wrench_balancing::yumi {
namespace {

using robot::ReturnType;
using test::RobotPacket;

EgmArmConfig loopback_config() {
  EgmArmConfig c;
  c.bind_address = "127.0.0.1";
  c.port = 0;                // ephemeral: parallel test runs never collide
  c.feedback_timeout = 1.0;  // the tests exchange packets by hand, not every 4 ms
  c.activation_timeout = 2.0;
  // Generous, so that a loaded machine (sanitizers, parallel ctest) never trips the watchdog
  // between a write() and the next packet; the watchdog test sets its own.
  c.watchdog_timeout = 1.0;
  return c;
}

RobotPacket packet(std::uint32_t seqno) {
  RobotPacket p;
  p.seqno = seqno;
  p.tm = 4 * seqno;
  p.axes_1_6 = {10, -20, 30, -40, 50, -60};
  p.axis_7 = 70;
  return p;
}

// The feedback of packet(): chain order [rad] (hand-computed, see egm_codec_test.cpp).
robot::JointVector measured() {
  robot::JointVector q(motion::kYumiJoints);
  q << 0.17453292519943295, -0.3490658503988659, 1.2217304763960306, 0.5235987755982988,
      -0.6981317007977318, 0.8726646259971648, -1.0471975511965976;
  return q;
}

void expect_reply_position(const test::SensorReply& r, const std::array<double, 6>& axes_1_6,
                           double axis_7, double tol = 1e-9) {
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.planned_1_6.size(), 6u);
  ASSERT_EQ(r.planned_7.size(), 1u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(r.planned_1_6[k], axes_1_6[k], tol) << k;
  EXPECT_NEAR(r.planned_7[0], axis_7, tol);
}

void expect_zero_speed(const test::SensorReply& r) {
  ASSERT_EQ(r.speed_1_6.size(), 6u);
  for (double v : r.speed_1_6) EXPECT_EQ(v, 0.0);
  ASSERT_EQ(r.speed_7.size(), 1u);
  EXPECT_EQ(r.speed_7[0], 0.0);
}

// A configured and activated arm with a fake robot that has sent one packet.
struct Rig {
  explicit Rig(EgmArmConfig c = loopback_config()) : arm(c) {
    EXPECT_EQ(arm.configure(), ReturnType::kOk) << arm.last_error();
    robot = std::make_unique<test::FakeEgmRobot>(arm.local_port());
    EXPECT_TRUE(robot->exchange(test::wire_robot_packet(packet(seq++))).has_value());
    EXPECT_EQ(arm.activate(), ReturnType::kOk) << arm.last_error();
  }
  std::optional<test::SensorReply> tick() {
    return robot->exchange(test::wire_robot_packet(packet(seq++)));
  }
  EgmArm arm;
  std::unique_ptr<test::FakeEgmRobot> robot;
  std::uint32_t seq = 1;
};

TEST(EgmArm, LifecycleMisuseReturnsError) {
  EgmArmConfig c = loopback_config();
  c.activation_timeout = 0.05;
  EgmArm arm(c);
  robot::JointState js;
  robot::JointCommand cmd;
  EXPECT_EQ(arm.lifecycle_state(), robot::LifecycleState::kUnconfigured);
  EXPECT_EQ(arm.read(js), ReturnType::kError);
  EXPECT_EQ(arm.write(cmd), ReturnType::kError);
  EXPECT_EQ(arm.hold(), ReturnType::kError);
  EXPECT_EQ(arm.activate(), ReturnType::kError);
  EXPECT_NE(arm.last_error().find("before configure"), std::string::npos) << arm.last_error();
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  EXPECT_NE(arm.local_port(), 0);
  EXPECT_EQ(arm.read(js), ReturnType::kError);  // inactive
  // No robot sends anything: activation times out with a message naming the port.
  EXPECT_EQ(arm.activate(), ReturnType::kError);
  EXPECT_NE(
      arm.last_error().find("no EgmRobot packet on UDP port " + std::to_string(arm.local_port())),
      std::string::npos)
      << arm.last_error();
  EXPECT_EQ(arm.lifecycle_state(), robot::LifecycleState::kInactive);
}

TEST(EgmArm, RejectsBadConfiguration) {
  EgmArmConfig c = loopback_config();
  c.max_step = 0.0;
  try {
    EgmArm arm(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_step"), std::string::npos) << e.what();
  }
  c = loopback_config();
  c.watchdog_timeout = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(EgmArm{c}, std::invalid_argument);
}

TEST(EgmArm, AnswersEveryPacketBeforeActivationWithTheMeasuredPosition) {
  EgmArm arm(loopback_config());
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  for (std::uint32_t s = 1; s <= 3; ++s) {
    const auto r = robot.exchange(test::wire_robot_packet(packet(s)));
    ASSERT_TRUE(r.has_value());
    expect_reply_position(*r, {10, -20, 30, -40, 50, -60}, 70);
    expect_zero_speed(*r);
    EXPECT_EQ(r->seqno, s);  // our own header.seqno counts our replies
    EXPECT_EQ(r->mtype, 3u);
  }
  EXPECT_TRUE(test::wait_until([&] { return arm.status().replies_sent == 3u; }));
}

TEST(EgmArm, ReadGivesRadiansInChainOrderAndFiniteDifferenceVelocity) {
  Rig rig;
  robot::JointState js;
  ASSERT_EQ(rig.arm.read(js), ReturnType::kOk);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(js.position[i], measured()[i], 1e-15);
  // Next packet 4 ms later: axis 1 +0.4 deg, axis 7 -0.2 deg -> 100 and -50 deg/s.
  RobotPacket p = packet(rig.seq++);
  p.axes_1_6[0] += 0.4;
  p.axis_7 -= 0.2;
  ASSERT_TRUE(rig.robot->exchange(test::wire_robot_packet(p)).has_value());
  ASSERT_EQ(rig.arm.read(js), ReturnType::kOk);
  EXPECT_NEAR(js.velocity[0], 1.7453292519943295, 1e-9);   // 100 deg/s
  EXPECT_NEAR(js.velocity[2], -0.8726646259971648, 1e-9);  // -50 deg/s, chain joint 3
  EXPECT_NEAR(js.velocity[1], 0.0, 1e-12);
}

TEST(EgmArm, ProtobufSerialisedPacketsWorkToo) {
  EgmArm arm(loopback_config());
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  const auto r = robot.exchange(test::protobuf_robot_packet(packet(1)));
  ASSERT_TRUE(r.has_value());
  expect_reply_position(*r, {10, -20, 30, -40, 50, -60}, 70);
}

TEST(EgmArm, WrittenReferenceIsSentInDegreesAndAbbOrder) {
  Rig rig;
  robot::JointCommand cmd;
  cmd.position = measured();
  cmd.position[2] += 0.01;  // chain joint 3 = ABB axis 7
  cmd.position[3] -= 0.02;  // chain joint 4 = ABB axis 3
  cmd.velocity.setZero(motion::kYumiJoints);
  cmd.velocity[2] = 0.5;
  ASSERT_EQ(rig.arm.write(cmd), ReturnType::kOk);
  const auto r = rig.tick();
  ASSERT_TRUE(r.has_value());
  // 0.01 rad = 0.5729577951308232 deg; 0.02 rad = 1.1459155902616465 deg; 0.5 rad/s =
  // 28.64788975654116 deg/s.
  expect_reply_position(*r, {10, -20, 30 - 1.1459155902616465, -40, 50, -60},
                        70 + 0.5729577951308232);
  ASSERT_EQ(r->speed_7.size(), 1u);
  EXPECT_NEAR(r->speed_7[0], 28.64788975654116, 1e-9);
  EXPECT_FALSE(rig.arm.status().holding);
}

TEST(EgmArm, WatchdogTurnsAStaleReferenceIntoHold) {
  EgmArmConfig c = loopback_config();
  c.watchdog_timeout = 0.15;
  Rig rig(c);
  robot::JointCommand cmd;
  cmd.position = measured();
  cmd.position[0] += 0.03;
  cmd.velocity.setConstant(motion::kYumiJoints, 0.1);
  ASSERT_EQ(rig.arm.write(cmd), ReturnType::kOk);
  auto r = rig.tick();
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->planned_1_6[0], 10 + 1.7188733853924696, 1e-9);  // 0.03 rad
  EXPECT_NE(r->speed_1_6[0], 0.0);
  // No write() for longer than the watchdog: the reply holds the measured position.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  r = rig.tick();
  ASSERT_TRUE(r.has_value());
  expect_reply_position(*r, {10, -20, 30, -40, 50, -60}, 70);
  expect_zero_speed(*r);
  EgmArmStatus st = rig.arm.status();
  EXPECT_TRUE(st.holding);
  EXPECT_EQ(st.watchdog_trips, 1u);
  // The hold is latched; a fresh write() (a small step from the hold) resumes streaming.
  r = rig.tick();
  expect_reply_position(*r, {10, -20, 30, -40, 50, -60}, 70);
  EXPECT_EQ(rig.arm.status().watchdog_trips, 1u);
  ASSERT_EQ(rig.arm.write(cmd), ReturnType::kOk);
  r = rig.tick();
  EXPECT_NEAR(r->planned_1_6[0], 10 + 1.7188733853924696, 1e-9);
  EXPECT_FALSE(rig.arm.status().holding);
}

TEST(EgmArm, HoldSendsTheMeasuredPositionWithZeroSpeed) {
  Rig rig;
  robot::JointCommand cmd;
  cmd.position = measured();
  cmd.position[5] += 0.04;
  cmd.velocity.setConstant(motion::kYumiJoints, 0.2);
  ASSERT_EQ(rig.arm.write(cmd), ReturnType::kOk);
  ASSERT_EQ(rig.arm.hold(), ReturnType::kOk);
  const auto r = rig.tick();
  ASSERT_TRUE(r.has_value());
  expect_reply_position(*r, {10, -20, 30, -40, 50, -60}, 70);
  expect_zero_speed(*r);
}

TEST(EgmArm, RejectsNanOutOfLimitAndLargeStepWithReferenceUnchanged) {
  Rig rig;
  robot::JointCommand good;
  good.position = measured();
  good.position[1] += 0.01;
  good.velocity = robot::JointVector::Zero(motion::kYumiJoints);
  ASSERT_EQ(rig.arm.write(good), ReturnType::kOk);

  robot::JointCommand nan = good;
  nan.position[4] = std::numeric_limits<double>::quiet_NaN();
  robot::JointCommand inf_speed = good;
  inf_speed.velocity[0] = std::numeric_limits<double>::infinity();
  robot::JointCommand beyond = good;
  beyond.position[1] = deg_to_rad(43.5) + 1e-6;  // chain joint 2 upper limit 43.5 deg
  robot::JointCommand jump = good;
  jump.position[6] += 0.051;              // max_step 0.05 rad
  robot::JointCommand six_joints = good;  // not one value per YuMi joint
  six_joints.position = good.position.head(6);
  robot::JointCommand six_speeds = good;
  six_speeds.velocity = good.velocity.head(6);
  for (const auto* bad : {&nan, &inf_speed, &beyond, &jump, &six_joints, &six_speeds}) {
    EXPECT_EQ(rig.arm.write(*bad), ReturnType::kError);
  }
  EXPECT_EQ(rig.arm.status().rejected_commands, 6u);
  const auto r = rig.tick();
  ASSERT_TRUE(r.has_value());
  // Still the good reference: axis 2 = -20 deg + 0.01 rad.
  expect_reply_position(*r, {10, -20 + 0.5729577951308232, 30, -40, 50, -60}, 70);
  // A step just below the limit is accepted.
  robot::JointCommand step = good;
  step.position[6] += 0.049;
  EXPECT_EQ(rig.arm.write(step), ReturnType::kOk);
}

TEST(EgmArm, CountsSeqnoGapsAndDropsReorderedPackets) {
  EgmArm arm(loopback_config());
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  for (std::uint32_t s : {1u, 2u, 5u, 6u, 10u}) {
    ASSERT_TRUE(robot.exchange(test::wire_robot_packet(packet(s))).has_value());
  }
  EXPECT_EQ(arm.status().packets_lost, 5u);  // 3, 4 and 7, 8, 9
  // An older packet is answered but not applied.
  RobotPacket old = packet(8);
  old.axes_1_6[0] = 0.0;
  ASSERT_TRUE(robot.exchange(test::wire_robot_packet(old)).has_value());
  const EgmArmStatus st = arm.status();
  EXPECT_EQ(st.packets_reordered, 1u);
  EXPECT_EQ(st.last_seqno, 10u);
  EXPECT_EQ(st.packets_lost, 5u);
  EXPECT_EQ(st.packets_received, 6u);
  ASSERT_EQ(arm.activate(), ReturnType::kOk);
  robot::JointState js;
  ASSERT_EQ(arm.read(js), ReturnType::kOk);
  EXPECT_NEAR(js.position[0], measured()[0], 1e-15);
  // Wrap-around of the 32-bit counter is not a loss.
  EgmArm wrap(loopback_config());
  ASSERT_EQ(wrap.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot2(wrap.local_port());
  for (std::uint32_t s : {0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u}) {
    ASSERT_TRUE(robot2.exchange(test::wire_robot_packet(packet(s))).has_value());
  }
  EXPECT_EQ(wrap.status().packets_lost, 0u);
  EXPECT_EQ(wrap.status().packets_reordered, 0u);
}

TEST(EgmArm, InvalidDatagramsAreCountedUnansweredAndLeaveTheStateUnchanged) {
  Rig rig;
  robot::JointState before;
  ASSERT_EQ(rig.arm.read(before), ReturnType::kOk);
  std::vector<std::vector<std::uint8_t>> junk;
  const auto valid = test::wire_robot_packet(packet(50));
  junk.emplace_back(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2));
  junk.push_back({0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  junk.push_back({0x0A, 0x7F});  // header field claiming 127 bytes
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(1, 400);
  for (int k = 0; k < 200; ++k) {
    std::vector<std::uint8_t> j(static_cast<std::size_t>(length(rng)));
    for (auto& b : j) b = static_cast<std::uint8_t>(byte(rng));
    junk.push_back(j);
  }
  const std::uint64_t invalid0 = rig.arm.status().packets_invalid;
  // The reply to the rig's packet is counted just after it was sent: wait for that count.
  ASSERT_TRUE(test::wait_until([&] { return rig.arm.status().replies_sent == 1; }));
  const std::uint64_t replies0 = rig.arm.status().replies_sent;
  // In batches of 10, so that the socket's receive buffer never overflows (which would drop
  // datagrams before they are counted).
  for (std::size_t k = 0; k < junk.size(); ++k) {
    rig.robot->send(junk[k]);
    if (k % 10 == 9 || k + 1 == junk.size()) {
      ASSERT_TRUE(test::wait_until([&] {
        return rig.arm.status().packets_invalid == invalid0 + k + 1;
      })) << "after datagram "
          << k;
    }
  }
  EXPECT_FALSE(rig.robot->receive(20).has_value());  // nothing answered
  EXPECT_EQ(rig.arm.status().replies_sent, replies0);
  robot::JointState after;
  ASSERT_EQ(rig.arm.read(after), ReturnType::kOk);
  EXPECT_EQ(after.position, before.position);
  EXPECT_EQ(after.velocity, before.velocity);
  EXPECT_EQ(after.stamp, before.stamp);
  EXPECT_EQ(rig.arm.status().packets_lost, 0u);
}

TEST(EgmArm, StatusExposesRobotState) {
  EgmArm arm(loopback_config());
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  RobotPacket p = packet(3);
  p.motor_state = 2;
  p.mci_state = 2;
  p.utilization = 87.25;
  ASSERT_TRUE(robot.exchange(test::wire_robot_packet(p)).has_value());
  const EgmArmStatus st = arm.status();
  EXPECT_EQ(st.motor_state, EgmMotorState::kOff);
  EXPECT_EQ(st.mci_state, EgmMciState::kStopped);
  EXPECT_DOUBLE_EQ(st.utilization_rate, 87.25);
  EXPECT_EQ(st.robot_time_ms, 12u);
  EXPECT_TRUE(st.has_feedback);
}

TEST(EgmArm, StaleFeedbackMakesReadFail) {
  EgmArmConfig c = loopback_config();
  c.feedback_timeout = 0.2;
  c.activation_timeout = 1.0;
  EgmArm arm(c);
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  ASSERT_TRUE(robot.exchange(test::wire_robot_packet(packet(1))).has_value());
  ASSERT_EQ(arm.activate(), ReturnType::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  robot::JointState js;
  EXPECT_EQ(arm.read(js), ReturnType::kError);
}

}  // namespace
}  // namespace wrench_balancing::yumi
