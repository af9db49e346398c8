#include <wrench_balancing/yumi/optoforce_sensor.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "loopback/fake_optoforce.hpp"
#include "yumi/test_util.hpp"

namespace wrench_balancing::yumi {
namespace {

using robot::ReturnType;
using robot::SampleStatus;

OptoForceConfig loopback_config(const loopback::FakeOptoForce& daq) {
  OptoForceConfig c;
  c.sensor_address = "127.0.0.1";
  c.sensor_port = daq.port();
  c.bind_address = "127.0.0.1";
  c.start_resend_interval = 10.0;  // no resends unless a test wants them
  c.activation_timeout = 2.0;
  return c;
}

TEST(OptoForceSensor, CommandsAreBigEndianEightBytes) {
  using A = std::array<std::uint8_t, 8>;
  EXPECT_EQ(encode_optoforce_command(OptoForceCommand::kStartStreaming, 0),
            (A{0x12, 0x34, 0x00, 0x02, 0, 0, 0, 0}));
  EXPECT_EQ(encode_optoforce_command(OptoForceCommand::kRate, 4),
            (A{0x12, 0x34, 0x00, 0x82, 0, 0, 0, 4}));
  EXPECT_EQ(encode_optoforce_command(OptoForceCommand::kBias, 0xFF),
            (A{0x12, 0x34, 0x00, 0x42, 0, 0, 0, 0xFF}));
  EXPECT_EQ(encode_optoforce_command(OptoForceCommand::kFilter, 0x01020304),
            (A{0x12, 0x34, 0x00, 0x81, 1, 2, 3, 4}));
}

TEST(OptoForceSensor, DecodesBigEndianRecordByHand) {
  // Written out byte by byte: sequence 0x01020304, counter 0x0A0B0C0D, status 0,
  // Fx 123456 = 0x0001E240, Fy -5000 = 0xFFFFEC78, Fz INT32_MIN = 0x80000000,
  // Tx 100000 = 0x000186A0, Ty -1 = 0xFFFFFFFF, Tz 2147483647 = 0x7FFFFFFF.
  const std::uint8_t bytes[36] = {0x01, 0x02, 0x03, 0x04, 0x0A, 0x0B, 0x0C, 0x0D, 0,
                                  0,    0,    0,    0x00, 0x01, 0xE2, 0x40, 0xFF, 0xFF,
                                  0xEC, 0x78, 0x80, 0,    0,    0,    0x00, 0x01, 0x86,
                                  0xA0, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF};
  const OptoForceRecord r = decode_optoforce_record(bytes);
  EXPECT_EQ(r.sequence, 0x01020304u);
  EXPECT_EQ(r.sample_counter, 0x0A0B0C0Du);
  EXPECT_EQ(r.status, 0u);
  EXPECT_EQ(r.counts,
            (std::array<std::int32_t, 6>{123456, -5000, INT32_MIN, 100000, -1, INT32_MAX}));
}

TEST(OptoForceSensor, DatagramsOfWholeRecordsOnlyAreAccepted) {
  EXPECT_EQ(optoforce_record_count(0), 0u);  // empty
  EXPECT_EQ(optoforce_record_count(1), 0u);
  EXPECT_EQ(optoforce_record_count(35), 0u);
  EXPECT_EQ(optoforce_record_count(36), 1u);
  EXPECT_EQ(optoforce_record_count(37), 0u);
  EXPECT_EQ(optoforce_record_count(54), 0u);  // one and a half
  EXPECT_EQ(optoforce_record_count(108), 3u);
}

TEST(OptoForceSensor, StreamsScaledWrenchAfterStart) {
  loopback::FakeOptoForce daq;
  // Fx 123456 counts = 12.3456 N, Fy -5000 = -0.5 N, Fz 98100 = 9.81 N at 10000 counts/N;
  // Tx 100000 = 1 N m, Ty -25000 = -0.25 N m, Tz 1 = 1e-5 N m at 100000 counts/N m.
  daq.stream(std::chrono::microseconds(0), {123456, -5000, 98100, 100000, -25000, 1});
  OptoForceConfig c = loopback_config(daq);
  c.filter = 4;
  c.rate_ms = 1;
  c.bias_on_activate = true;
  OptoForceSensor sensor(c);
  robot::WrenchSample s;
  EXPECT_EQ(sensor.read(s), ReturnType::kError);  // before activate
  ASSERT_EQ(sensor.configure(), ReturnType::kOk);
  EXPECT_EQ(sensor.read(s), ReturnType::kError);
  ASSERT_EQ(sensor.activate(), ReturnType::kOk) << sensor.last_error();
  // Settings first, then start (data 0 = endless), each with header 0x1234.
  const auto cmds = daq.commands();
  ASSERT_GE(cmds.size(), 4u);
  EXPECT_EQ(cmds[0].command, 0x0081);
  EXPECT_EQ(cmds[0].data, 4u);
  EXPECT_EQ(cmds[1].command, 0x0082);
  EXPECT_EQ(cmds[1].data, 1u);
  EXPECT_EQ(cmds[2].command, 0x0042);
  EXPECT_EQ(cmds[2].data, 0xFFu);
  EXPECT_EQ(cmds[3].command, 0x0002);
  EXPECT_EQ(cmds[3].data, 0u);
  for (const auto& cmd : cmds) EXPECT_EQ(cmd.header, 0x1234);

  ASSERT_EQ(sensor.read(s), ReturnType::kOk);
  EXPECT_EQ(s.status, SampleStatus::kOk);
  EXPECT_EQ(s.sequence, 1u);
  EXPECT_NEAR(s.F_S.force().x(), 12.3456, 1e-12);
  EXPECT_NEAR(s.F_S.force().y(), -0.5, 1e-12);
  EXPECT_NEAR(s.F_S.force().z(), 9.81, 1e-12);
  EXPECT_NEAR(s.F_S.torque().x(), 1.0, 1e-12);
  EXPECT_NEAR(s.F_S.torque().y(), -0.25, 1e-12);
  EXPECT_NEAR(s.F_S.torque().z(), 1e-5, 1e-15);
  // Nothing new since: the same record, its stamp and sequence say it is not new...
  robot::WrenchSample again;
  ASSERT_EQ(sensor.read(again), ReturnType::kOk);
  EXPECT_EQ(again.status, SampleStatus::kOk);
  EXPECT_EQ(again.sequence, 1u);
  EXPECT_EQ(again.stamp, s.stamp);
  EXPECT_EQ(again.F_S.force(), s.F_S.force());
  // ... and once nothing has come for missing_after, kMissing, with the previous values.
  std::this_thread::sleep_for(std::chrono::duration<double>(1.5 * c.missing_after));
  ASSERT_EQ(sensor.read(again), ReturnType::kOk);
  EXPECT_EQ(again.status, SampleStatus::kMissing);
  EXPECT_EQ(again.sequence, 1u);
  EXPECT_EQ(again.stamp, s.stamp);
  EXPECT_EQ(again.F_S.force(), s.F_S.force());

  ASSERT_EQ(sensor.deactivate(), ReturnType::kOk);
  ASSERT_TRUE(test::wait_until([&] { return daq.count(0x0000) == 1; }));
  EXPECT_EQ(sensor.read(s), ReturnType::kError);
}

TEST(OptoForceSensor, CustomScalesApply) {
  loopback::FakeOptoForce daq;
  daq.stream(std::chrono::microseconds(0), {1000, 0, 0, 0, 0, -3000});
  OptoForceConfig c = loopback_config(daq);
  c.counts_per_newton = 1000000.0 / 1000.0;  // 1000 counts/N
  c.counts_per_newton_metre = 2000.0;
  OptoForceSensor sensor(c);
  ASSERT_EQ(sensor.configure(), ReturnType::kOk);
  ASSERT_EQ(sensor.activate(), ReturnType::kOk);
  robot::WrenchSample s;
  ASSERT_EQ(sensor.read(s), ReturnType::kOk);
  EXPECT_DOUBLE_EQ(s.F_S.force().x(), 1.0);
  EXPECT_DOUBLE_EQ(s.F_S.torque().z(), -1.5);
}

TEST(OptoForceSensor, ResendsStartUntilDataFlows) {
  loopback::FakeOptoForce daq(/*ignore_starts=*/2);
  OptoForceConfig c = loopback_config(daq);
  c.start_resend_interval = 0.01;
  OptoForceSensor sensor(c);
  ASSERT_EQ(sensor.configure(), ReturnType::kOk);
  ASSERT_EQ(sensor.activate(), ReturnType::kOk) << sensor.last_error();
  EXPECT_GE(daq.count(0x0002), 3u);
  EXPECT_GE(sensor.status().start_commands_sent, 3u);
}

TEST(OptoForceSensor, ActivationFailsClearlyWithoutData) {
  loopback::FakeOptoForce daq(/*ignore_starts=*/1000000);
  OptoForceConfig c = loopback_config(daq);
  c.activation_timeout = 0.05;
  c.start_resend_interval = 0.01;
  OptoForceSensor sensor(c);
  ASSERT_EQ(sensor.configure(), ReturnType::kOk);
  EXPECT_EQ(sensor.activate(), ReturnType::kError);
  EXPECT_NE(sensor.last_error().find("no record from 127.0.0.1:" + std::to_string(daq.port())),
            std::string::npos)
      << sensor.last_error();
  EXPECT_EQ(sensor.lifecycle_state(), robot::LifecycleState::kInactive);
}

class OptoForceStream : public ::testing::Test {
 protected:
  void SetUp() override {
    daq_.set_hello_sequence(10);
    sensor_ = std::make_unique<OptoForceSensor>(loopback_config(daq_));
    ASSERT_EQ(sensor_->configure(), ReturnType::kOk);
    ASSERT_EQ(sensor_->activate(), ReturnType::kOk);
    robot::WrenchSample s;
    ASSERT_EQ(sensor_->read(s), ReturnType::kOk);
    ASSERT_EQ(s.sequence, 10u);
  }
  void send_and_wait(std::uint32_t seq, std::uint32_t status, std::int32_t fx) {
    const std::uint64_t seen = handled();
    daq_.send(loopback::optoforce_record(seq, 0, status, {fx, 0, 0, 0, 0, 0}));
    ASSERT_TRUE(test::wait_until([&] { return handled() > seen; }));
  }
  std::uint64_t handled() const {
    const OptoForceStatus st = sensor_->status();
    return st.records_received + st.records_out_of_order + st.packets_invalid;
  }
  loopback::FakeOptoForce daq_;
  std::unique_ptr<OptoForceSensor> sensor_;
};

TEST_F(OptoForceStream, NonZeroStatusWordIsAFault) {
  send_and_wait(11, 0x00000100, 20000);
  robot::WrenchSample s;
  ASSERT_EQ(sensor_->read(s), ReturnType::kOk);
  EXPECT_EQ(s.status, SampleStatus::kFault);
  EXPECT_EQ(s.sequence, 11u);
  EXPECT_EQ(sensor_->status().fault_records, 1u);
  EXPECT_EQ(sensor_->status().last_status_word, 0x100u);
  send_and_wait(12, 0, 20000);
  ASSERT_EQ(sensor_->read(s), ReturnType::kOk);
  EXPECT_EQ(s.status, SampleStatus::kOk);
  EXPECT_DOUBLE_EQ(s.F_S.force().x(), 2.0);
}

TEST_F(OptoForceStream, GapsCountedAndOutOfOrderDropped) {
  send_and_wait(11, 0, 10000);
  send_and_wait(14, 0, 40000);  // 12 and 13 lost
  send_and_wait(13, 0, 30000);  // late: dropped
  send_and_wait(14, 0, 99999);  // repeated: dropped
  robot::WrenchSample s;
  ASSERT_EQ(sensor_->read(s), ReturnType::kOk);
  EXPECT_EQ(s.sequence, 14u);
  EXPECT_DOUBLE_EQ(s.F_S.force().x(), 4.0);
  const OptoForceStatus st = sensor_->status();
  EXPECT_EQ(st.records_lost, 2u);
  EXPECT_EQ(st.records_out_of_order, 2u);
  EXPECT_EQ(st.records_received, 3u);  // 10, 11, 14
}

TEST_F(OptoForceStream, WrongSizeDatagramsAreInvalid) {
  auto record = loopback::optoforce_record(11, 0, 0, {1, 2, 3, 4, 5, 6});
  record.pop_back();
  const std::uint64_t seen = handled();
  daq_.send(record);
  daq_.send({1, 2, 3});
  ASSERT_TRUE(test::wait_until([&] { return handled() == seen + 2; }));
  EXPECT_EQ(sensor_->status().packets_invalid, 2u);
  // Invalid datagrams are no records: after missing_after without one, the sample is missing.
  std::this_thread::sleep_for(std::chrono::duration<double>(1.5 * OptoForceConfig().missing_after));
  robot::WrenchSample s;
  ASSERT_EQ(sensor_->read(s), ReturnType::kOk);
  EXPECT_EQ(s.status, SampleStatus::kMissing);
  EXPECT_EQ(s.sequence, 10u);
}

TEST(OptoForceSensor, RejectsBadConfiguration) {
  OptoForceConfig c;
  c.filter = 7;
  try {
    OptoForceSensor s(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("filter = 7"), std::string::npos) << e.what();
  }
  c = OptoForceConfig{};
  c.counts_per_newton = 0.0;
  EXPECT_THROW(OptoForceSensor{c}, std::invalid_argument);
  c = OptoForceConfig{};
  c.missing_after = 0.0;
  try {
    OptoForceSensor s(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing_after = 0"), std::string::npos) << e.what();
  }
  c = OptoForceConfig{};
  c.sensor_address = "sensor.local";
  EXPECT_THROW(OptoForceSensor{c}, std::invalid_argument);
}

}  // namespace
}  // namespace wrench_balancing::yumi
