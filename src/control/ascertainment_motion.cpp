#include "safe_locomotion/control/ascertainment_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

constexpr double kMaxSwingHeight = 0.25;  // [m], the walking gait's bound too

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

Eigen::Isometry3d withHeight(Eigen::Isometry3d pose, double z) {
  pose.translation().z() = z;
  return pose;
}

StatusCode codeOf(safety::StiffnessStatus status) {
  switch (status) {
    case safety::StiffnessStatus::kOk: return StatusCode::kOk;
    case safety::StiffnessStatus::kNoContact: return StatusCode::kNoContact;
    case safety::StiffnessStatus::kNotConverged: return StatusCode::kNotConverged;
    case safety::StiffnessStatus::kNonPositiveDisplacement: return StatusCode::kNonpositiveDisplacement;
    case safety::StiffnessStatus::kInvalidInput: return StatusCode::kInternalError;
  }
  return StatusCode::kInternalError;
}

constexpr std::size_t kEnd = static_cast<std::size_t>(-1);

// Rotation speed bound the stance mode uses when a StanceTarget leaves it 0 [rad/s].
constexpr double kTurnSpeed = 0.2;

}  // namespace

const char* toString(AscertainmentStage stage) {
  switch (stage) {
    case AscertainmentStage::kIdle: return "idle";
    case AscertainmentStage::kShiftToSupport: return "shift_to_support";
    case AscertainmentStage::kLiftAboveTarget: return "lift_above_target";
    case AscertainmentStage::kStepOn: return "step_on";
    case AscertainmentStage::kWait: return "wait";
    case AscertainmentStage::kCheck: return "check";
    case AscertainmentStage::kStepOff: return "step_off";
    case AscertainmentStage::kReturn: return "return";
    case AscertainmentStage::kDone: return "done";
  }
  return "unknown";
}

std::string validate(const MotionParameters& p) {
  if (!positive(p.cog_speed) || p.cog_speed > 0.5) return "motion: cog_speed must be in (0, 0.5] [m/s]";
  if (!positive(p.swing_speed) || p.swing_speed > 0.5) return "motion: swing_speed must be in (0, 0.5] [m/s]";
  if (!positive(p.lift_height) || p.lift_height > 0.2) return "motion: lift_height must be in (0, 0.2] [m]";
  if (!positive(p.approach_height) || !(p.approach_height < p.lift_height))
    return "motion: approach_height must be > 0 and below lift_height [m]";
  if (!(std::isfinite(p.settle_time) && p.settle_time >= 0.0 && p.settle_time <= 10.0)) return "motion: settle_time must be in [0, 10] [s]";
  for (const auto& [value, name] : {std::pair{p.step_on_time, "step_on_time"}, std::pair{p.wait_time, "wait_time"},
                                    std::pair{p.check_time, "check_time"}, std::pair{p.step_off_time, "step_off_time"}}) {
    if (!positive(value) || value > 60.0) return std::string("motion: ") + name + " must be in (0, 60] [s]";
  }
  if (!positive(p.stepping_amount) || p.stepping_amount > 0.05) return "motion: stepping_amount must be in (0, 0.05] [m]";
  if (!(std::isfinite(p.force_only_extra) && p.force_only_extra >= 0.0 && p.force_only_extra <= 0.05))
    return "motion: force_only_extra must be in [0, 0.05] [m]";
  if (!(std::isfinite(p.envelope_tolerance) && p.envelope_tolerance >= 0.0 && p.envelope_tolerance <= 0.05))
    return "motion: envelope_tolerance must be in [0, 0.05] [m]";
  return "";
}

