#include <wrench_balancing/yumi/egm_codec.hpp>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "yumi/fake_egm_robot.hpp"

namespace wrench_balancing::yumi {
namespace {

using test::RobotPacket;

// ABB axes 1..6 = 10, -20, 30, -40, 50, -60 deg and axis 7 = 70 deg, in chain order (1, 2, 7, 3,
// 4, 5, 6) and radians, computed by hand: d * pi / 180.
const std::array<double, 7> kChainRadians = {
    0.17453292519943295, -0.3490658503988659, 1.2217304763960306, 0.5235987755982988,
    -0.6981317007977318, 0.8726646259971648,  -1.0471975511965976};

RobotPacket reference_packet() {
  RobotPacket p;
  p.seqno = 17;
  p.tm = 12345;
  p.axes_1_6 = {10, -20, 30, -40, 50, -60};
  p.axis_7 = 70;
  return p;
}

void expect_reference_joints(const EgmRobotMessage& m) {
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(m.q[i], kChainRadians[static_cast<std::size_t>(i)], 1e-15) << "chain joint " << i;
  }
}

TEST(EgmCodec, MapsAbbAxesToChainOrderInRadians) {
  AbbAxes abb;
  abb.axes_1_6 = {10, -20, 30, -40, 50, -60};
  abb.axis_7 = 70;
  const robot::JointVector q = abb_degrees_to_chain_radians(abb);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(q[i], kChainRadians[static_cast<std::size_t>(i)], 1e-15);
  const AbbAxes back = chain_radians_to_abb_degrees(q);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(back.axes_1_6[k], abb.axes_1_6[k], 1e-12);
  EXPECT_NEAR(back.axis_7, 70.0, 1e-12);
}

TEST(EgmCodec, DecodesHandBuiltUnpackedDoubles) {
  EgmCodec codec;
  const auto bytes = test::wire_robot_packet(reference_packet());
  EgmRobotMessage m;
  ASSERT_EQ(codec.decode_robot(bytes.data(), bytes.size(), m), EgmDecodeStatus::kOk);
  EXPECT_EQ(m.seqno, 17u);
  EXPECT_EQ(m.time_ms, 12345u);
  expect_reference_joints(m);
  EXPECT_TRUE(m.has_feedback_time);
  EXPECT_NEAR(m.feedback_time, 12.345, 1e-12);
  EXPECT_EQ(m.motor_state, EgmMotorState::kOn);
  EXPECT_EQ(m.mci_state, EgmMciState::kRunning);
  EXPECT_TRUE(m.has_utilization_rate);
  EXPECT_DOUBLE_EQ(m.utilization_rate, 42.5);
}

TEST(EgmCodec, DecodesHandBuiltPackedDoubles) {
  EgmCodec codec;
  RobotPacket p = reference_packet();
  p.packed = true;
  const auto bytes = test::wire_robot_packet(p);
  EgmRobotMessage m;
  ASSERT_EQ(codec.decode_robot(bytes.data(), bytes.size(), m), EgmDecodeStatus::kOk);
  expect_reference_joints(m);
}

TEST(EgmCodec, SkipsUnknownFieldsAndMeasuredForce) {
  EgmCodec codec;
  RobotPacket p = reference_packet();
  p.with_unknown_fields = true;
  const auto bytes = test::wire_robot_packet(p);
  EgmRobotMessage m;
  ASSERT_EQ(codec.decode_robot(bytes.data(), bytes.size(), m), EgmDecodeStatus::kOk);
  expect_reference_joints(m);
  EXPECT_EQ(m.seqno, 17u);
  EXPECT_DOUBLE_EQ(m.utilization_rate, 42.5);  // field 10 comes after the unknown ones
}

TEST(EgmCodec, DecodesProtobufSerialisedPacketIdentically) {
  EgmCodec codec;
  const auto bytes = test::protobuf_robot_packet(reference_packet());
  EgmRobotMessage m;
  ASSERT_EQ(codec.decode_robot(bytes.data(), bytes.size(), m), EgmDecodeStatus::kOk);
  expect_reference_joints(m);
  EXPECT_EQ(m.seqno, 17u);
}

TEST(EgmCodec, MissingPiecesAreReportedAndLeaveTheOutputUntouched) {
  EgmCodec codec;
  EgmRobotMessage m;
  m.seqno = 999;
  // Header only: no feedback.
  test::Wire header, robot;
  header.varint_field(1, 5);
  robot.message_field(1, header);
  EXPECT_EQ(codec.decode_robot(robot.bytes.data(), robot.bytes.size(), m),
            EgmDecodeStatus::kMissingFeedback);
  // Feedback but no header.
  auto bytes = test::wire_robot_packet(reference_packet());
  test::Wire no_header;
  {
    test::Wire joints, external, feedback;
    joints.unpacked_doubles(1, {1, 2, 3, 4, 5, 6});
    external.unpacked_doubles(1, {7});
    feedback.message_field(1, joints).message_field(3, external);
    no_header.message_field(2, feedback);
  }
  EXPECT_EQ(codec.decode_robot(no_header.bytes.data(), no_header.bytes.size(), m),
            EgmDecodeStatus::kMissingHeader);
  // Five joints instead of six.
  {
    test::Wire h, joints, external, feedback, r;
    h.varint_field(1, 5);
    joints.unpacked_doubles(1, {1, 2, 3, 4, 5});
    external.unpacked_doubles(1, {7});
    feedback.message_field(1, joints).message_field(3, external);
    r.message_field(1, h).message_field(2, feedback);
    EXPECT_EQ(codec.decode_robot(r.bytes.data(), r.bytes.size(), m),
              EgmDecodeStatus::kMissingFeedback);
  }
  // A NaN joint.
  {
    RobotPacket p = reference_packet();
    p.axes_1_6[3] = std::numeric_limits<double>::quiet_NaN();
    const auto nan_bytes = test::wire_robot_packet(p);
    EXPECT_EQ(codec.decode_robot(nan_bytes.data(), nan_bytes.size(), m),
              EgmDecodeStatus::kNotFinite);
  }
  // Truncated: with feedBack as the last field, every proper prefix either lacks it or cuts it,
  // so every one must fail and the output is never written.
  {
    test::Wire h, joints, external, feedback, motor, r;
    h.varint_field(1, 5).varint_field(2, 20);
    motor.varint_field(1, 1);
    joints.unpacked_doubles(1, {1, 2, 3, 4, 5, 6});
    external.unpacked_doubles(1, {7});
    feedback.message_field(1, joints).message_field(3, external);
    r.message_field(1, h).message_field(4, motor).message_field(2, feedback);
    bytes = r.bytes;
    ASSERT_EQ(codec.decode_robot(bytes.data(), bytes.size(), m), EgmDecodeStatus::kOk);
    m.seqno = 999;
  }
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const EgmDecodeStatus s = codec.decode_robot(bytes.data(), n, m);
    EXPECT_NE(s, EgmDecodeStatus::kOk) << "prefix of " << n << " bytes";
  }
  EXPECT_EQ(m.seqno, 999u);
}

