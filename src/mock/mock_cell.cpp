#include <wrench_balancing/mock/mock_cell.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <wrench_balancing/backend/cell_components.hpp>
#include <wrench_balancing/core/angles.hpp>
#include <wrench_balancing/motion/sliding_motion.hpp>
#include <wrench_balancing/planning/footprint.hpp>

namespace wrench_balancing::mock {
namespace {

using backend::CellTruth;
using backend::Fault;
using backend::FaultKind;
using backend::ObjectEvent;
using backend::SimCellConfig;
using robot::Time;

constexpr std::size_t idx(int i) { return static_cast<std::size_t>(i); }

}  // namespace

struct MockCell::Impl {
  Impl(const SimCellConfig& c, MockCell& cell) : config(c), rng(c.seed), parts(config, t, cell) {}

  SimCellConfig config;
  std::mt19937 rng;
  Time t = 0.0;
  backend::SimCellComponents parts;
  // Shorthands for the parts' state.
  std::array<backend::SimArmState, 2>& arms = parts.arms;
  std::array<backend::SimGripperState, 2>& grippers = parts.grippers;
  std::array<backend::SensorChannel, 2>& sensors = parts.sensors;
  backend::VisionChannel& vision = parts.vision;
  std::size_t next_event = 0;
  CellTruth truth;
  /// A pair that may collide (gripper 0/1 and an object by name; gripper -1: the two grippers)
  /// and whether it touched on the last step.
  struct ContactPair {
    int gripper = 0;
    std::string object;
    bool touching = false;
  };
  std::vector<ContactPair> contact_pairs;
  RigidTransform X_TB = RigidTransform::Identity();  // inverse of the true tray pose
  std::array<RigidTransform, 2> X_BS{RigidTransform::Identity(), RigidTransform::Identity()};
  std::array<RigidTransform, 2> X_TG{RigidTransform::Identity(), RigidTransform::Identity()};

  Vector3 p_T3(const planning::ContactWaypoint& w) const {
    return Vector3(w.p_T.x(), w.p_T.y(), 0);
  }

  // Forward kinematics once per arm and step: the last joint's frame, then the sensor and TCP
  // frames below it.
  void update_kinematics() {
    for (int i = 0; i < 2; ++i) {
      const motion::ArmKinematics& k = config.kinematics.arms[idx(i)];
      const RigidTransform X_BLast = k.chain.last_joint_pose(arms[idx(i)].q);
      X_BS[idx(i)] = X_BLast * k.X_LastSensor;
      X_TG[idx(i)] = X_TB * X_BLast * k.chain.tip_transform();
    }
  }

  void fail(const std::string& why) {
    if (truth.dropped) return;
    truth.dropped = true;
    truth.failure = why;
  }

  void apply_events() {
    while (next_event < config.events.size() && config.events[next_event].t <= t) {
      const ObjectEvent& e = config.events[next_event++];
      if (e.add) {
        truth.objects.push_back(e.object);
      } else {
        auto& objs = truth.objects;
        objs.erase(std::remove_if(objs.begin(), objs.end(),
                                  [&](const model::PlacedObject& o) { return o.name == e.name; }),
                   objs.end());
      }
    }
  }

  void step_arms(double dt) {
    for (auto& a : arms) a.follow_reference(dt, config.arm_time_constant);
  }

  void step_grippers() {
    for (auto& g : grippers) g.complete_if_due(t, config);
  }

