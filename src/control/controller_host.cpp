#include "safe_locomotion/control/controller_host.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {

std::string validate(const HostParameters& p) {
  if (!(p.startup_time >= 0.0 && std::isfinite(p.startup_time))) return "host: startup_time must be >= 0 [s]";
  if (!(p.rest_timeout > 0.0 && std::isfinite(p.rest_timeout))) return "host: rest_timeout must be > 0 [s]";
  if (!(p.fall_tilt > 0.0 && p.fall_tilt < M_PI)) return "host: fall_tilt must be in (0, pi) [rad]";
  if (!(p.fall_waist_height >= 0.0 && std::isfinite(p.fall_waist_height))) return "host: fall_waist_height must be >= 0 [m]";
  if (!(p.gravity > 0.0 && std::isfinite(p.gravity))) return "host: gravity must be > 0 [m/s^2]";
  if (const std::string error = robot::validate(p.envelope); !error.empty()) return "host: " + error;
  if (!(p.envelope_tolerance >= 0.0 && p.envelope_tolerance <= 0.05)) return "host: envelope_tolerance must be in [0, 0.05] [m]";
  if (p.max_footsteps < 1 || p.max_footsteps > 100000) return "host: max_footsteps must be in [1, 100000]";
  return validate(p.estimator);
}

HostRobotModel makeHostRobotModel(const robot::RobotDescription& d, const Eigen::Vector3d& cog_in_waist) {
  HostRobotModel m;
  const std::string& waist = d.hardware.waist_link;
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const robot::ForceSensorConfig& sensor = d.forceSensor(leg);
    LegUrdfNames names;
    names.waist_link = waist;
    names.sole_link = sensor.sole_frame;
    m.body.legs[index(leg)] = legGeometryFromModel(d.model, leg, names);
    m.estimator.sensor_in_sole[index(leg)] = d.fixedTransform(sensor.sole_frame, sensor.frame);
    for (int j = 0; j < kLegJoints; ++j) {
      const std::string& name = m.body.legs[index(leg)].joint_names[static_cast<std::size_t>(j)];
      m.dof[index(leg)][static_cast<std::size_t>(j)] = d.model.dofIndex(name);
      if (m.dof[index(leg)][static_cast<std::size_t>(j)] < 0)
        throw std::out_of_range("leg joint '" + name + "' is not a movable joint of the robot model");
    }
  }
  m.body.cog_in_waist = cog_in_waist;
  m.mass = BodyMassModel::fromModel(d.model, m.body.legs, waist);
  m.estimator.legs = m.body.legs;
  m.estimator.imu_in_waist = d.fixedTransform(waist, d.hardware.imu_frame);
  m.estimator.base_in_waist = d.fixedTransform(waist, d.hardware.root_link);
  if (d.hardware.leg_compliance.enabled) {
    m.estimator.leg_stiffness = d.hardware.leg_compliance.stiffness;
    m.estimator.leg_damping = d.hardware.leg_compliance.damping;
  }
  m.estimator.rubber_stiffness = d.hardware.sole.rubber_stiffness;
  m.estimator.rubber_damping = d.hardware.sole.rubber_damping;
  m.sole_size = d.hardware.sole.size();
  m.mass_kg = d.mass();
  m.leg_stiffness = d.legStiffness();
  return m;
}

ControllerHost::ControllerHost(const robot::RobotDescription& description, WalkingControllerConfig config,
                               robot::RobotInterface& robot, HostParameters parameters)
    : model_(makeHostRobotModel(description, config.cog_in_waist)),
      config_(std::move(config)),
      robot_(robot),
      parameters_(parameters) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
  // The compliance the controller compensates is the robot's own, from its description.
  config_.compliance.robot_weight = model_.mass_kg * parameters_.gravity;
  config_.compliance.leg_compliance = 1.0 / model_.leg_stiffness;
  config_.balance.contact_force_threshold = parameters_.estimator.contact_on;
  balancer_parameters_.mass = model_.mass_kg;
  balancer_parameters_.gravity = parameters_.gravity;
  rebuild();
}