AscertainmentMotion::AscertainmentMotion(const MotionParameters& motion, const BalancerParameters& balancer,
                                         const robot::StepEnvelope& envelope,
                                         const safety::StiffnessEstimatorParameters& estimator,
                                         const safety::SafetyCostParameters& cost)
    : motion_(motion), balancer_(balancer), envelope_(envelope), estimator_(estimator), cost_(cost) {
  if (std::string e = validate(motion_); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = validate(balancer_); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = robot::validate(envelope_); !e.empty()) throw std::invalid_argument("step envelope: " + e);
  estimator_.contact_threshold = balancer_.contact_threshold;
  estimator_.crossing_force_band = std::min(estimator_.crossing_force_band, 0.75 * balancer_.contact_threshold);
  if (std::string e = safety::validate(estimator_); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = safety::validate(cost_); !e.empty()) throw std::invalid_argument(e);
}

double AscertainmentMotion::travel(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double speed) const {
  return (to - from).norm() / speed;
}

Outcome AscertainmentMotion::start(const AscertainmentRequest& request, const AscertainmentStart& robot) {
  if (active()) return {StatusCode::kBusy, "an ascertainment is in progress"};
  if (request.swing_leg != Leg::kLeft && request.swing_leg != Leg::kRight)
    return {StatusCode::kInvalidArgument, "swing leg must be left or right"};
  if (!isValidPose(request.target)) return {StatusCode::kInvalidArgument, "the target is not a finite, orthonormal pose"};
  if (!(request.swing_height >= 0.0 && request.swing_height <= kMaxSwingHeight))
    return {StatusCode::kInvalidArgument, "the swing height must be in [0, 0.25] m"};
  if (request.method != BalanceMethod::kPositionAndForce && request.method != BalanceMethod::kPositionOnly &&
      request.method != BalanceMethod::kForceOnly)
    return {StatusCode::kInvalidArgument, "unknown balance method"};
  if (!std::isfinite(robot.time) || !isValidPose(robot.soles[0]) || !isValidPose(robot.soles[1]) || !robot.cog.allFinite())
    return {StatusCode::kInvalidArgument, "the robot's state is not finite"};
  if (robot.fallen) return {StatusCode::kRobotNotReady, "the robot has fallen"};
  if (!robot.standing) return {StatusCode::kRobotNotReady, "the robot is not standing at rest in double support"};
  const Leg support = otherLeg(request.swing_leg);
  // The press keeps the COG over the support sole: the walking envelope's stride-and-height limit
  // (the rear leg's reach while the weight moves onto a higher or lower foot) does not apply.
  robot::StepEnvelope reach = envelope_;
  reach.max_stride_with_height = std::max(reach.max_forward, reach.max_backward);
  const std::string why = robot::checkStep(reach, request.swing_leg, robot.soles[index(support)], request.target,
                                           motion_.envelope_tolerance);
  if (!why.empty()) return {StatusCode::kUnreachableStep, "the target is out of reach of the swing leg: " + why};
  request_ = request;
  start_ = robot;
  plan();
  outcome_ = AscertainmentOutcome{};
  outcome_.method = request.method;
  outcome_.contact_threshold = balancer_.contact_threshold;
  const Eigen::Isometry3d& s = robot.soles[index(support)];
  outcome_.direction = steppingDirection(s.translation().head<2>(), yawOf(s), request.target.translation().head<2>());
  samples_.clear();
  window_ = {};
  aborting_ = false;
  abort_reason_ = Outcome::ok();
  max_zmp_ = max_reference_ = 0.0;
  external_record_ = false;
  stage_begin_.fill(0.0);
  stage_end_.fill(0.0);
  time_ = robot.time;
  pending_ = MotionOutput{};
  ahead_ = kEnd;
  enter(0, robot.time);
  return Outcome::ok("started");
}