  void step_contacts(double dt) {
    bool any_sliding = false;
    int holding = 0;
    for (int i = 0; i < 2; ++i) {
      const backend::SimGripperState& g = grippers[idx(i)];
      const Vector3 p = X_TG[idx(i)].translation();
      const Vector3 z_G = X_TG[idx(i)].linear().col(2);
      auto& contact = truth.contacts[idx(i)];
      if (g.mode == robot::GripperMode::kOpen) {
        continue;
      }
      if (g.mode == robot::GripperMode::kSliding && g.done_at < 0.0) {
        any_sliding = true;
        if (std::abs(p.z() + 0.5 * config.tray.thickness) > config.contact_tolerance) {
          fail("gripper " + std::to_string(i + 1) + " lost contact with the tray while sliding");
        }
        contact.p_T = p.head<2>();
        contact.theta = std::atan2(z_G.y(), z_G.x());
        if (!config.tray.outline.contains(contact.p_T)) {
          fail("gripper " + std::to_string(i + 1) + " slid off the tray");
        }
      } else {
        ++holding;
        if ((p.head<2>() - contact.p_T).norm() > config.drag_tolerance) {
          fail("arm " + std::to_string(i + 1) +
               " moved while its gripper held the tray: tray dragged");
        }
      }
    }
    if (holding == 0) fail("neither gripper holds the tray: it slipped out");
    // An object sliding on the tray (fault): moves while a gripper slides.
    for (const auto& f : config.faults) {
      if (f.kind != FaultKind::kObjectSlides || !(t >= f.start && t < f.end) || !any_sliding)
        continue;
      for (auto& o : truth.objects) {
        if (o.name != f.object) continue;
        const Vector2 d = f.direction.normalized() * f.magnitude * dt;
        o.com += d;
        o.footprint = o.footprint.transformed(0.0, d);
      }
    }
  }

  // Collisions, measured with the physical gripper: each gripper's finger body and palm (the
  // footprint of model/gripper.hpp's geometry, the fingertips tip_beyond_tcp past the contact
  // point) against every object and against the other gripper. Counted once per contact episode;
  // a collision puts every arm that is moving into a protective stop (it holds where it is and
  // refuses references, so the Balancer aborts the move), as an industrial controller's
  // collision detection does.
  void check_collisions() {
    std::array<std::array<model::Polygon2, 2>, 2> body;
    for (int i = 0; i < 2; ++i) {
      const auto& c = truth.contacts[idx(i)];
      body[idx(i)] = planning::gripper_footprint(config.gripper, c.p_T, c.theta);
    }
    auto touches = [](const std::array<model::Polygon2, 2>& a, const model::Polygon2& b) {
      return a[0].intersects(b) || a[1].intersects(b);
    };
    // Counts a collision when a pair starts touching; the message is built only then.
    auto record = [&](int gripper, const std::string& object, bool now_touching) {
      auto it = std::find_if(contact_pairs.begin(), contact_pairs.end(), [&](const ContactPair& c) {
        return c.gripper == gripper && c.object == object;
      });
      if (it == contact_pairs.end()) {
        contact_pairs.push_back({gripper, object, false});
        it = std::prev(contact_pairs.end());
      }
      if (now_touching && !it->touching) {
        ++truth.collisions;
        truth.last_collision = (gripper < 0 ? std::string("the grippers touched each other")
                                            : "gripper " + std::to_string(gripper + 1) +
                                                  " touched object '" + object + "'") +
                               " at t = " + std::to_string(t) + " s";
        for (int i = 0; i < 2; ++i) {
          backend::SimArmState& a = arms[idx(i)];
          const bool involved = gripper < 0 || gripper == i;
          const bool moving =
              (a.q_ref - a.q).cwiseAbs().maxCoeff() > 1e-9 || a.qd.cwiseAbs().maxCoeff() > 1e-9;
          if (involved && moving && !a.stopped) {
            a.stopped = true;
            a.q_ref = a.q;
            truth.last_collision += "; arm " + std::to_string(i + 1) + " stopped";
          }
        }
      }
      it->touching = now_touching;
    };
    for (int i = 0; i < 2; ++i) {
      for (const auto& o : truth.objects) record(i, o.name, touches(body[idx(i)], o.footprint));
    }
    record(-1, "", touches(body[0], body[1][0]) || touches(body[0], body[1][1]));
  }