TEST(EgmCodec, SeededRandomBytesNeverDecodeAndNeverCrash) {
  EgmCodec codec;
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 600);
  EgmRobotMessage m;
  m.seqno = 4242;
  int ok = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    std::vector<std::uint8_t> junk(length(rng));
    for (auto& b : junk) b = static_cast<std::uint8_t>(byte(rng));
    if (codec.decode_robot(junk.data(), junk.size(), m) == EgmDecodeStatus::kOk) ++ok;
  }
  EXPECT_EQ(ok, 0);
  EXPECT_EQ(m.seqno, 4242u);
}

TEST(EgmCodec, EncodesSensorWithFactsFieldNumbersAndAxisMapping) {
  EgmCodec codec;
  EgmSensorMessage s;
  s.q.resize(motion::kYumiJoints);
  s.qd.resize(motion::kYumiJoints);
  s.seqno = 7;
  s.time_ms = 99;
  s.q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7;     // chain order [rad]
  s.qd << -0.1, 0.0, 0.05, 0.0, 0.0, 0.0, 1.0;  // [rad/s]
  std::vector<std::uint8_t> buffer(kEgmSensorMaxBytes);
  const std::size_t n = codec.encode_sensor(s, buffer.data(), buffer.size());
  ASSERT_GT(n, 0u);
  buffer.resize(n);
  const test::SensorReply r = test::parse_sensor_reply(buffer);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.seqno, 7u);
  EXPECT_EQ(r.tm, 99u);
  EXPECT_EQ(r.mtype, 3u);  // MSGTYPE_CORRECTION
  // Axes 1-6 are chain joints 0, 1, 3, 4, 5, 6; axis 7 is chain joint 2. x * 180 / pi by hand.
  const std::vector<double> planned = {5.729577951308232, 11.459155902616464, 22.918311805232928,
                                       28.64788975654116, 34.37746770784939,  40.10704565915762};
  ASSERT_EQ(r.planned_1_6.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(r.planned_1_6[k], planned[k], 1e-12);
  ASSERT_EQ(r.planned_7.size(), 1u);
  EXPECT_NEAR(r.planned_7[0], 17.188733853924695, 1e-12);
  ASSERT_EQ(r.speed_1_6.size(), 6u);
  EXPECT_NEAR(r.speed_1_6[0], -5.729577951308232, 1e-12);
  EXPECT_NEAR(r.speed_1_6[5], 57.29577951308232, 1e-12);
  ASSERT_EQ(r.speed_7.size(), 1u);
  EXPECT_NEAR(r.speed_7[0], 2.864788975654116, 1e-12);
  // Too small a buffer is refused, not overrun.
  EXPECT_EQ(codec.encode_sensor(s, buffer.data(), 10), 0u);
}