void ControllerHost::rebuild() {
  controller_ = std::make_unique<WalkingController>(config_, model_.body);
  controller_->setMassModel(model_.mass);
  estimator_ = std::make_unique<StateEstimator>(model_.estimator, parameters_.estimator);
  last_sample_ = -1.0;
  fallen_ = false;
  balancer_ = std::make_unique<ForceBalancer>(balancer_parameters_);
  press_ = PressState{};
  stance_target_.reset();
  held_ = retracting_ = false;
  last_wrench_time_.clear();
  schedule_.clear();
}

void ControllerHost::legReadings(const robot::RobotMeasurement& m, std::array<LegJoints, 2>& q,
                                 std::array<double, 2>& normal) const {
  for (std::size_t leg = 0; leg < 2; ++leg) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kLegJoints); ++j) q[leg][j] = m.q[model_.dof[leg][j]];
    normal[leg] = m.wrenches[leg].force.z();  // along the sensor z, where the leg's spring acts
  }
}

MeasuredState ControllerHost::measure(const robot::RobotMeasurement& m) {
  std::array<LegJoints, 2> q;
  std::array<double, 2> normal{};
  legReadings(m, q, normal);
  const double dt = last_sample_ >= 0.0 ? m.time - last_sample_ : 0.0;
  last_sample_ = m.time;
  const StateEstimate& e = estimator_->update(dt, q, normal, m.imu.orientation, m.imu.angular_velocity);
  MeasuredState s;
  s.time = e.valid ? m.time : std::nan("");  // the controller holds its references on an invalid sample
  s.joints = q;
  const Eigen::Matrix3d imu_in_waist = model_.estimator.imu_in_waist.linear();
  s.waist_orientation = Eigen::Quaterniond(m.imu.orientation.normalized().toRotationMatrix() * imu_in_waist.transpose());
  s.waist_angular_velocity = imu_in_waist * m.imu.angular_velocity;
  for (std::size_t leg = 0; leg < 2; ++leg) {
    s.feet[leg].force = m.wrenches[leg].force;
    s.feet[leg].torque = m.wrenches[leg].torque;
    s.feet[leg].sensor_pose = e.sensor[leg];
    s.feet[leg].sole_pose = e.sole[leg];
    s.feet[leg].sole_size = model_.sole_size;
  }
  return s;
}

bool ControllerHost::startController(const robot::RobotMeasurement& m) {
  if (m.time < start_time_ + parameters_.startup_time) return false;
  std::array<LegJoints, 2> q;
  std::array<double, 2> normal{};
  legReadings(m, q, normal);
  const std::string error = initial_soles_ ? estimator_->reset(initial_soles_()) : estimator_->resetAtOrigin(q, normal);
  if (!error.empty()) return false;
  measured_ = measure(m);
  return controller_->initialize(measured_).empty();
}

void ControllerHost::tick() {
  const robot::RobotMeasurement& m = robot_.read();
  if (m.wrenches.size() < 2 || m.q.size() == 0 || !std::isfinite(m.time)) return;  // not a complete sample
  if (m.time < last_time_) {  // the robot (simulation) was reset: start over from its new pose
    if (active_goal_ != 0) finish(active_goal_, StatusCode::kRobotNotReady, "the robot was reset");
    if (walking_goal_ != 0 && walking_goal_ != active_goal_)
      finish(walking_goal_, StatusCode::kRobotNotReady, "the robot was reset");
    active_goal_ = walking_goal_ = 0;
    stop_reason_.clear();
    rebuild();
    start_time_ = m.time;
    q_ref_.resize(0);
  }
  last_time_ = m.time;
  if (q_ref_.size() != m.q.size()) q_ref_ = m.q;  // non-leg joints hold where they are
  if (controller_->mode() == ControllerMode::kUninitialized && !startController(m)) return;
  measured_ = measure(m);
  detectFall();
  applySchedule();
  tickBalancer(m);
  const ControllerOutput& out = controller_->update(measured_);
  for (std::size_t leg = 0; leg < 2; ++leg)
    for (std::size_t j = 0; j < static_cast<std::size_t>(kLegJoints); ++j) q_ref_[model_.dof[leg][j]] = out.joints[leg][j];
  robot_.write(q_ref_);
  advanceGoals();
}