void AscertainmentMotion::plan() {
  moves_.clear();
  const Leg swing = request_.swing_leg;
  const Eigen::Isometry3d support = start_.soles[index(otherLeg(swing))];
  const Eigen::Isometry3d from = start_.soles[index(swing)];
  const Eigen::Isometry3d& target = request_.target;
  const Eigen::Vector3d cog_on_support(support.translation().x(), support.translation().y(), start_.cog.z());
  const double surface = target.translation().z();
  const double z_up = std::max(from.translation().z(), surface) + std::max(motion_.lift_height, request_.swing_height);
  const Eigen::Isometry3d from_up = withHeight(from, z_up), target_up = withHeight(target, z_up);
  const Eigen::Isometry3d approach = withHeight(target, surface + motion_.approach_height);
  const double extra = request_.method == BalanceMethod::kForceOnly ? motion_.force_only_extra : 0.0;
  const Eigen::Isometry3d pressed = withHeight(target, surface - motion_.stepping_amount - extra);
  const double press_speed = (motion_.approach_height + motion_.stepping_amount) / motion_.step_on_time;
  const double release_speed = (motion_.approach_height + motion_.stepping_amount + extra) / motion_.step_off_time;
  const double turn = std::abs(wrapAngle(yawOf(target) - yawOf(from))) / kTurnSpeed;

  const auto stance = [&](const Eigen::Vector3d& cog, bool with_swing, const Eigen::Isometry3d& sole, double speed) {
    StanceTarget t;
    t.cog = cog;
    if (with_swing) t.swing_leg = swing;
    t.swing_sole = sole;
    t.max_linear_velocity = speed;
    t.max_angular_velocity = kTurnSpeed;
    return t;
  };
  const auto add = [&](AscertainmentStage stage, StanceTarget t, double duration) {
    Move m;
    m.stage = stage;
    m.target = std::move(t);
    m.duration = duration;
    m.next = moves_.size() + 1;
    moves_.push_back(m);
    return moves_.size() - 1;
  };
  const double settle = motion_.settle_time;
  // 1: ZMP/COG onto the support sole.
  add(AscertainmentStage::kShiftToSupport, stance(cog_on_support, false, from, motion_.cog_speed),
      travel(start_.cog, cog_on_support, motion_.cog_speed) + settle);
  // 2: swing sole up, above the target, down to the approach height.
  add(AscertainmentStage::kLiftAboveTarget, stance(cog_on_support, true, from_up, motion_.swing_speed),
      travel(from.translation(), from_up.translation(), motion_.swing_speed));
  add(AscertainmentStage::kLiftAboveTarget, stance(cog_on_support, true, target_up, motion_.swing_speed),
      std::max(travel(from_up.translation(), target_up.translation(), motion_.swing_speed), turn));
  add(AscertainmentStage::kLiftAboveTarget, stance(cog_on_support, true, approach, motion_.swing_speed),
      travel(target_up.translation(), approach.translation(), motion_.swing_speed) + settle);
  // 3: step on, the balancer pressing (Eq. 1-2, guards).
  std::size_t i = add(AscertainmentStage::kStepOn, stance(cog_on_support, true, pressed, press_speed), motion_.step_on_time);
  moves_[i].has_balancer = true;
  moves_[i].balancer.phase = BalancerPhase::kPress;
  moves_[i].balancer.method = request_.method;
  moves_[i].balancer.parameters = balancer_;  // the host presses with this configuration
  // 4, 5: wait, check (the sole holds; the balancer keeps acting).
  i = add(AscertainmentStage::kWait, {}, motion_.wait_time);
  moves_[i].send_stance = false;
  i = add(AscertainmentStage::kCheck, {}, motion_.check_time);
  moves_[i].send_stance = false;
  // 6: step off without K: f_ref linearly to 0 while the sole rises to the approach height.
  i = add(AscertainmentStage::kStepOff, stance(cog_on_support, true, approach, release_speed), motion_.step_off_time);
  moves_[i].has_balancer = true;
  moves_[i].balancer.phase = BalancerPhase::kRelease;
  moves_[i].balancer.method = request_.method;
  moves_[i].balancer.release_time = motion_.step_off_time;
  // 7: back up, across, down to the start, COG back.
  return_move_ = add(AscertainmentStage::kReturn, stance(cog_on_support, true, target_up, motion_.swing_speed),
                     travel(approach.translation(), target_up.translation(), motion_.swing_speed) + 0.1);
  moves_[return_move_].has_balancer = true;  // idle
  add(AscertainmentStage::kReturn, stance(cog_on_support, true, from_up, motion_.swing_speed),
      std::max(travel(target_up.translation(), from_up.translation(), motion_.swing_speed), turn));
  add(AscertainmentStage::kReturn, stance(cog_on_support, true, from, motion_.swing_speed),
      travel(from_up.translation(), from.translation(), motion_.swing_speed) + settle);
  i = add(AscertainmentStage::kReturn, stance(cog_on_support, false, from, motion_.cog_speed), 0.2);  // both feet down
  cog_back_move_ = add(AscertainmentStage::kReturn, stance(start_.cog, false, from, motion_.cog_speed),
                       travel(cog_on_support, start_.cog, motion_.cog_speed) + settle);
  moves_[cog_back_move_].next = kEnd;  // then done
  // An abort's retreat: the sole holds while f_ref (and the COG) go back over abort_time, then it
  // rises to the approach height; then stage 7.
  retreat_move_ = add(AscertainmentStage::kReturn, {}, balancer_.abort_time + 0.05);
  moves_[retreat_move_].send_stance = false;
  moves_[retreat_move_].has_balancer = true;
  moves_[retreat_move_].balancer.phase = BalancerPhase::kRelease;
  moves_[retreat_move_].balancer.method = request_.method;
  moves_[retreat_move_].balancer.release_time = balancer_.abort_time;
  i = add(AscertainmentStage::kReturn, stance(cog_on_support, true, approach, std::max(motion_.swing_speed, 0.02)),
          (motion_.approach_height + motion_.stepping_amount + extra) / std::max(motion_.swing_speed, 0.02) + 0.1);
  moves_[retreat_move_].next = i;
  moves_[i].next = return_move_;
}

