#include <wrench_balancing/pipeline/balancer.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include <wrench_balancing/core/assert.hpp>
#include <wrench_balancing/core/small_matrix.hpp>

namespace wrench_balancing::pipeline {
namespace {

using robot::ReturnType;
using robot::Time;

constexpr std::size_t k(int i) { return static_cast<std::size_t>(i); }

// The weighted error the plan is judged by (the user's balance objective).
double weighted_error(double force_error, double torque_error, const BalancerOptions& o) {
  return o.force_weight * force_error + o.torque_weight * torque_error;
}

}  // namespace

void BalancerOptions::validate() const {
  constexpr const char* kWhere = "BalancerOptions";
  // Every comparison is written so that NaN fails it.
  const auto require = [&](bool ok, const std::string& field, double value, const char* rule) {
    if (!ok || !std::isfinite(value)) throw_invalid_argument(kWhere, field, value, rule);
  };
  const auto positive = [&](const char* field, double value) {
    require(value > 0.0, field, value, "must be positive and finite");
  };
  const auto non_negative = [&](const char* field, double value) {
    require(value >= 0.0, field, value, "must be finite and non-negative");
  };
  positive("tray_thickness", tray_thickness);
  positive("control_period", control_period);
  non_negative("min_estimation_time", min_estimation_time);
  require(max_estimation_time >= min_estimation_time, "max_estimation_time", max_estimation_time,
          "must be finite and at least min_estimation_time");
  positive("max_com_std", max_com_std);
  non_negative("settled_covariance_change", settled_covariance_change);
  positive("verify_time", verify_time);
  positive("verify_weight_tolerance", verify_weight_tolerance);
  non_negative("verify_error_tolerance", verify_error_tolerance);
  require(max_corrective_requests >= 0, "max_corrective_requests", max_corrective_requests,
          "must be non-negative");
  non_negative("settle_time", settle_time);
  positive("settle_tolerance", settle_tolerance);
  positive("gripper_timeout", gripper_timeout);
  non_negative("max_invalid_data_time", max_invalid_data_time);
  positive("max_start_deviation", max_start_deviation);
  require(min_relative_improvement >= 0.0 && min_relative_improvement < 1.0,
          "min_relative_improvement", min_relative_improvement, "must be in [0, 1)");
  non_negative("force_weight", force_weight);
  non_negative("torque_weight", torque_weight);
  require(force_weight + torque_weight > 0.0, "force_weight + torque_weight",
          force_weight + torque_weight, "at least one weight must be positive");
  require(load_margin > 0.0 && load_margin <= 1.0, "load_margin", load_margin, "must be in (0, 1]");
  positive("plan_deadline", plan_deadline);
  if (!preprocessing.gravity_B.allFinite() || !(preprocessing.gravity_B.norm() > 0.0)) {
    throw_invalid_argument(kWhere, "preprocessing.gravity_B", preprocessing.gravity_B.norm(),
                           "must be finite and non-zero");
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string tool = "tools[" + std::to_string(i) + "]";
    non_negative((tool + ".mass").c_str(), tools[i].mass);
    if (!tools[i].p_SoC.allFinite() || !tools[i].bias_S.all_finite()) {
      throw_invalid_argument(kWhere, tool + ".p_SoC/bias_S", "non-finite", "must be finite");
    }
  }
  if (kinematics.empty()) {
    throw_invalid_argument(kWhere, "kinematics", "empty",
                           "the cell's arm chains are required (e.g. motion::yumi_kinematics() or "
                           "urdf::load_cell_kinematics())");
  }
  kinematics.validate();
  estimator.filter.validate();
  estimator.detector.validate();
  safety.validate();
}

Balancer::Balancer(const robot::Cell& cell, BalancePlanner& planner, const BalancerOptions& options)
    : cell_(cell),
      planner_(planner),
      options_(options),
      monitor_(options.safety),
      estimator_(options.estimator) {
  if (!cell.complete()) {
    throw_invalid_argument("Balancer", "cell", "incomplete",
                           "every arm, gripper, sensor, the tray pose source and the clock are "
                           "required");
  }
  options.validate();
  if (options.plan_in_worker) worker_ = std::make_unique<PlanWorker>(planner);
}

Balancer::~Balancer() = default;

std::array<robot::Component*, 8> Balancer::components() const noexcept {
  return {cell_.arms[0],    cell_.arms[1],    cell_.grippers[0], cell_.grippers[1],
          cell_.sensors[0], cell_.sensors[1], cell_.tray_pose,   cell_.objects};
}

ReturnType Balancer::start() {
  for (robot::Component* c : components()) {
    if (c == nullptr) continue;  // the optional object source
    if (c->lifecycle_state() == robot::LifecycleState::kUnconfigured &&
        c->configure() != ReturnType::kOk) {
      log_.record(cell_.clock->now(), EventKind::kInfo, "configure failed");
      return ReturnType::kError;
    }
    if (c->lifecycle_state() != robot::LifecycleState::kActive &&
        c->activate() != ReturnType::kOk) {
      log_.record(cell_.clock->now(), EventKind::kInfo, "activate failed");
      return ReturnType::kError;
    }
  }
  for (int i = 0; i < 2; ++i) {
    robot::JointState js;
    if (cell_.arms[k(i)]->read(js) != ReturnType::kOk) return ReturnType::kError;
    hold_q_[k(i)] = js.position;
  }
  enter(BalancerState::kIdle, cell_.clock->now());
  return ReturnType::kOk;
}

ReturnType Balancer::stop() {
  hold_all();
  ReturnType result = ReturnType::kOk;
  for (robot::Component* c : components()) {
    if (c != nullptr && c->deactivate() != ReturnType::kOk) result = ReturnType::kError;
  }
  return result;
}

void Balancer::request_balance() noexcept {
  if (state_ == BalancerState::kIdle) {
    balance_requested_ = true;
    corrective_requests_ = 0;
  }
}

void Balancer::reset() noexcept {
  if (state_ != BalancerState::kAborted) return;
  hold_all();
  enter(BalancerState::kIdle, cell_.clock->now());
}

void Balancer::wait_for_planner() {
  if (worker_) worker_->wait_idle();
}

void Balancer::run_until(Time t_end) {
  Time t = cell_.clock->now();
  while (t < t_end - 1e-12) {
    tick();
    if (cell_.clock->simulated()) wait_for_planner();  // simulated time stands still meanwhile
    t += options_.control_period;
    cell_.clock->sleep_until(t);
  }
}

void Balancer::enter(BalancerState s, Time now) {
  if (plan_submitted_ && s != BalancerState::kPlanning) {  // e.g. a safety abort meanwhile
    worker_->abandon();
    plan_submitted_ = false;
  }
  state_ = s;
  state_entered_ = now;
  telemetry_.state = s;
  log_.record(now, EventKind::kStateChange, to_string(s));
}

void Balancer::finish(BalanceOutcome outcome, std::string_view reason, Time now) {
  report_.outcome = outcome;
  report_.reason = reason;
  ++completed_requests_;
  enter(outcome == BalanceOutcome::kAborted ? BalancerState::kAborted : BalancerState::kIdle, now);
}

void Balancer::abort(std::string_view reason, int arm, double value, Time now) {
  hold_all();
  log_.record(now, EventKind::kSafetyStop, reason, arm, value);
  const bool request_open = state_ != BalancerState::kIdle && state_ != BalancerState::kAborted;
  if (request_open) {
    if (report_.execution_start > 0.0 && report_.execution_end == 0.0) {
      report_.execution_end = now;
      report_.execution_time = now - report_.execution_start;
    }
    finish(BalanceOutcome::kAborted, reason, now);
  } else {
    report_.outcome = BalanceOutcome::kAborted;
    report_.reason = reason;
    enter(BalancerState::kAborted, now);
  }
}

void Balancer::hold_all() noexcept {
  for (int i = 0; i < 2; ++i) {
    cell_.arms[k(i)]->hold();
    robot::JointState js;
    if (cell_.arms[k(i)]->read(js) == ReturnType::kOk) hold_q_[k(i)] = js.position;
  }
}

void Balancer::stream_holds(int except_arm) noexcept {
  for (int i = 0; i < 2; ++i) {
    if (i == except_arm) continue;
    robot::JointCommand cmd;
    cmd.position = hold_q_[k(i)];
    cmd.velocity.setZero(cmd.position.size());
    cell_.arms[k(i)]->write(cmd);
  }
}

// Reads every input and turns the raw wrenches into the tray's wrench at each grasp (in T).
// Returns whether the data is complete and valid for the estimator and the monitor.
bool Balancer::read_inputs(Time now) {
  bool ok = true;
  for (int i = 0; i < 2; ++i) {
    ok &= cell_.arms[k(i)]->read(joints_[k(i)]) == ReturnType::kOk;
    ok &= cell_.grippers[k(i)]->read(grippers_[k(i)]) == ReturnType::kOk;
    ok &= cell_.sensors[k(i)]->read(samples_[k(i)]) == ReturnType::kOk;
  }
  ok &= cell_.tray_pose->read(tray_pose_) == ReturnType::kOk;
  telemetry_.t = now;
  const RigidTransform X_TB = tray_pose_.X_BT.inverse();
  for (int i = 0; i < 2; ++i) {
    const auto arm = static_cast<planning::Arm>(i);
    const motion::ArmKinematics& kinematics = options_.kinematics.arm(arm);
    if (joints_[k(i)].position.size() != kinematics.size()) {
      // A reading without one value per joint cannot go through the kinematics: invalid data.
      telemetry_.load[k(i)] = Wrench(Vector3::Constant(std::nan("")), Vector3::Zero());
      ok = false;
      continue;
    }
    const RigidTransform X_TG = X_TB * kinematics.tcp_pose(joints_[k(i)].position);
    const Vector3 z_G = X_TG.linear().col(2);
    telemetry_.grasps[k(i)] = {X_TG.translation().head<2>(), std::atan2(z_G.y(), z_G.x())};
    estimation::RawWrenchSample raw;
    raw.F_So_S_raw = samples_[k(i)].F_S;
    raw.X_BS = kinematics.sensor_pose(joints_[k(i)].position);
    raw.X_BT = tray_pose_.X_BT;
    raw.p_TG = Vector3(telemetry_.grasps[k(i)].p_T.x(), telemetry_.grasps[k(i)].p_T.y(), 0.0);
    const estimation::PreprocessedWrench pre =
        estimation::preprocess_wrench(raw, options_.tools[k(i)], options_.preprocessing);
    if (pre.status == Status::kOk) {
      telemetry_.load[k(i)] = pre.F_G_T;
    } else {
      telemetry_.load[k(i)] = Wrench(Vector3::Constant(std::nan("")), Vector3::Zero());
      ok = false;
    }
    ok &= samples_[k(i)].status == robot::SampleStatus::kOk;
  }
  // eq. (7)/(9): f_e and tau_e = r_a x f_com as the filter's measurement model reads them (the
  // equilibrium form holds whatever the split of the load between the grasps).
  const estimation::ComKalmanFilterOptions& filter = options_.estimator.filter;
  const estimation::MeasuredBalance balance = estimation::measured_balance(
      grasp_measurement(), filter.min_normal_force, filter.measurement_model);
  telemetry_.f_e = telemetry_.load[1].force() - telemetry_.load[0].force();
  telemetry_.f_e_lever = balance.valid ? balance.f_e_lever : telemetry_.f_e;
  telemetry_.tau_e =
      balance.valid ? balance.tau_e
                    : Vector3(0.5 * (telemetry_.load[0].torque() + telemetry_.load[1].torque()));
  return ok;
}

// This tick's grasp wrenches and grasp points in T, as the estimator takes them.
estimation::ComMeasurement Balancer::grasp_measurement() const noexcept {
  estimation::ComMeasurement m;
  m.f1 = telemetry_.load[0].force();
  m.tau1 = telemetry_.load[0].torque();
  m.f2 = telemetry_.load[1].force();
  m.tau2 = telemetry_.load[1].torque();
  m.p1 = Vector3(telemetry_.grasps[0].p_T.x(), telemetry_.grasps[0].p_T.y(), 0.0);
  m.p2 = Vector3(telemetry_.grasps[1].p_T.x(), telemetry_.grasps[1].p_T.y(), 0.0);
  return m;
}

void Balancer::tick() {
  const Time now = cell_.clock->now();
  data_valid_ = read_inputs(now);
  telemetry_.data_valid = data_valid_;
  telemetry_.state = state_;
  const bool usable = check_safety(now) && data_valid_;
  // Estimation only while no arm moves (the paper keeps the estimate fixed during a task).
  update_estimate(usable, now);
  telemetry_.p_com = estimator_.filter().estimate();
  telemetry_.com_covariance = estimator_.filter().covariance();
  telemetry_.moving_arm = -1;

  // The state machine: one handler per state. Every state but executing and aborted streams
  // holds to both arms.
  switch (state_) {
    case BalancerState::kIdle:
      stream_holds(-1);
      on_idle(now);
      break;
    case BalancerState::kEstimating:
      stream_holds(-1);
      on_estimating(usable, now);
      break;
    case BalancerState::kPlanning:
      stream_holds(-1);
      do_planning(now);
      break;
    case BalancerState::kChecking:
      stream_holds(-1);
      do_checking(now);
      break;
    case BalancerState::kExecuting:
      do_executing(now);
      break;
    case BalancerState::kVerifying:
      stream_holds(-1);
      on_verifying(now);
      break;
    case BalancerState::kAborted:
      break;  // the arms hold (hold() was sent); nothing is written until reset()
  }
}

// The safety monitor, every tick: a load rule, or any rule while an arm moves, aborts at once;
// static arms ride out stale or invalid data for a while. Returns true when the data passed.
bool Balancer::check_safety(Time now) {
  SafetyInputs in;
  in.now = now;
  for (int i = 0; i < 2; ++i) {
    in.load[k(i)] = telemetry_.load[k(i)];
    in.wrench_stamp[k(i)] = samples_[k(i)].stamp;
    in.wrench_status[k(i)] = samples_[k(i)].status;
    in.joint_stamp[k(i)] = joints_[k(i)].stamp;
  }
  in.tray_pose_stamp = tray_pose_.stamp;
  in.tray_pose_valid = tray_pose_.valid;
  const SafetyVerdict verdict = monitor_.check(in);
  const bool moving = state_ == BalancerState::kExecuting;
  if (!verdict.ok() && state_ != BalancerState::kAborted) {
    const bool load_rule =
        verdict.rule == SafetyRule::kForceLimit || verdict.rule == SafetyRule::kTorqueLimit;
    if (load_rule || moving) {
      abort(to_string(verdict.rule), verdict.arm, verdict.value, now);
    } else {
      // Static arms are safe on stale or invalid data for a while: skip the data, and abort
      // only when it stays bad (we never start a motion on it).
      if (invalid_since_ < 0.0) {
        invalid_since_ = now;
        log_.record(now, EventKind::kMeasurementRejected, to_string(verdict.rule), verdict.arm);
      } else if (now - invalid_since_ > options_.max_invalid_data_time) {
        abort(to_string(verdict.rule), verdict.arm, verdict.value, now);
      }
    }
  } else if (verdict.ok()) {
    invalid_since_ = -1.0;
  }
  return verdict.ok();
}

// Feeds the COM estimator with this tick's measurement and reacts to a detected load change.
void Balancer::update_estimate(bool usable, Time now) {
  if (!usable || state_ == BalancerState::kExecuting || state_ == BalancerState::kAborted) return;
  // Each pair of F/T samples is one measurement: a sensor slower than the tick would otherwise
  // feed the same sample again and again as if it were new, and the covariance would claim a
  // precision the data do not have. A pair is new when both sensors' samples are.
  for (int i = 0; i < 2; ++i) {
    if (!(samples_[k(i)].stamp > fed_stamp_[k(i)])) return;
  }
  for (int i = 0; i < 2; ++i) fed_stamp_[k(i)] = samples_[k(i)].stamp;
  const estimation::ComEstimatorResult r = estimator_.update(grasp_measurement(), now);
  if (r.change_detected) {
    log_.record(now, EventKind::kComChange, "load change detected");
    // A change while a request is open (e.g. an object put down during the move, seen once
    // the arms are still again) makes that request's result stale: balance again after it.
    if (options_.auto_rebalance && state_ != BalancerState::kEstimating) {
      balance_requested_ = true;
    }
    corrective_requests_ = 0;
    if (state_ == BalancerState::kVerifying) load_changed_while_verifying_ = true;
    if (state_ == BalancerState::kEstimating) {  // start the window again on the new load
      f_com_mean_.clear(), f_e_mean_.clear(), f_difference_mean_.clear(), tau_e_mean_.clear(),
          p_com_mean_.clear();
      covariance_settled_ = false;
      trace_checkpoint_ = -1.0;
      arm_force_mean_[0].clear(), arm_force_mean_[1].clear();
      state_entered_ = now;
    }
  }
  f_com_mean_.add(telemetry_.load[0].force() + telemetry_.load[1].force());
  f_e_mean_.add(telemetry_.f_e_lever);
  f_difference_mean_.add(telemetry_.f_e);
  tau_e_mean_.add(telemetry_.tau_e);
  for (int i = 0; i < 2; ++i) {
    arm_force_mean_[k(i)].add(Vector3(telemetry_.load[k(i)].force().norm(), 0, 0));
  }
}

// Idle: a pending request starts a new estimation window.
void Balancer::on_idle(Time now) {
  if (balance_requested_) {
    balance_requested_ = false;
    load_changed_while_verifying_ = false;
    report_ = BalanceReport{};
    report_.request_time = now;
    f_com_mean_.clear(), f_e_mean_.clear(), f_difference_mean_.clear(), tau_e_mean_.clear(),
        p_com_mean_.clear();
    arm_force_mean_[0].clear(), arm_force_mean_[1].clear();
    tray_position_mean_.clear();
    tray_quaternion_sum_.setZero();
    covariance_settled_ = false;
    trace_checkpoint_ = -1.0;
    enter(BalancerState::kEstimating, now);
  }
}

// Estimating: wait for the estimate to converge (or settle), collecting the window's means.
void Balancer::on_estimating(bool usable, Time now) {
  const double elapsed = now - state_entered_;
  const Matrix2& P = estimator_.filter().covariance();
  const double std_max = std::sqrt(std::max(0.0, symmetric_eigen(P).values(1)));
  if (now - trace_checkpoint_time_ >= 0.25 || trace_checkpoint_ < 0.0) {
    covariance_settled_ =
        trace_checkpoint_ > 0.0 && std::abs(P.trace() - trace_checkpoint_) <=
                                       options_.settled_covariance_change * trace_checkpoint_;
    trace_checkpoint_ = P.trace();
    trace_checkpoint_time_ = now;
  }
  if (usable && elapsed >= 0.5 * options_.min_estimation_time) {
    p_com_mean_.add(estimator_.filter().estimate());
  }
  if (usable && tray_pose_.stamp != last_pose_stamp_) {
    last_pose_stamp_ = tray_pose_.stamp;
    tray_position_mean_.add(tray_pose_.X_BT.translation());
    Eigen::Vector4d q = Quaternion(tray_pose_.X_BT.linear()).coeffs();
    if (tray_quaternion_sum_.dot(q) < 0.0) q = -q;  // same hemisphere
    tray_quaternion_sum_ += q;
  }
  if (elapsed >= options_.min_estimation_time &&
      (std_max <= options_.max_com_std || covariance_settled_) && f_com_mean_.n > 0 &&
      p_com_mean_.n > 0) {
    log_.record(now, EventKind::kEstimateReady, "estimate converged", -1, std_max);
    enter(BalancerState::kPlanning, now);
  } else if (elapsed > options_.max_estimation_time) {
    finish(BalanceOutcome::kEstimationFailed, "COM estimate did not converge", now);
  }
}

// Verifying: average the measured errors after the move, then compare them with the plan.
void Balancer::on_verifying(Time now) {
  if (now - state_entered_ >= options_.verify_time && f_e_mean_.n > 0) {
    report_.final_force_error = f_e_mean_.mean().norm();
    report_.final_torque_error = tau_e_mean_.mean().norm();
    report_.final_force_difference = f_difference_mean_.mean().norm();
    for (int i = 0; i < 2; ++i) report_.final_arm_force[k(i)] = arm_force_mean_[k(i)].mean().x();
    log_.record(now, EventKind::kVerified, "measured torque error after the move", -1,
                report_.final_torque_error);
    // The weight |f1 + f2| does not depend on the grasps: if it differs from the one the
    // plan was made for, an object was put down or taken away during the move, faster than
    // the change detector (which needs a window of samples) can tell.
    const double weight_change = std::abs(f_com_mean_.mean().norm() - planned_weight_);
    if (weight_change > options_.verify_weight_tolerance) {
      log_.record(now, EventKind::kComChange, "the load's weight changed during the move", -1,
                  weight_change);
      load_changed_while_verifying_ = true;
      corrective_requests_ = 0;
      estimator_.restart();
      if (options_.auto_rebalance) balance_requested_ = true;
    }
    // Beyond the paper: the move is verified against its prediction, not only measured.
    const double predicted =
        weighted_error(plan_->after.force_error, plan_->after.torque_error, options_);
    const double measured =
        weighted_error(report_.final_force_error, report_.final_torque_error, options_);
    const bool mismatch = measured > predicted + options_.verify_error_tolerance;
    if (mismatch && !load_changed_while_verifying_) {
      log_.record(now, EventKind::kComChange, "the measured balance differs from the plan's", -1,
                  measured - predicted);
      estimator_.restart();
      if (options_.auto_rebalance && corrective_requests_ < options_.max_corrective_requests) {
        ++corrective_requests_;
        balance_requested_ = true;
      }
    } else if (!mismatch && !load_changed_while_verifying_) {
      corrective_requests_ = 0;
    }
    finish(BalanceOutcome::kBalanced,
           load_changed_while_verifying_ ? "executed; the load changed during the move"
           : mismatch                    ? "executed; the result differs from the prediction"
                                         : "executed and verified",
           now);
  }
}

PlanRequest Balancer::make_request() {
  report_.initial_force_error = f_e_mean_.mean().norm();
  report_.initial_torque_error = tau_e_mean_.mean().norm();
  report_.initial_force_difference = f_difference_mean_.mean().norm();
  for (int i = 0; i < 2; ++i) report_.initial_arm_force[k(i)] = arm_force_mean_[k(i)].mean().x();
  PlanRequest request;
  request.p_com = options_.average_estimate && p_com_mean_.n > 0 ? p_com_mean_.mean()
                                                                 : estimator_.filter().estimate();
  request.com_covariance = estimator_.filter().covariance();
  request.f_com = f_com_mean_.mean();
  request.q = {joints_[0].position, joints_[1].position};
  request.X_BT = tray_pose_.X_BT;
  // What the camera sees on the tray now, when the cell has one (a shared snapshot: no copy).
  robot::ObjectsSample seen;
  if (cell_.objects != nullptr && cell_.objects->read(seen) == ReturnType::kOk) {
    request.objects = std::move(seen.objects);
  }
  if (options_.average_tray_pose && tray_position_mean_.n > 0 && tray_quaternion_sum_.norm() > 0) {
    Quaternion q;
    q.coeffs() = tray_quaternion_sum_.normalized();
    request.X_BT.linear() = q.toRotationMatrix();
    request.X_BT.translation() = tray_position_mean_.mean();
  }
  // The grasps as forward kinematics puts them on the tray at the pose the plan uses.
  const RigidTransform X_TB = request.X_BT.inverse();
  for (int i = 0; i < 2; ++i) {
    const RigidTransform X_TG =
        X_TB *
        options_.kinematics.chain(static_cast<planning::Arm>(i)).tip_pose(joints_[k(i)].position);
    const Vector3 z_G = X_TG.linear().col(2);
    request.grasps[k(i)] = {X_TG.translation().head<2>(), std::atan2(z_G.y(), z_G.x())};
  }
  report_.p_com = request.p_com;
  report_.com_covariance = request.com_covariance;
  report_.start_grasps = request.grasps;
  return request;
}

void Balancer::do_planning(Time now) {
  if (!worker_) {  // inline: the tick waits for the planner (deterministic, for studies)
    // An exception out of the planner is a bug (or memory exhaustion); it must not escape the
    // control tick: run_planner turns it into a message, and nothing moves.
    double ms = 0.0;
    std::string error;
    std::unique_ptr<BalancePlan> plan = run_planner(planner_, make_request(), ms, error);
    take_plan(std::move(plan), ms, error, now);
    return;
  }
  // In the worker: this tick hands the request over, later ticks look for the answer, and the
  // arms hold meanwhile (tick() streams holds in this state).
  if (!plan_submitted_) {
    if (!worker_->submit(make_request())) {
      // Still busy with an abandoned plan: wait for it, within the deadline.
      if (now - state_entered_ > options_.plan_deadline) {
        log_.record(now, EventKind::kPlanRejected, "planner still busy with an abandoned plan");
        finish(BalanceOutcome::kPlanRejected, "planner still busy with an abandoned plan", now);
      }
      return;
    }
    plan_submitted_ = true;
    plan_submitted_at_ = now;
    return;
  }
  if (!worker_->ready()) {
    if (now - plan_submitted_at_ > options_.plan_deadline) {
      worker_->abandon();
      plan_submitted_ = false;
      log_.record(now, EventKind::kPlanRejected, "planning missed its deadline", -1,
                  now - plan_submitted_at_);
      finish(BalanceOutcome::kPlanRejected, "planning missed its deadline", now);
    }
    return;
  }
  plan_submitted_ = false;
  double ms = 0.0;
  std::string error;
  std::unique_ptr<BalancePlan> plan = worker_->collect(ms, error);
  take_plan(std::move(plan), ms, error, now);
}

void Balancer::take_plan(std::unique_ptr<BalancePlan> plan, double wall_ms,
                         const std::string& error, Time now) {
  if (!error.empty()) {
    plan_ = std::make_unique<BalancePlan>();  // keeps the message for the caller
    plan_->status = Status::kInternalError;
    plan_->message = "internal error in the planner (a bug): " + error;
    constexpr std::string_view why = "internal error in the planner (a bug)";
    log_.record(now, EventKind::kPlanRejected, why);
    finish(BalanceOutcome::kPlanRejected, why, now);
    return;
  }
  plan_ = std::move(plan);
  report_.plan_time_ms = wall_ms;
  if (plan_ == nullptr || !plan_->ok()) {
    log_.record(now, EventKind::kPlanRejected, "planner found no plan");
    finish(BalanceOutcome::kPlanRejected, "planner found no plan", now);
    return;
  }
  report_.target_grasps = plan_->targets;
  log_.record(now, EventKind::kPlanReady, "plan computed", -1, report_.plan_time_ms);
  enter(BalancerState::kChecking, now);
}

// Everything is checked before anything moves; a failed check means nothing moves.
void Balancer::do_checking(Time now) {
  const BalancePlan& plan = *plan_;
  auto reject = [&](std::string_view why) {
    log_.record(now, EventKind::kPlanRejected, why);
    finish(BalanceOutcome::kPlanRejected, why, now);
  };
  // The plan must improve the balance enough to be worth moving.
  const double before = weighted_error(plan.before.force_error, plan.before.torque_error, options_);
  const double after = weighted_error(plan.after.force_error, plan.after.torque_error, options_);
  if (!(after < (1.0 - options_.min_relative_improvement) * before)) {
    log_.record(now, EventKind::kInfo, "already balanced", -1, before);
    finish(BalanceOutcome::kAlreadyBalanced, "the plan would not improve the balance", now);
    return;
  }
  // No slide through an obstacle and no turn into one (a penalised crossing is never executed).
  if (plan.obstacle_crossings > 0 || plan.blocked_turns > 0) {
    reject("a path crosses an obstacle or turns into one");
    return;
  }
  // Predicted loads along the whole sequence within the limits, with a margin.
  for (int i = 0; i < 2; ++i) {
    const model::ArmLoadLimits& lim = options_.safety.arms[k(i)];
    if (plan.peak_force[k(i)] > options_.load_margin * lim.max_force) {
      reject("predicted force along the sequence exceeds an arm's limit");
      return;
    }
    if (plan.peak_torque[k(i)] > options_.load_margin * lim.max_torque) {
      reject("predicted torque along the sequence exceeds an arm's limit");
      return;
    }
  }
  if (!plan.execution.ok() || !motion::verify_one_arm_holds(plan.execution).ok) {
    reject("execution plan does not keep one arm holding at all times");
    return;
  }
  for (const motion::ExecutionStep& s : plan.execution.steps) {
    if (s.kind != motion::StepKind::kFollowTrajectory) continue;
    if (s.motion == nullptr || !s.motion->ok() || !s.motion->check.ok()) {
      reject("a trajectory failed IK or its limit check");
      return;
    }
    const int arm = static_cast<int>(s.arm);
    const robot::JointVector q0 = s.motion->trajectory.sample(0.0).q;
    if ((q0 - joints_[k(arm)].position).cwiseAbs().maxCoeff() > options_.max_start_deviation) {
      reject("a trajectory does not start where its arm is");
      return;
    }
  }
  step_ = 0;
  step_requested_ = false;
  trajectory_done_ = false;
  report_.execution_start = now;
  enter(BalancerState::kExecuting, now);
}

void Balancer::do_executing(Time now) {
  const auto& steps = plan_->execution.steps;
  if (step_ >= steps.size()) {
    report_.execution_end = now;
    report_.execution_time = now - report_.execution_start;
    planned_weight_ = f_com_mean_.mean().norm();
    f_com_mean_.clear(), f_e_mean_.clear(), f_difference_mean_.clear(), tau_e_mean_.clear();
    arm_force_mean_[0].clear(), arm_force_mean_[1].clear();
    stream_holds(-1);
    enter(BalancerState::kVerifying, now);
    return;
  }
  const motion::ExecutionStep& s = steps[step_];
  const int arm = static_cast<int>(s.arm);
  robot::Gripper& gripper = *cell_.grippers[k(arm)];
  if (!step_requested_) {
    step_requested_ = true;
    step_started_ = now;
    trajectory_done_ = false;
    log_.record(now, EventKind::kStepStarted, to_string(s.kind), arm, s.grip_force);
    if (s.kind == motion::StepKind::kSetGripForce) {
      const bool to_hold = s.grip_force >= plan_->execution.hold_force;
      const ReturnType r =
          to_hold ? gripper.request_grip(s.grip_force) : gripper.request_slide(s.grip_force);
      if (r != ReturnType::kOk) {
        abort("gripper refused the force request", arm, s.grip_force, now);
        return;
      }
    }
  }
  const double elapsed = now - step_started_;
  bool done = false;
  if (s.kind == motion::StepKind::kSetGripForce) {
    stream_holds(-1);
    // The request was sent last tick at the earliest: done when the gripper reports it.
    const robot::GripperState& g = grippers_[k(arm)];
    done = elapsed > 0.0 && !g.busy && std::abs(g.force - s.grip_force) < 1e-6;
    // A gripper that says its request failed (RWS refused it, say) is not waited for.
    if (!done && elapsed > 0.0 && !g.busy && g.mode == robot::GripperMode::kFault) {
      abort("gripper reported a fault", arm, elapsed, now);
      return;
    }
    if (!done && elapsed > options_.gripper_timeout) {
      abort("gripper did not reach its force in time", arm, elapsed, now);
      return;
    }
  } else {
    telemetry_.moving_arm = arm;
    stream_holds(arm);
    const motion::JointTrajectory& traj = s.motion->trajectory;
    const double t_rel = std::min(elapsed, traj.duration());
    const motion::JointState ref = traj.sample(t_rel);
    robot::JointCommand cmd;
    cmd.position = ref.q;
    cmd.velocity = ref.qd;
    if (cell_.arms[k(arm)]->write(cmd) != ReturnType::kOk) {
      abort("arm refused its joint reference", arm, t_rel, now);
      return;
    }
    if (elapsed >= traj.duration()) {
      if (!trajectory_done_) {
        trajectory_done_ = true;
        trajectory_done_at_ = now;
      }
      const double err = (joints_[k(arm)].position - ref.q).cwiseAbs().maxCoeff();
      if (err <= options_.settle_tolerance || now - trajectory_done_at_ >= options_.settle_time) {
        hold_q_[k(arm)] = ref.q;  // the arm now holds at the trajectory's end
        done = true;
      }
    }
  }
  if (done) {
    log_.record(now, EventKind::kStepFinished, to_string(s.kind), arm, elapsed);
    ++step_;
    step_requested_ = false;
  }
}

}  // namespace wrench_balancing::pipeline