  void update_loads() {
    const Vector3 g_T = config.X_BT.linear().transpose() * Vector3(0, 0, -kStandardGravity);
    truth.load = model::combined_load(config.tray, truth.objects, g_T);
    const auto r = model::evaluate(p_T3(truth.contacts[0]), p_T3(truth.contacts[1]),
                                   truth.load.p_com, truth.load.f_com);
    if (r.status != Status::kOk) {
      fail("the grasps coincide: the wrench model is undefined");
      return;
    }
    truth.wrenches = r.quantities;
    // What the arms really carry: the tray's equilibrium with each grasp a 6-DoF spring (the
    // paper's eq. (4)/(6) would give each arm the whole moment; model/grasp_statics.hpp).
    const model::GraspStatics statics =
        model::solve_grasp_statics(p_T3(truth.contacts[0]), p_T3(truth.contacts[1]),
                                   truth.load.p_com, truth.load.f_com, config.grasp_stiffness);
    if (statics.status != Status::kOk) {
      fail("the grasp statics are singular: no equilibrium of the tray");
      return;
    }
    truth.grasp_wrench = statics.grasp_wrench;
    for (int i = 0; i < 2; ++i) {
      const auto k = idx(i);
      truth.arm_force[k] = truth.grasp_wrench[k].force().norm();
      truth.arm_torque[k] = truth.grasp_wrench[k].torque().norm();
      const double ratio = std::max(truth.arm_force[k] / config.payload[k].max_force,
                                    truth.arm_torque[k] / config.payload[k].max_torque);
      truth.peak_load_ratio = std::max(truth.peak_load_ratio, ratio);
      if (truth.arm_force[k] > config.payload[k].max_force) {
        fail("arm " + std::to_string(i + 1) + " overloaded: force " +
             std::to_string(truth.arm_force[k]) + " N above its limit");
      } else if (truth.arm_torque[k] > config.payload[k].max_torque) {
        fail("arm " + std::to_string(i + 1) + " overloaded: torque " +
             std::to_string(truth.arm_torque[k]) + " N m above its limit");
      }
    }
  }

  // The sensor model is the shared one; the mock's noiseless reading is the wrench each grasp
  // carries in the tray's equilibrium (grasp statics), synthesised through the inverse of the
  // preprocessing.
  void sample_sensors() {
    for (int i = 0; i < 2; ++i) {
      // The wrench the grasp really carries (equilibrium), not the paper's eq. (4)/(6).
      const Wrench& carried = truth.grasp_wrench[idx(i)];
      backend::sample_sensor(
          sensors[idx(i)], i, t, config, rng, [&](const estimation::ToolParameters& tool) {
            return estimation::synthesize_raw_reading(carried, p_T3(truth.contacts[idx(i)]),
                                                      X_BS[idx(i)], config.X_BT, tool);
          });
    }
  }

  void sample_vision() {
    backend::sample_vision(vision, t, config.X_BT, truth.objects, config, rng);
  }

  void step(double dt) {
    t += dt;
    truth.t = t;
    apply_events();
    step_arms(dt);
    update_kinematics();
    step_grippers();
    step_contacts(dt);
    check_collisions();
    update_loads();
    sample_sensors();
    sample_vision();
  }
};

MockCell::MockCell(const SimCellConfig& config)
    : impl_((config.validate(), std::make_unique<Impl>(config, *this))) {  // validated before use
  Impl& s = *impl_;
  s.truth.objects = config.objects;
  std::sort(s.config.events.begin(), s.config.events.end(),
            [](const ObjectEvent& a, const ObjectEvent& b) { return a.t < b.t; });
  // Put each arm on its initial grasp by IK (both flips tried, nearest its preferred posture).
  for (int i = 0; i < 2; ++i) {
    s.arms[idx(i)].start_at(backend::initial_joints(config, i));
    s.truth.contacts[idx(i)] = config.initial_grasps[idx(i)];
  }
  s.X_TB = config.X_BT.inverse();
  s.update_kinematics();
  s.apply_events();
  s.update_loads();
  s.sample_sensors();
  s.sample_vision();
}

MockCell::~MockCell() = default;

robot::Cell MockCell::cell() { return impl_->parts.cell(); }

void MockCell::advance_to(robot::Time t) {
  Impl& s = *impl_;
  while (s.t + 0.5 * s.config.physics_dt <= t) s.step(s.config.physics_dt);
}

robot::Time MockCell::now() const noexcept { return impl_->t; }
const CellTruth& MockCell::truth() const noexcept { return impl_->truth; }
const SimCellConfig& MockCell::config() const noexcept { return impl_->config; }
const motion::CellKinematics& MockCell::kinematics() const noexcept {
  return impl_->config.kinematics;
}

std::array<robot::JointVector, 2> MockCell::joint_positions() const {
  return {impl_->arms[0].q, impl_->arms[1].q};
}

}  // namespace wrench_balancing::mock