void ControllerHost::detectFall() {
  if (fallen_ || !estimate().valid || !measured_.waist_orientation) return;
  const Eigen::Vector3d up = *measured_.waist_orientation * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  const StateEstimate& e = estimate();
  const double height = e.waist.translation().z() - e.sole[index(e.anchor)].translation().z();
  if (tilt <= parameters_.fall_tilt && height >= parameters_.fall_waist_height) return;
  fallen_ = true;
  if (walking_goal_ != 0 && walking_goal_ != active_goal_) finish(walking_goal_, StatusCode::kFallDetected, "the robot fell");
  if (active_goal_ != 0) finish(active_goal_, StatusCode::kFallDetected, "the robot fell");
  active_goal_ = walking_goal_ = 0;
  stop_reason_.clear();
}

std::uint64_t ControllerHost::walk(const std::vector<Footstep>& steps, const std::optional<GaitParameters>& gait,
                                   Outcome* status) {
  const auto refuse = [status](StatusCode code, std::string message) {
    if (status) *status = {code, std::move(message)};
    return std::uint64_t{0};
  };
  // The count first: a huge goal is refused before any per-step work.
  if (steps.empty()) return refuse(StatusCode::kInvalidArgument, "no footsteps");
  if (steps.size() > parameters_.max_footsteps)
    return refuse(StatusCode::kInvalidArgument, std::to_string(steps.size()) + " footsteps; at most " +
                                                    std::to_string(parameters_.max_footsteps) + " per goal");
  if (gait) {
    if (const std::string error = validate(*gait); !error.empty()) return refuse(StatusCode::kInvalidArgument, "gait: " + error);
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!isValidPose(steps[i].sole))
      return refuse(StatusCode::kInvalidArgument, "footstep " + std::to_string(i) + ": not a finite, orthonormal pose");
    if (const std::string timing = validateTiming(steps[i]); !timing.empty())
      return refuse(StatusCode::kInvalidArgument, "footstep " + std::to_string(i) + ": " + timing);
    if (steps[i].leg != Leg::kLeft && steps[i].leg != Leg::kRight)
      return refuse(StatusCode::kInvalidArgument, "footstep " + std::to_string(i) + ": leg must be left or right");
  }
  if (controller_->mode() == ControllerMode::kUninitialized) return refuse(StatusCode::kRobotNotReady, "the controller is not running yet");
  if (fallen_) return refuse(StatusCode::kRobotNotReady, "the robot has fallen");
  // Each step against the envelope around the other foot where it will be then (the plan's, or
  // now the estimate's); a walk in progress ends at its own footsteps, checked again at its start.
  std::array<Eigen::Isometry3d, 2> soles = estimate().sole;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string why = robot::checkStep(parameters_.envelope, steps[i].leg, soles[index(otherLeg(steps[i].leg))],
                                             steps[i].sole, parameters_.envelope_tolerance);
    if (!why.empty()) return refuse(StatusCode::kUnreachableStep, "footstep " + std::to_string(i) + ": " + why);
    soles[index(steps[i].leg)] = steps[i].sole;
  }
  if (active_goal_ != 0 && active_goal_ != walking_goal_) finish(active_goal_, StatusCode::kPreempted, "replaced by a new goal");
  if (walking_goal_ != 0) {  // it ends PREEMPTED in double support, then this one walks
    controller_->preempt();
    stop_reason_ = "replaced by a new goal";
  }
  active_goal_ = next_goal_++;
  pending_steps_ = steps;
  pending_gait_ = gait;
  pending_since_ = last_time_;
  if (status) *status = Outcome::ok("queued");
  return active_goal_;
}

void ControllerHost::cancel() {
  if (active_goal_ == 0) return;
  if (active_goal_ != walking_goal_) {
    finish(active_goal_, StatusCode::kPreempted, "cancelled before the walk started");
    active_goal_ = 0;
  } else {
    controller_->preempt();
    if (stop_reason_.empty()) stop_reason_ = "cancelled";
  }
}