void AscertainmentMotion::enter(std::size_t index, double time) {
  const AscertainmentStage before = stage_;
  if (index >= moves_.size()) {
    finish(time);
    return;
  }
  move_ = index;
  move_start_ = time;
  const Move& m = moves_[index];
  stage_ = m.stage;
  if (stage_ != before) {
    if (before != AscertainmentStage::kIdle && before != AscertainmentStage::kDone) stage_end_[static_cast<std::size_t>(before)] = time;
    stage_begin_[static_cast<std::size_t>(stage_)] = time;
  }
  if (stage_ == AscertainmentStage::kCheck) window_.begin = time;
  if (before == AscertainmentStage::kCheck && stage_ != AscertainmentStage::kCheck) window_.end = time;
  // Moves entered within one update accumulate: the latest stance target and balancer command win.
  if (m.send_stance) {
    pending_.stance_changed = true;
    pending_.stance = m.target;
  }
  if (m.has_balancer) {
    pending_.balancer_changed = true;
    pending_.balancer = m.balancer;
  }
  pending_.command_time = time;
  // The next move ahead of time, for the robot's schedule.
  pending_.has_next = false;
  ahead_ = kEnd;
  if (m.next < moves_.size()) {
    ahead_ = m.next;
    const Move& n = moves_[m.next];
    pending_.has_next = n.send_stance || n.has_balancer;
    pending_.next.time = time + m.duration;
    pending_.next.has_stance = n.send_stance;
    pending_.next.stance = n.target;
    pending_.next.has_balancer = n.has_balancer;
    pending_.next.balancer = n.balancer;
  }
}

void AscertainmentMotion::abortMotion(double time, const Outcome& why) {
  if (aborting_) return;
  ahead_ = kEnd;  // what was sent ahead no longer holds
  aborting_ = true;
  abort_reason_ = why;
  if (stage_ == AscertainmentStage::kShiftToSupport) {
    enter(cog_back_move_, time);  // no foot lifted yet: only the COG goes back
  } else if (stage_ == AscertainmentStage::kReturn && move_ != retreat_move_) {
    // already on the way back: go on
  } else {
    enter(retreat_move_, time);
  }
}

void AscertainmentMotion::cancel(double time) {
  if (!active()) return;
  abortMotion(time, {StatusCode::kPreempted, "cancelled"});
}

void AscertainmentMotion::abort(double time, const Outcome& why) {
  if (!active()) return;
  abortMotion(time, why.isOk() ? Outcome{StatusCode::kInternalError, "aborted"} : why);
}

