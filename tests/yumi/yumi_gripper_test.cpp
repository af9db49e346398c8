#include <wrench_balancing/yumi/yumi_gripper.hpp>

#include <gtest/gtest.h>

#include <limits>

#include "loopback/fake_rws_server.hpp"
#include "yumi/test_util.hpp"

namespace wrench_balancing::yumi {
namespace {

using robot::GripperMode;
using robot::ReturnType;

// The RAPID side as the contract in docs/yumi.md describes it: a rising edge of a command
// signal makes the task apply the force and set the done signal.
void emulate_rapid(loopback::FakeRws& fake) {
  fake.set_signal("WB_GRIP_DONE_R", "0");
  fake.set_signal("hand_ActualPosition_R", "12.5");
  fake.on_signal_set([&fake](const std::string& name, const std::string& value) {
    if ((name == "WB_GRIP_R" || name == "WB_SLIDE_R") && value == "1") {
      fake.set_signal("WB_GRIP_DONE_R", "1");
    }
  });
}

YumiGripperConfig config_for(const loopback::FakeRws& fake) {
  YumiGripperConfig c;
  c.rws.host = "127.0.0.1";
  c.rws.port = static_cast<std::uint16_t>(fake.port());
  c.poll_interval = 0.002;
  return c;
}

bool wait_idle(YumiGripper& g) {
  return test::wait_until(
      [&] {
        robot::GripperState s;
        return g.read(s) == ReturnType::kOk && !s.busy;
      },
      5.0);
}

TEST(YumiGripper, LifecycleMisuseAndBadForcesReturnError) {
  loopback::FakeRws fake;
  YumiGripper g(config_for(fake));
  robot::GripperState s;
  EXPECT_EQ(g.read(s), ReturnType::kError);
  EXPECT_EQ(g.request_grip(10.0), ReturnType::kError);
  EXPECT_EQ(g.activate(), ReturnType::kError);
  EXPECT_EQ(g.last_error(), "right gripper: activate() before configure()");
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  EXPECT_EQ(g.read(s), ReturnType::kError);
  EXPECT_EQ(g.request_slide(5.0), ReturnType::kError);  // inactive
  ASSERT_EQ(g.activate(), ReturnType::kOk) << g.last_error();
  EXPECT_EQ(g.request_grip(std::numeric_limits<double>::quiet_NaN()), ReturnType::kError);
  EXPECT_EQ(g.request_grip(20.5), ReturnType::kError);  // above max_force 20 N
  EXPECT_EQ(g.request_slide(-1.0), ReturnType::kError);
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kUnknown);
  EXPECT_FALSE(s.busy);
  EXPECT_EQ(g.status().requests_accepted, 0u);
}

TEST(YumiGripper, GripCompletesAsynchronouslyOverRws) {
  loopback::FakeRws fake;
  emulate_rapid(fake);
  YumiGripper g(config_for(fake));
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  ASSERT_EQ(g.activate(), ReturnType::kOk) << g.last_error();
  fake.clear_log();
  fake.set_delay(std::chrono::milliseconds(20));  // every RWS call takes a while

  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(g.request_grip(15.0), ReturnType::kOk);
  const auto returned_after = std::chrono::steady_clock::now() - t0;
  EXPECT_LT(returned_after, std::chrono::milliseconds(20));  // did not wait for any RWS call
  robot::GripperState s;
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_TRUE(s.busy);
  EXPECT_EQ(s.mode, GripperMode::kMoving);

  ASSERT_TRUE(wait_idle(g));
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kHolding) << g.last_error();
  EXPECT_DOUBLE_EQ(s.force, 15.0);
  EXPECT_DOUBLE_EQ(s.width, 0.0125);  // 12.5 mm
  EXPECT_EQ(fake.symbol("T_ROB_R/WB_Gripper/wb_grip_force"), "15.000");
  const auto log = fake.log();
  ASSERT_GE(log.size(), 7u);
  EXPECT_EQ(log[0],
            "POST /rw/rapid/symbol/data/RAPID/T_ROB_R/WB_Gripper/wb_grip_force"
            "?action=set value=15.000");
  EXPECT_EQ(log[1], "POST /rw/iosystem/signals/WB_GRIP_DONE_R?action=set lvalue=0");
  EXPECT_EQ(log[2], "POST /rw/iosystem/signals/WB_GRIP_R?action=set lvalue=0");
  EXPECT_EQ(log[4], "POST /rw/iosystem/signals/WB_GRIP_R?action=set lvalue=1");
  EXPECT_EQ(log[6], "GET /rw/iosystem/signals/WB_GRIP_DONE_R");
  EXPECT_EQ(log.back(), "GET /rw/iosystem/signals/hand_ActualPosition_R");