Outcome ControllerHost::stance(const StanceTarget& target) {
  if (active_goal_ != 0 || walking_goal_ != 0) return {StatusCode::kBusy, "a walking goal is active"};
  if (controller_->mode() == ControllerMode::kUninitialized) return {StatusCode::kRobotNotReady, "the controller is not running yet"};
  StanceTarget t = target;
  // While pressing, a held (stopped) or retracting sole never goes lower than where it was stopped.
  if (balancer_->current().phase != BalancerPhase::kIdle && t.swing_leg && *t.swing_leg == press_.leg &&
      t.swing_sole.translation().allFinite()) {
    if (retracting_ && retract_at_ > 0.0) t.swing_sole = controller_->output().target.sole[index(press_.leg)];  // holding
    else if (retracting_) t.swing_sole.translation().z() = std::max(t.swing_sole.translation().z(), press_start_sole_.translation().z());
    else if (held_) t.swing_sole.translation().z() = std::max(t.swing_sole.translation().z(), hold_height_);
  }
  const std::string error = controller_->stance(t);
  if (!error.empty()) return {StatusCode::kInvalidArgument, error};
  stance_target_ = t;
  return Outcome::ok();
}

Outcome ControllerHost::setBalancerParameters(BalancerParameters parameters) {
  if (balancer_->current().phase != BalancerPhase::kIdle) return {StatusCode::kBusy, "a press is in force"};
  parameters.mass = model_.mass_kg;
  parameters.gravity = parameters_.gravity;
  if (const std::string error = validate(parameters); !error.empty()) return {StatusCode::kInvalidArgument, error};
  balancer_parameters_ = parameters;
  balancer_ = std::make_unique<ForceBalancer>(balancer_parameters_);
  return Outcome::ok();
}

Outcome ControllerHost::balance(const BalancerCommand& command) {
  if (controller_->mode() == ControllerMode::kUninitialized) return {StatusCode::kRobotNotReady, "the controller is not running yet"};
  if (command.phase == BalancerPhase::kPress && balancer_->current().phase != BalancerPhase::kPress) {
    if (controller_->mode() != ControllerMode::kStance || !stance_target_ || !stance_target_->swing_leg)
      return {StatusCode::kRobotNotReady, "a press needs the stance mode with a lifted swing foot"};
  }
  if (command.phase == BalancerPhase::kPress && command.parameters && balancer_->current().phase == BalancerPhase::kIdle &&
      !balancer_->output().aborted) {
    if (const Outcome o = setBalancerParameters(*command.parameters); !o.isOk()) return o;
  }
  const std::string error = balancer_->command(command, last_time_);
  if (!error.empty()) return {StatusCode::kInvalidArgument, error};
  if (command.phase == BalancerPhase::kPress && stance_target_ && stance_target_->swing_leg &&
      balancer_->updater().updates() == 0 && !held_ && !retracting_) {
    press_.leg = *stance_target_->swing_leg;
    press_start_sole_ = controller_->output().target.sole[index(press_.leg)];
  }
  if (command.phase == BalancerPhase::kIdle) {
    controller_->setCogOffset(Eigen::Vector2d::Zero());
    held_ = retracting_ = false;
  }
  return Outcome::ok();
}

Outcome ControllerHost::schedule(double time, const std::optional<StanceTarget>& stance,
                                 const std::optional<BalancerCommand>& command) {
  if (!std::isfinite(time)) return {StatusCode::kInvalidArgument, "schedule: time is not finite"};
  // A command supersedes the queued ones of its kind at or after its time.
  for (Scheduled& q : schedule_) {
    if (q.time < time) continue;
    if (stance) q.stance.reset();
    if (command) q.balancer.reset();
  }
  while (!schedule_.empty() && !schedule_.back().stance && !schedule_.back().balancer) schedule_.pop_back();
  if (time > last_time_) {
    Scheduled entry{time, stance, command};
    auto at = schedule_.begin();
    while (at != schedule_.end() && at->time <= time) ++at;
    schedule_.insert(at, entry);
    return Outcome::ok("scheduled");
  }
  // Due now: the balancer first (a press goes with the stance target of its move).
  Outcome result = Outcome::ok();
  if (command) result = balance(*command);
  if (stance && result.isOk()) result = this->stance(*stance);
  return result;
}

