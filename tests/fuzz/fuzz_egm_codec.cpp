// Fuzzes yumi::EgmCodec::decode_robot(), which runs on the EGM receive thread on every datagram
// the controller (or anyone on the network) sends. Checks (docs/fuzzing.md):
// - decoding never crashes, throws or leaks, whatever the bytes;
// - a codec that has decoded other datagrams before decodes this one exactly like a new codec
//   (the reused protobuf message carries nothing over);
// - `out` is untouched unless the status is kOk;
// - a kOk message has finite joints (feedback, and planned when has_planned), a finite utilisation
//   rate when it has one, a finite non-negative feedback time and enumerators in range;
// - decode -> encode_sensor -> parse round trip: the feedback joints sent back as the reference
//   come out in the same ABB axes, in degrees, as they arrived, within rounding.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <wrench_balancing/yumi/egm_codec.hpp>

#include "egm.pb.h"
#include "fuzz_check.hpp"

namespace {

using wrench_balancing::yumi::EgmCodec;
using wrench_balancing::yumi::EgmDecodeStatus;
using wrench_balancing::yumi::EgmRobotMessage;
using wrench_balancing::yumi::EgmSensorMessage;

constexpr std::uint32_t kUntouched = 0xDEADBEEFu;

bool same(const EgmRobotMessage& a, const EgmRobotMessage& b) {
  return a.seqno == b.seqno && a.time_ms == b.time_ms && a.q == b.q &&
         a.has_feedback_time == b.has_feedback_time && a.feedback_time == b.feedback_time &&
         a.has_planned == b.has_planned && (!a.has_planned || a.q_planned == b.q_planned) &&
         a.motor_state == b.motor_state && a.mci_state == b.mci_state &&
         a.rapid_exec_state == b.rapid_exec_state &&
         a.mci_convergence_met == b.mci_convergence_met &&
         a.has_utilization_rate == b.has_utilization_rate &&
         (!a.has_utilization_rate || a.utilization_rate == b.utilization_rate);
}

// deg -> rad -> deg rounds a few ulp; beyond 1e300 deg the product with pi may overflow, so
// only finiteness of the decoded value is checked there.
bool round_trips(double sent_deg, double echoed_deg) {
  if (std::abs(sent_deg) > 1e300) return true;
  return std::abs(echoed_deg - sent_deg) <= 1e-13 * std::abs(sent_deg) + 1e-300;
}

void check_round_trip(const std::uint8_t* data, std::size_t size, const EgmRobotMessage& m) {
  abb::egm::EgmRobot wire;  // the datagram as protobuf itself reads it
  WB_FUZZ_CHECK(wire.ParseFromArray(data, static_cast<int>(size)),
                "decode_robot accepted bytes protobuf cannot parse");
  EgmSensorMessage reference;
  reference.seqno = m.seqno;
  reference.time_ms = m.time_ms;
  reference.q = m.q;
  reference.qd = m.has_planned ? m.q_planned : m.q;
  static EgmCodec encoder;
  std::uint8_t buffer[wrench_balancing::yumi::kEgmSensorMaxBytes];
  const std::size_t n = encoder.encode_sensor(reference, buffer, sizeof(buffer));
  WB_FUZZ_CHECK(n > 0, "encode_sensor failed with a kEgmSensorMaxBytes buffer");
  abb::egm::EgmSensor echoed;
  WB_FUZZ_CHECK(echoed.ParseFromArray(buffer, static_cast<int>(n)),
                "encode_sensor wrote bytes protobuf cannot parse");
  WB_FUZZ_CHECK(echoed.header().seqno() == m.seqno && echoed.header().tm() == m.time_ms,
                "the header did not survive decode -> encode");
  WB_FUZZ_CHECK(echoed.header().mtype() == abb::egm::EgmHeader::MSGTYPE_CORRECTION,
                "encode_sensor did not write mtype CORRECTION");
  const abb::egm::EgmJoints& joints = echoed.planned().joints();
  const abb::egm::EgmJoints& external = echoed.planned().externaljoints();
  WB_FUZZ_CHECK(joints.joints_size() == 6 && external.joints_size() == 1,
                "encode_sensor did not write 6 joints and 1 external joint");
  for (int k = 0; k < 6; ++k) {
    WB_FUZZ_CHECK(round_trips(wire.feedback().joints().joints(k), joints.joints(k)),
                  "an ABB axis 1-6 changed in decode -> encode");
  }
  WB_FUZZ_CHECK(round_trips(wire.feedback().externaljoints().joints(0), external.joints(0)),
                "ABB axis 7 changed in decode -> encode");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static EgmCodec reused;  // like the receive thread's codec: one for the whole session
  EgmCodec fresh;
  EgmRobotMessage a;
  EgmRobotMessage b;
  a.seqno = b.seqno = kUntouched;
  const EgmDecodeStatus status = fresh.decode_robot(data, size, a);
  const EgmDecodeStatus status_reused = reused.decode_robot(data, size, b);
  WB_FUZZ_CHECK(status == status_reused,
                "a codec that decoded earlier datagrams returns another status");
  if (status != EgmDecodeStatus::kOk) {
    WB_FUZZ_CHECK(a.seqno == kUntouched && b.seqno == kUntouched,
                  "decode_robot wrote `out` for a rejected datagram");
    return 0;
  }
  WB_FUZZ_CHECK(a.q.allFinite(), "kOk with non-finite feedback joints");
  WB_FUZZ_CHECK(!a.has_planned || a.q_planned.allFinite(), "has_planned with non-finite joints");
  WB_FUZZ_CHECK(!a.has_utilization_rate || std::isfinite(a.utilization_rate),
                "has_utilization_rate with a non-finite rate");
  WB_FUZZ_CHECK(std::isfinite(a.feedback_time) && a.feedback_time >= 0.0,
                "feedback time not finite and non-negative");
  WB_FUZZ_CHECK(static_cast<int>(a.motor_state) <= 2 && static_cast<int>(a.mci_state) <= 3 &&
                    static_cast<int>(a.rapid_exec_state) <= 2,
                "an enumerator out of range");
  WB_FUZZ_CHECK(same(a, b), "a codec that decoded earlier datagrams decodes this one differently");
  check_round_trip(data, size, a);
  return 0;
}
