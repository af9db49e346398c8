#include <wrench_balancing/yumi/rws_client.hpp>

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "loopback/fake_rws_server.hpp"

namespace wrench_balancing::yumi {
namespace {

RwsConfig config_for(int port) {
  RwsConfig c;
  c.host = "127.0.0.1";
  c.port = static_cast<std::uint16_t>(port);
  c.connect_timeout = 1.0;
  c.request_timeout = 2.0;
  return c;
}

// A TCP port nobody listens on: bound, then closed.
int unused_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof(a);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

TEST(RwsClient, DigestAuthenticatesAgainstAChallengingServerAndKeepsTheCookie) {
  loopback::FakeRws fake;
  RwsClient rws(config_for(fake.port()));
  const RwsResult r = rws.get_opmode();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.http_status, 200);
  EXPECT_EQ(r.value, "AUTO");
  EXPECT_GE(fake.challenges(), 1);  // the first request was answered 401 + Digest challenge
  EXPECT_EQ(fake.verified(), 1);    // and the retry carried a correct digest response
  ASSERT_TRUE(rws.read_signal("missing").http_status == 400);
  ASSERT_TRUE(rws.set_signal("DO_A", 1).ok);
  EXPECT_EQ(fake.verified(), 3);
  EXPECT_EQ(fake.with_cookie(), 2);  // the session cookie came back on every later request
}

TEST(RwsClient, WrongPasswordIsReportedAs401) {
  loopback::FakeRws fake("Default User", "secret");
  RwsClient rws(config_for(fake.port()));  // password "robotics"
  const RwsResult r = rws.get_opmode();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.http_status, 401);
  EXPECT_EQ(r.message,
            "RWS GET /rw/panel/opmode: HTTP 401 (digest authentication failed for user 'Default "
            "User')");
}

TEST(RwsClient, ConnectionRefusedNamesTheEndpoint) {
  const int port = unused_port();
  RwsClient rws(config_for(port));
  const RwsResult r = rws.get_opmode();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.http_status, 0);
  EXPECT_EQ(r.message,
            "RWS GET /rw/panel/opmode: connection refused to 127.0.0.1:" + std::to_string(port));
}

TEST(RwsClient, TimeoutIsReported) {
  loopback::FakeRws fake;
  fake.set_delay(std::chrono::milliseconds(400));
  RwsConfig c = config_for(fake.port());
  c.request_timeout = 0.1;
  RwsClient rws(c);
  const RwsResult r = rws.get_opmode();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("RWS GET /rw/panel/opmode: timed out talking to 127.0.0.1:", 0), 0u)
      << r.message;
}

TEST(RwsClient, FormPostsAndHttpErrorsNameTheRequest) {
  loopback::FakeRws fake;
  RwsClient rws(config_for(fake.port()));
  ASSERT_TRUE(rws.set_motors(true).ok);
  ASSERT_TRUE(rws.reset_program_pointer().ok);
  ASSERT_TRUE(rws.start_rapid().ok);
  ASSERT_TRUE(rws.stop_rapid().ok);
  ASSERT_TRUE(rws.set_signal("EGM_STOP", 1).ok);
  const auto log = fake.log();
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log[0], "POST /rw/panel/ctrlstate?action=setctrlstate ctrl-state=motoron");
  EXPECT_EQ(log[1], "POST /rw/rapid/execution?action=resetpp ");
  EXPECT_EQ(log[2].rfind("POST /rw/rapid/execution?action=start regain=continue", 0), 0u);
  EXPECT_EQ(log[3], "POST /rw/rapid/execution?action=stop stopmode=stop&usetsp=normal");
  EXPECT_EQ(log[4], "POST /rw/iosystem/signals/EGM_STOP?action=set lvalue=1");
  EXPECT_EQ(fake.signal("EGM_STOP"), "1");

  fake.fail("POST", "/rw/iosystem/signals/EGM_START_JOINT", 403);
  const RwsResult r = rws.set_signal("EGM_START_JOINT", 1);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.http_status, 403);
  EXPECT_EQ(r.message,
            "RWS POST /rw/iosystem/signals/EGM_START_JOINT?action=set: HTTP 403 injected failure");
}

