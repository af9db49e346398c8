#include <wrench_balancing/yumi/egm_codec.hpp>

#include <cmath>
#include <limits>
#include <new>

#include "egm.pb.h"

namespace wrench_balancing::yumi {

robot::JointVector abb_degrees_to_chain_radians(const AbbAxes& abb) noexcept {
  robot::JointVector q(motion::kYumiJoints);
  for (int i = 0; i < motion::kYumiJoints; ++i) {
    const int axis = motion::kYumiAbbAxis[static_cast<std::size_t>(i)];
    const double deg = axis == 7 ? abb.axis_7 : abb.axes_1_6[static_cast<std::size_t>(axis - 1)];
    q[i] = deg_to_rad(deg);
  }
  return q;
}

AbbAxes chain_radians_to_abb_degrees(const robot::JointVector& q) noexcept {
  AbbAxes abb;
  if (q.size() != motion::kYumiJoints) {
    // Not a YuMi arm's joints: NaN everywhere (encode_sensor() checks the size first).
    abb.axes_1_6.fill(std::numeric_limits<double>::quiet_NaN());
    abb.axis_7 = std::numeric_limits<double>::quiet_NaN();
    return abb;
  }
  for (int i = 0; i < motion::kYumiJoints; ++i) {
    const int axis = motion::kYumiAbbAxis[static_cast<std::size_t>(i)];
    const double deg = rad_to_deg(q[i]);
    if (axis == 7) {
      abb.axis_7 = deg;
    } else {
      abb.axes_1_6[static_cast<std::size_t>(axis - 1)] = deg;
    }
  }
  return abb;
}

struct EgmCodec::Impl {
  abb::egm::EgmRobot robot;
  abb::egm::EgmSensor sensor;
};

EgmCodec::EgmCodec() : impl_(std::make_unique<Impl>()) {}
EgmCodec::~EgmCodec() = default;

namespace {

// Reads joints (6 ABB axes 1-6) and externalJoints[0] (ABB axis 7) into chain order [rad].
template <typename Message>
bool read_axes(const Message& m, robot::JointVector& q) {
  if (!m.has_joints() || m.joints().joints_size() < 6 || !m.has_externaljoints() ||
      m.externaljoints().joints_size() < 1) {
    return false;
  }
  AbbAxes abb;
  for (int k = 0; k < 6; ++k) abb.axes_1_6[static_cast<std::size_t>(k)] = m.joints().joints(k);
  abb.axis_7 = m.externaljoints().joints(0);
  q = abb_degrees_to_chain_radians(abb);
  return true;
}

}  // namespace

EgmDecodeStatus EgmCodec::decode_robot(const std::uint8_t* data, std::size_t size,
                                       EgmRobotMessage& out) noexcept {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    return EgmDecodeStatus::kMalformed;
  }
  abb::egm::EgmRobot& m = impl_->robot;
  try {
    if (!m.ParseFromArray(data, static_cast<int>(size))) return EgmDecodeStatus::kMalformed;
  } catch (const std::bad_alloc&) {
    return EgmDecodeStatus::kMalformed;
  }
  if (!m.has_header() || !m.header().has_seqno()) return EgmDecodeStatus::kMissingHeader;
  EgmRobotMessage r;
  if (!m.has_feedback() || !read_axes(m.feedback(), r.q)) {
    return EgmDecodeStatus::kMissingFeedback;
  }
  if (!r.q.allFinite()) return EgmDecodeStatus::kNotFinite;
  r.seqno = m.header().seqno();
  r.time_ms = m.header().tm();
  if (m.feedback().has_time()) {
    r.has_feedback_time = true;
    r.feedback_time = static_cast<double>(m.feedback().time().sec()) +
                      1e-6 * static_cast<double>(m.feedback().time().usec());
  }
  if (m.has_planned()) {
    r.has_planned = read_axes(m.planned(), r.q_planned) && r.q_planned.allFinite();
  }
  if (m.has_motorstate()) r.motor_state = static_cast<EgmMotorState>(m.motorstate().state());
  if (m.has_mcistate()) r.mci_state = static_cast<EgmMciState>(m.mcistate().state());
  if (m.has_rapidexecstate()) {
    r.rapid_exec_state = static_cast<EgmRapidExecState>(m.rapidexecstate().state());
  }
  r.mci_convergence_met = m.mciconvergencemet();
  if (m.has_utilizationrate() && std::isfinite(m.utilizationrate())) {
    r.has_utilization_rate = true;
    r.utilization_rate = m.utilizationrate();
  }
  out = r;
  return EgmDecodeStatus::kOk;
}

std::size_t EgmCodec::encode_sensor(const EgmSensorMessage& in, std::uint8_t* buffer,
                                    std::size_t capacity) noexcept {
  // A reference that is not one finite value per YuMi joint is never put on the wire.
  if (in.q.size() != motion::kYumiJoints || in.qd.size() != motion::kYumiJoints ||
      !in.q.allFinite() || !in.qd.allFinite()) {
    return 0;
  }
  abb::egm::EgmSensor& m = impl_->sensor;
  try {
    abb::egm::EgmHeader* header = m.mutable_header();
    header->set_seqno(in.seqno);
    header->set_tm(in.time_ms);
    header->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION);
    const AbbAxes q = chain_radians_to_abb_degrees(in.q);
    const AbbAxes qd = chain_radians_to_abb_degrees(in.qd);
    // Re-filling the repeated fields in place keeps their capacity: no allocation after the
    // first message.
    auto fill = [](abb::egm::EgmJoints* joints, const AbbAxes& abb) {
      joints->mutable_joints()->Resize(6, 0.0);
      for (int k = 0; k < 6; ++k) joints->set_joints(k, abb.axes_1_6[static_cast<std::size_t>(k)]);
    };
    auto fill_external = [](abb::egm::EgmJoints* joints, const AbbAxes& abb) {
      joints->mutable_joints()->Resize(1, 0.0);
      joints->set_joints(0, abb.axis_7);
    };
    fill(m.mutable_planned()->mutable_joints(), q);
    fill_external(m.mutable_planned()->mutable_externaljoints(), q);
    fill(m.mutable_speedref()->mutable_joints(), qd);
    fill_external(m.mutable_speedref()->mutable_externaljoints(), qd);
    const std::size_t size = m.ByteSizeLong();
    if (size > capacity || size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      return 0;
    }
    if (!m.SerializeToArray(buffer, static_cast<int>(size))) return 0;
    return size;
  } catch (const std::bad_alloc&) {
    return 0;
  }
}

}  // namespace wrench_balancing::yumi