  ASSERT_EQ(g.request_slide(4.0), ReturnType::kOk);
  ASSERT_TRUE(wait_idle(g));
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kSliding);
  EXPECT_DOUBLE_EQ(s.force, 4.0);
  EXPECT_EQ(g.status().requests_completed, 2u);
  EXPECT_EQ(g.last_error(), "");
}

TEST(YumiGripper, FailingRwsCallPutsTheGripperInFaultWithAMessage) {
  loopback::FakeRws fake;
  emulate_rapid(fake);
  fake.fail("POST", "/rw/iosystem/signals/WB_SLIDE_R", 403);
  YumiGripper g(config_for(fake));
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  ASSERT_EQ(g.activate(), ReturnType::kOk);
  ASSERT_EQ(g.request_slide(5.0), ReturnType::kOk);
  ASSERT_TRUE(wait_idle(g));
  robot::GripperState s;
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kFault);
  EXPECT_EQ(g.last_error(),
            "right gripper: pulse WB_SLIDE_R: writing 0 failed after 3 attempts: RWS POST "
            "/rw/iosystem/signals/WB_SLIDE_R?action=set: HTTP 403 injected failure");
  EXPECT_EQ(g.status().requests_failed, 1u);
  // A later request that succeeds clears the fault.
  fake.clear_failures();
  ASSERT_EQ(g.request_grip(12.0), ReturnType::kOk);
  ASSERT_TRUE(wait_idle(g));
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kHolding);
  EXPECT_EQ(g.last_error(), "");
}

TEST(YumiGripper, MissingDoneSignalTimesOutIntoFault) {
  loopback::FakeRws fake;
  fake.set_signal("WB_GRIP_DONE_R", "0");
  fake.set_signal("hand_ActualPosition_R", "20");
  YumiGripperConfig c = config_for(fake);
  c.completion_timeout = 0.05;
  YumiGripper g(c);
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  ASSERT_EQ(g.activate(), ReturnType::kOk);
  ASSERT_EQ(g.request_grip(10.0), ReturnType::kOk);
  ASSERT_TRUE(wait_idle(g));
  robot::GripperState s;
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kFault);
  EXPECT_EQ(g.last_error(),
            "right gripper: timed out after 0.050 s waiting for WB_GRIP_DONE_R = 1 (reads 0)");
}

TEST(YumiGripper, UnreachableControllerFailsActivation) {
  YumiGripperConfig c;
  c.rws.host = "127.0.0.1";
  c.rws.port = 1;  // privileged port nobody listens on
  YumiGripper g(c);
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  EXPECT_EQ(g.activate(), ReturnType::kError);
  EXPECT_EQ(g.last_error(),
            "right gripper: RWS GET /rw/panel/opmode: connection refused to 127.0.0.1:1");
}

TEST(YumiGripper, NewerRequestReplacesOneNotYetStarted) {
  loopback::FakeRws fake;
  emulate_rapid(fake);
  YumiGripper g(config_for(fake));
  ASSERT_EQ(g.configure(), ReturnType::kOk);
  ASSERT_EQ(g.activate(), ReturnType::kOk);
  fake.clear_log();
  fake.set_delay(std::chrono::milliseconds(5));
  ASSERT_EQ(g.request_grip(10.0), ReturnType::kOk);
  ASSERT_TRUE(test::wait_until([&] { return !fake.log().empty(); }));  // the worker is busy
  ASSERT_EQ(g.request_slide(3.0), ReturnType::kOk);
  ASSERT_EQ(g.request_grip(18.0), ReturnType::kOk);
  ASSERT_TRUE(wait_idle(g));
  robot::GripperState s;
  ASSERT_EQ(g.read(s), ReturnType::kOk);
  EXPECT_EQ(s.mode, GripperMode::kHolding);
  EXPECT_DOUBLE_EQ(s.force, 18.0);
  const YumiGripperStatus st = g.status();
  EXPECT_EQ(st.requests_accepted, 3u);
  EXPECT_EQ(st.requests_replaced, 1u);
  EXPECT_EQ(st.requests_completed, 2u);
}

TEST(YumiGripper, RejectsBadConfiguration) {
  YumiGripperConfig c;
  c.grip_signal = "";
  try {
    YumiGripper g(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grip_signal"), std::string::npos) << e.what();
  }
  c = YumiGripperConfig{};
  c.max_force = -1.0;
  EXPECT_THROW(YumiGripper{c}, std::invalid_argument);
}

}  // namespace
}  // namespace wrench_balancing::yumi