void ControllerHost::applySchedule() {
  if (fallen_) {
    schedule_.clear();
    return;
  }
  while (!schedule_.empty() && schedule_.front().time <= last_time_) {
    const Scheduled q = schedule_.front();
    schedule_.pop_front();
    if (q.balancer) {
      if (const Outcome o = balance(*q.balancer); !o.isOk()) schedule_error_ = o.message;
    }
    if (q.stance) {
      if (const Outcome o = stance(*q.stance); !o.isOk()) schedule_error_ = o.message;
    }
  }
}

double ControllerHost::pressHeight(Leg leg) const {
  const StateEstimate& e = estimate();
  const Eigen::Isometry3d sole = e.waist * legForwardKinematics(model_.body.legs[index(leg)], measured_.joints[index(leg)]);
  // The ground under the support sole (its rubber's modelled compression above the sole frame): it
  // does not move while the support sole carries the robot, whereas the sole frame rises as the
  // rubber unloads.
  const std::size_t s = index(otherLeg(leg));
  const double ground = (e.sole[s] * Eigen::Translation3d(0.0, 0.0, estimator_->rubberCompression()[s])).translation().z();
  return sole.translation().z() - ground;
}

void ControllerHost::tickBalancer(const robot::RobotMeasurement& m) {
  bool fresh = true;
  if (m.wrench_time.size() == m.wrenches.size()) {
    if (last_wrench_time_.size() != m.wrench_time.size()) last_wrench_time_.assign(m.wrench_time.size(), -1.0);
    fresh = m.wrench_time[index(press_.leg)] > last_wrench_time_[index(press_.leg)];
    last_wrench_time_ = m.wrench_time;
  }
  press_.time = m.time;
  press_.phase = balancer_->current().phase;
  if (stance_target_ && stance_target_->swing_leg && balancer_->current().phase == BalancerPhase::kIdle)
    press_.leg = *stance_target_->swing_leg;
  if (estimate().valid) {
    press_.force = m.wrenches[index(press_.leg)].force.z();
    press_.position = pressHeight(press_.leg);
  }
  if (press_.phase == BalancerPhase::kIdle || !estimate().valid || controller_->mode() != ControllerMode::kStance) {
    controller_->setCogOffset(Eigen::Vector2d::Zero());
    press_.reference_force = 0.0;
    press_.cog_offset.setZero();
    if (press_.phase == BalancerPhase::kIdle) {
      held_ = retracting_ = false;
      retract_at_ = 0.0;
      press_.stopped = press_.aborted = false;
      press_.abort = Outcome::ok();
    }
    return;
  }
  const std::size_t swing = index(press_.leg), support = index(otherLeg(press_.leg));
  const StateEstimate& e = estimate();
  const BodyTarget& commanded = controller_->output().target;
  BalancerInput in;
  in.time = m.time;
  in.support_origin = e.sole[support].translation().head<2>();
  in.support_yaw = yawOf(e.sole[support]);
  in.swing = commanded.sole[swing].translation().head<2>();
  in.force = m.wrenches[swing].force.z();
  in.force_fresh = fresh;
  in.commanded_height = commanded.sole[swing].translation().z() - commanded.sole[support].translation().z();
  const double position = pressHeight(press_.leg);
  // The support leg unloads by F_z as the pressing sole takes it, and the waist rises by F_z / k_robot
  // over what the controller commanded: taken out, the measured amount is comparable to the commanded.
  in.measured_height = position - (model_.leg_stiffness > 0.0 ? in.force / model_.leg_stiffness : 0.0);
  const BalancerOutput& out = balancer_->update(in);
  controller_->setCogOffset(out.cog_offset);
  if (out.stop_stepping && !held_ && !out.aborted && stance_target_) {
    held_ = true;
    StanceTarget t = *stance_target_;
    t.swing_sole = commanded.sole[swing];
    hold_height_ = t.swing_sole.translation().z();
    if (controller_->stance(t).empty()) stance_target_ = t;
  }
  if (out.aborted && !retracting_ && stance_target_) {
    // An abort: the sole holds where it is while f_ref (and the COG) go back over abort_time, then
    // it retracts to where the press began. Lifting a loaded sole at once would leave the COG over it.
    retracting_ = true;
    schedule_.clear();  // what was planned before the abort no longer holds; the motion's retreat comes next
    StanceTarget t = *stance_target_;
    t.swing_sole = commanded.sole[swing];
    hold_height_ = t.swing_sole.translation().z();
    held_ = true;
    retract_at_ = m.time + balancer_parameters_.abort_time;
    if (controller_->stance(t).empty()) stance_target_ = t;
  }
  if (retracting_ && retract_at_ > 0.0 && m.time >= retract_at_ && stance_target_) {
    retract_at_ = 0.0;
    StanceTarget t = *stance_target_;
    t.swing_sole = press_start_sole_;
    t.max_linear_velocity = std::max(t.max_linear_velocity, 0.02);
    if (controller_->stance(t).empty()) stance_target_ = t;
  }
  press_.force = in.force;
  press_.position = position;
  press_.reference_force = out.reference_force;
  press_.cog_offset = out.cog_offset;
  const FootZmp& foot = controller_->output().balance.feet[support];
  press_.zmp_valid = foot.contact;
  press_.zmp_offset = foot.contact ? Eigen::Vector2d(foot.zmp.head<2>() - in.support_origin) : Eigen::Vector2d::Zero();
  press_.stopped = out.stop_stepping;
  press_.aborted = out.aborted;
  press_.abort = out.abort;
}