// The schema itself (src/yumi/egm.proto) against hand-built wire bytes from the facts' table.
TEST(EgmSchema, SpeedRefCartesiansAreAnEgmCartesianSpeedOfSixDoubles) {
  test::Wire speed, cartesians, sensor;
  cartesians.unpacked_doubles(1, {1.0, -2.0, 3.0, 0.5, -0.5, 0.25});  // [mm/s], [deg/s]
  speed.message_field(2, cartesians);
  sensor.message_field(3, speed);
  abb::egm::EgmSensor m;
  ASSERT_TRUE(m.ParseFromArray(sensor.bytes.data(), static_cast<int>(sensor.bytes.size())));
  ASSERT_TRUE(m.speedref().has_cartesians());
  ASSERT_EQ(m.speedref().cartesians().value_size(), 6);
  EXPECT_EQ(m.speedref().cartesians().value(1), -2.0);
  EXPECT_EQ(m.speedref().cartesians().value(5), 0.25);
  // What protobuf writes for it is the same field path: speedRef (3) . cartesians (2) . value (1).
  std::string out;
  ASSERT_TRUE(m.SerializeToString(&out));
  std::multimap<std::uint32_t, test::WireField> top;
  ASSERT_TRUE(test::parse_wire(std::vector<std::uint8_t>(out.begin(), out.end()), top));
  const auto values = test::wire_doubles(test::wire_sub(test::wire_sub(top, 3), 2), 1);
  EXPECT_EQ(values, (std::vector<double>{1.0, -2.0, 3.0, 0.5, -0.5, 0.25}));
}

TEST(EgmSchema, RobotCarriesTestSignalsAndMeasuredForceInEitherLayout) {
  // Facts layout: measuredForce.force (1) repeated double.
  test::Wire signals, force, robot;
  signals.unpacked_doubles(1, {1.0, 2.0, 3.0});
  force.unpacked_doubles(1, {0.5, -0.5, 9.81, 0.0, 0.0, 0.1});
  robot.message_field(7, signals).message_field(9, force);
  abb::egm::EgmRobot m;
  ASSERT_TRUE(m.ParseFromArray(robot.bytes.data(), static_cast<int>(robot.bytes.size())));
  ASSERT_EQ(m.testsignals().signals_size(), 3);
  EXPECT_EQ(m.testsignals().signals(2), 3.0);
  ASSERT_EQ(m.measuredforce().force_size(), 6);
  EXPECT_EQ(m.measuredforce().force(2), 9.81);
  // The other layout (a bool at 1, the forces packed at 2) still parses, the whole packet too:
  // its fields are kept as unknown, and the codec decodes the joints as before.
  const auto bytes = test::wire_robot_packet([] {
    RobotPacket p = reference_packet();
    p.with_unknown_fields = true;
    return p;
  }());
  abb::egm::EgmRobot other;
  ASSERT_TRUE(other.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_TRUE(other.has_measuredforce());
  EXPECT_EQ(other.measuredforce().force_size(), 0);
  EXPECT_EQ(other.testsignals().signals_size(), 3);
  EXPECT_EQ(other.utilizationrate(), 42.5);
}

}  // namespace
}  // namespace wrench_balancing::yumi
