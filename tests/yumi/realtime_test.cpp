// The real-time calls (read/write/hold, gripper requests, status) must not allocate: this file
// replaces the global operator new with one that counts the allocations of the calling thread
// while counting is switched on.
// These replacements pair malloc with free on purpose; once inlined (-O1 and up) GCC cannot
// see that operator new and operator delete here are the same pair and warns.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include <wrench_balancing/yumi/egm_arm.hpp>
#include <wrench_balancing/yumi/optoforce_sensor.hpp>
#include <wrench_balancing/yumi/yumi_gripper.hpp>

#include "loopback/fake_optoforce.hpp"
#include "loopback/fake_rws_server.hpp"
#include "yumi/fake_egm_robot.hpp"
#include "yumi/test_util.hpp"

namespace {
thread_local bool t_counting = false;
thread_local std::size_t t_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace wrench_balancing::yumi {
namespace {

using robot::ReturnType;

TEST(RealTime, ReadWriteHoldAndRequestsDoNotAllocate) {
  // The counter itself works.
  // (through a volatile pointer: an optimiser may otherwise elide a new/delete pair)
  t_counting = true;
  int* volatile probe = new int(3);
  t_counting = false;
  delete probe;
  ASSERT_EQ(t_allocations, 1u);
  t_allocations = 0;

  EgmArmConfig ac;
  ac.bind_address = "127.0.0.1";
  ac.port = 0;
  ac.feedback_timeout = 5.0;
  ac.watchdog_timeout = 5.0;
  EgmArm arm(ac);
  ASSERT_EQ(arm.configure(), ReturnType::kOk);
  test::FakeEgmRobot robot(arm.local_port());
  test::RobotPacket p;
  p.axes_1_6 = {10, -20, 30, -40, 50, -60};
  p.axis_7 = 70;
  ASSERT_TRUE(robot.exchange(test::wire_robot_packet(p)).has_value());
  ASSERT_EQ(arm.activate(), ReturnType::kOk);

  loopback::FakeOptoForce daq;
  OptoForceConfig sc;
  sc.sensor_address = "127.0.0.1";
  sc.sensor_port = daq.port();
  sc.bind_address = "127.0.0.1";
  sc.start_resend_interval = 10.0;
  OptoForceSensor sensor(sc);
  ASSERT_EQ(sensor.configure(), ReturnType::kOk);
  ASSERT_EQ(sensor.activate(), ReturnType::kOk);

  loopback::FakeRws fake;
  fake.set_signal("hand_ActualPosition_R", "10");
  YumiGripperConfig gc;
  gc.done_signal = "";  // no RAPID side here: complete right after the pulse
  gc.settle_time = 0.0;
  gc.rws.host = "127.0.0.1";
  gc.rws.port = static_cast<std::uint16_t>(fake.port());
  YumiGripper gripper(gc);
  ASSERT_EQ(gripper.configure(), ReturnType::kOk);
  ASSERT_EQ(gripper.activate(), ReturnType::kOk);

  robot::JointState js;
  ASSERT_EQ(arm.read(js), ReturnType::kOk);
  robot::JointCommand cmd;
  cmd.position = js.position;
  robot::WrenchSample ws;
  robot::GripperState gs;
  std::size_t ok = 0;
  t_counting = true;
  for (int k = 0; k < 1000; ++k) {
    ok += arm.read(js) == ReturnType::kOk ? 1u : 0u;
    ok += arm.write(cmd) == ReturnType::kOk ? 1u : 0u;
    ok += sensor.read(ws) == ReturnType::kOk ? 1u : 0u;
    ok += gripper.read(gs) == ReturnType::kOk ? 1u : 0u;
    if (k % 100 == 0) ok += gripper.request_grip(10.0) == ReturnType::kOk ? 9u : 0u;
    if (k % 250 == 0 && arm.hold() != ReturnType::kOk) ok += 1000000u;
    ok += arm.status().has_feedback ? 1u : 0u;
    ok += sensor.status().records_received > 0 ? 1u : 0u;
    ok += gripper.status().requests_accepted < 100000 ? 1u : 0u;
  }
  t_counting = false;
  EXPECT_EQ(t_allocations, 0u);
  EXPECT_EQ(ok, 7u * 1000u + 9u * 10u);
  ASSERT_TRUE(
      test::wait_until([&] { return gripper.read(gs) == ReturnType::kOk && !gs.busy; }, 5.0));
}

}  // namespace
}  // namespace wrench_balancing::yumi