Outcome ControllerHost::endStance() {
  if (balancer_->current().phase != BalancerPhase::kIdle && balancer_->output().reference_force <= 0.0) {
    balancer_->reset();
    controller_->setCogOffset(Eigen::Vector2d::Zero());
    held_ = retracting_ = false;
  }
  const std::string error = controller_->endStance();
  if (!error.empty()) return {StatusCode::kRobotNotReady, error};
  return Outcome::ok();
}

std::optional<WalkOutcome> ControllerHost::takeOutcome() {
  if (outcomes_.empty()) return std::nullopt;
  WalkOutcome o = outcomes_.front();
  outcomes_.pop_front();
  return o;
}

void ControllerHost::finish(std::uint64_t goal, StatusCode code, const std::string& message) {
  WalkOutcome o;
  o.goal = goal;
  o.status = {code, message};
  o.steps_completed = goal == walking_goal_ ? controller_->stepResults().size() : 0;
  o.soles = estimate().sole;
  outcomes_.push_back(o);
}

void ControllerHost::advanceGoals() {
  if (walking_goal_ != 0 && controller_->mode() != ControllerMode::kWalking) {
    const std::size_t n = controller_->stepResults().size();
    if (controller_->preempted()) {
      finish(walking_goal_, StatusCode::kPreempted,
             (stop_reason_.empty() ? std::string() : stop_reason_ + ": ") + "stopped in double support after " +
                 std::to_string(n) + " steps");
    } else {
      finish(walking_goal_, StatusCode::kOk, "walked " + std::to_string(n) + " steps");
    }
    if (active_goal_ == walking_goal_) active_goal_ = 0;
    walking_goal_ = 0;
    stop_reason_.clear();
  }
  if (active_goal_ == 0 || walking_goal_ != 0) return;
  if (controller_->atRest()) {
    const std::string error = controller_->walk(pending_steps_, pending_gait_);
    if (!error.empty()) {
      finish(active_goal_, StatusCode::kUnreachableStep, error);
      active_goal_ = 0;
      return;
    }
    walking_goal_ = active_goal_;
  } else if (last_time_ - pending_since_ > parameters_.rest_timeout) {
    finish(active_goal_, StatusCode::kRobotNotReady, "the robot did not come to rest in double support");
    active_goal_ = 0;
  }
}

}  // namespace safe_locomotion::control