void AscertainmentMotion::finish(double time) {
  if (stage_ != AscertainmentStage::kIdle && stage_ != AscertainmentStage::kDone)
    stage_end_[static_cast<std::size_t>(stage_)] = time;
  stage_ = AscertainmentStage::kDone;
  pending_.end_stance = true;
  for (std::size_t s = 1; s <= 7; ++s) outcome_.stage_durations[s - 1] = std::max(0.0, stage_end_[s] - stage_begin_[s]);
  outcome_.max_reference_force = max_reference_;
  outcome_.max_zmp_offset = max_zmp_;
  if (aborting_) {
    outcome_.aborted = true;
    outcome_.status = abort_reason_;
    return;
  }
  std::vector<safety::PressSample> series;
  series.reserve(samples_.size());
  for (const AscertainmentSample& s : samples_) {
    if (!series.empty() && s.time <= series.back().time) continue;
    series.push_back({s.time, s.force, s.position});
  }
  outcome_.estimate = safety::estimateStiffness(series, window_, estimator_);
  outcome_.status = {codeOf(outcome_.estimate.status), outcome_.estimate.message};
  if (outcome_.estimate.ok()) outcome_.safety_cost = safety::safetyCost(outcome_.estimate.stiffness, cost_);
}

void AscertainmentMotion::record(const AscertainmentSample& sample, bool zmp_valid) {
  external_record_ = true;
  if (!active()) return;
  // The press (stages 3-6 and the first second of 7) for Eq. 5 and the Fig. 4 series.
  const bool pressing = stage_ >= AscertainmentStage::kStepOn && stage_ <= AscertainmentStage::kStepOff;
  const bool after = stage_ == AscertainmentStage::kReturn && !samples_.empty() && sample.time - stage_begin_[7] < 1.0;
  if (!(pressing || after) || !std::isfinite(sample.force) || !std::isfinite(sample.position) || !std::isfinite(sample.time))
    return;
  if (!samples_.empty() && sample.time <= samples_.back().time) return;
  AscertainmentSample s = sample;
  s.stage = stage_;
  samples_.push_back(s);
  max_reference_ = std::max(max_reference_, s.reference_force);
  if (zmp_valid) max_zmp_ = std::max(max_zmp_, s.zmp_offset.norm());
}

const MotionOutput& AscertainmentMotion::update(const MotionInput& in) {
  if (active()) {
    time_ = in.time;
    if (in.fallen) {
      aborting_ = true;
      abort_reason_ = {StatusCode::kFallDetected, "the robot fell"};
      finish(in.time);
      pending_ = MotionOutput{};  // nothing more to command
    } else {
      if (in.balancer_aborted && !aborting_)
        abortMotion(in.time, in.balancer_abort.isOk() ? Outcome{StatusCode::kInternalError, "balancer aborted"} : in.balancer_abort);
      if (!external_record_) {
        record({in.time, in.force, in.position, in.reference_force, in.zmp_offset, stage_}, in.zmp_valid);
        external_record_ = false;
      }
      // Advance (several moves may end within one update when updates come seldom).
      // One move per update, never skipped: a move whose commands went out ahead of time began on
      // schedule (the robot applied them on its clock); one the robot hears of only now begins now,
      // and the rest of the motion shifts (a late generator makes the motion slower, never shorter).
      if (active() && in.time >= move_start_ + moves_[move_].duration) {
        const std::size_t next = moves_[move_].next;
        const double scheduled = move_start_ + moves_[move_].duration;
        enter(next, next == ahead_ ? scheduled : std::max(scheduled, in.time));
      }
    }
  }
  output_ = pending_;
  pending_ = MotionOutput{};
  output_.stage = stage_;
  output_.progress = active() && moves_[move_].duration > 0.0
                         ? std::clamp((in.time - move_start_) / moves_[move_].duration, 0.0, 1.0)
                         : 1.0;
  return output_;
}

}  // namespace safe_locomotion::control