TEST(RwsClient, PulseWritesZeroReadsBackWritesOneReadsBack) {
  loopback::FakeRws fake;
  fake.set_signal("EGM_START_JOINT", "1");
  RwsClient rws(config_for(fake.port()));
  const RwsResult r = rws.pulse_signal("EGM_START_JOINT");
  ASSERT_TRUE(r.ok) << r.message;
  const std::vector<std::string> expected = {
      "POST /rw/iosystem/signals/EGM_START_JOINT?action=set lvalue=0",
      "GET /rw/iosystem/signals/EGM_START_JOINT",
      "POST /rw/iosystem/signals/EGM_START_JOINT?action=set lvalue=1",
      "GET /rw/iosystem/signals/EGM_START_JOINT",
  };
  EXPECT_EQ(fake.log(), expected);
  EXPECT_EQ(fake.signal("EGM_START_JOINT"), "1");
}

TEST(RwsClient, PulseRetriesEachStepAndNamesTheFailingOne) {
  loopback::FakeRws fake;
  RwsConfig c = config_for(fake.port());
  c.pulse_retries = 3;
  RwsClient rws(c);
  // Two transient failures of the first write: the third attempt succeeds.
  fake.fail("POST", "/rw/iosystem/signals/EGM_STOP", 503, 2);
  RwsResult r = rws.pulse_signal("EGM_STOP");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(fake.log().size(), 6u);  // 3 writes of 0, read, write 1, read
  // Three failures: given up with the step named.
  fake.clear_log();
  fake.fail("POST", "/rw/iosystem/signals/EGM_STOP", 503, 3);
  r = rws.pulse_signal("EGM_STOP");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message,
            "pulse EGM_STOP: writing 0 failed after 3 attempts: RWS POST "
            "/rw/iosystem/signals/EGM_STOP?action=set: HTTP 503 injected failure");
  EXPECT_EQ(fake.log().size(), 3u);
  // A signal that ignores writes: the read-back step fails.
  fake.set_signal("STUCK", "1");
  fake.make_stuck("STUCK");
  r = rws.pulse_signal("STUCK");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "pulse STUCK: read-back of 0 failed after 3 attempts: signal reads 1");
}

TEST(RwsClient, RapidSymbolsRoundTripUrlEncoded) {
  loopback::FakeRws fake;
  RwsClient rws(config_for(fake.port()));
  ASSERT_TRUE(rws.write_symbol("T_ROB_R", "WB_Gripper", "wb_grip_force", "12.5").ok);
  ASSERT_TRUE(rws.write_symbol("T_ROB_R", "WB_Gripper", "wb_target", "[1,2,3]").ok);
  EXPECT_EQ(fake.symbol("T_ROB_R/WB_Gripper/wb_grip_force"), "12.5");
  EXPECT_EQ(fake.symbol("T_ROB_R/WB_Gripper/wb_target"), "[1,2,3]");
  EXPECT_EQ(fake.log()[1],
            "POST /rw/rapid/symbol/data/RAPID/T_ROB_R/WB_Gripper/wb_target"
            "?action=set value=%5B1%2C2%2C3%5D");
  const RwsResult r = rws.read_symbol("T_ROB_R", "WB_Gripper", "wb_grip_force");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.value, "12.5");
  const RwsResult missing = rws.read_symbol("T_ROB_L", "WB_Gripper", "nothing");
  EXPECT_FALSE(missing.ok);
  EXPECT_EQ(missing.message,
            "RWS GET /rw/rapid/symbol/data/RAPID/T_ROB_L/WB_Gripper/nothing: HTTP 400 no such "
            "symbol");
}

TEST(RwsClient, ExtractsValuesFromXhtml) {
  EXPECT_EQ(extract_rws_value("<li><span class=\"opmode\">MANR</span></li>", "opmode"), "MANR");
  EXPECT_EQ(extract_rws_value("<span class='lvalue'>0</span>", "lvalue"), "0");
  EXPECT_EQ(extract_rws_value("<span class=\"other\">0</span>", "lvalue"), "");
}

TEST(RwsClient, RejectsBadConfiguration) {
  RwsConfig c;
  c.request_timeout = 0.0;
  try {
    RwsClient rws(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("request_timeout"), std::string::npos) << e.what();
  }
  c = RwsConfig{};
  c.pulse_retries = 0;
  EXPECT_THROW(RwsClient{c}, std::invalid_argument);
}

}  // namespace
}  // namespace wrench_balancing::yumi
