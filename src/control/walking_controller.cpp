#include "safe_locomotion/control/walking_controller.hpp"

#include "safe_locomotion/control/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

// A landed sole is measured this long after its planned touch-down, once the rubber has settled [s].
constexpr double kLandingSettleTime = 0.1;
// Reach guard: a leg is kept this much shorter than straight (the knee keeps a little bend, away
// from the singularity); the COG sinks at most max_reach_drop, at reach_drop_rate, and rises back
// at a tenth of it [m, m, m/s].
constexpr double kReachMargin = 0.01;
constexpr double kMaxReachDrop = 0.08;
constexpr double kReachDropRate = 0.25;
// Joint-limit fallback: where the IK still fails (a knee bent so far that the ankle leaves its
// range, a swing foot lifted high onto a step), the COG height is searched in steps of
// kHeightSearchStep up to kMaxHeightOffset either way for the nearest solvable one, and the offset
// relaxes back to none at kHeightRelaxRate [m, m, m/s].
constexpr double kHeightSearchStep = 0.001;
constexpr double kMaxHeightOffset = 0.05;
constexpr double kHeightRelaxRate = 0.01;

StanceParameters stanceParameters(const WalkingControllerConfig& config) {
  StanceParameters p = config.stance;
  p.dt = config.preview.dt;
  return p;
}

const WalkingControllerConfig& checked(const WalkingControllerConfig& config) {
  const std::string error = validate(config);
  if (!error.empty()) throw std::invalid_argument("WalkingController: " + error);
  return config;
}

bool finite(const MeasuredState& m) {
  for (std::size_t j = 0; j < 2; ++j) {
    if (!m.joints[j].allFinite() || !isValidPose(m.feet[j].sole_pose) || !isValidPose(m.feet[j].sensor_pose))
      return false;
  }
  return std::isfinite(m.time);
}

double meanHeight(const std::array<Eigen::Isometry3d, 2>& soles) {
  return 0.5 * (soles[0].translation().z() + soles[1].translation().z());
}

}  // namespace

const char* toString(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::kUninitialized: return "uninitialized";
    case ControllerMode::kStanding: return "standing";
    case ControllerMode::kWalking: return "walking";
    case ControllerMode::kStance: return "stance";
  }
  return "unknown";
}

WalkingController::WalkingController(const WalkingControllerConfig& config, const BodyModel& body)
    : config_(checked(config)),
      body_(body),
      generator_(config.preview, config.gait),
      stance_(stanceParameters(config)),
      landing_(config.landing),
      cop_(config.cop) {
  for (const LegGeometry& leg : body_.legs) {
    const std::string error = validate(leg);
    if (!error.empty()) throw std::invalid_argument("WalkingController: " + error);
  }
  if (!body_.cog_in_waist.allFinite()) throw std::invalid_argument("WalkingController: cog_in_waist is not finite");
}

std::string WalkingController::initialize(const MeasuredState& measured) {
  if (!finite(measured)) return "measured state has NaN or invalid poses";
  landing_.reset();
  cop_.reset();
  // Where the waist (and so the model COG) is now: the left sole seen through the left leg's FK.
  const Eigen::Isometry3d sole_in_waist = legForwardKinematics(body_.legs[0], measured.joints[0]);
  const Eigen::Isometry3d waist = measured.feet[0].sole_pose * sole_in_waist.inverse();
  BodyTarget start;
  start.time = 0.0;
  start.sole = {measured.feet[0].sole_pose, measured.feet[1].sole_pose};
  start.waist_yaw = meanYaw(yawOf(start.sole[0]), yawOf(start.sole[1]));
  // The waist yaw is that of the soles; the COG where the measured waist and legs put it.
  const Eigen::Vector3d cog_in_waist = mass_.empty() ? body_.cog_in_waist : mass_.cogInWaist(measured.joints);
  start.cog = waist.translation() + start.waistOrientation() * cog_in_waist;
  const std::string error = stance_.start(start);
  if (!error.empty()) return error;
  StanceTarget standing;
  const Eigen::Vector3d middle = 0.5 * (start.sole[0].translation() + start.sole[1].translation());
  const double ground = std::min(start.sole[0].translation().z(), start.sole[1].translation().z());
  standing.cog = Eigen::Vector3d(middle.x(), middle.y(), ground + config_.preview.cog_height);
  const std::string command_error = stance_.command(standing);
  if (!command_error.empty()) return command_error;
  current_ = stance_.current();
  sole_size_ = measured.feet[0].sole_size;
  output_.joints = measured.joints;
  measured_soles_ = start.sole;
  filtered_load_ = {0.0, 0.0};  // ramps up over filter_time from the posture the robot stands in
  reach_drop_ = 0.0;
  height_offset_ = 0.0;
  sole_tilt_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  mode_ = ControllerMode::kStanding;
  return "";
}

bool WalkingController::atRest() const {
  if (mode_ != ControllerMode::kStanding && mode_ != ControllerMode::kStance) return false;
  return !stance_.target().swing_leg && stance_.converged();
}

std::string WalkingController::walk(const std::vector<Footstep>& steps, const std::optional<GaitParameters>& gait) {
  if (mode_ == ControllerMode::kUninitialized) return "the controller is not initialized";
  if (mode_ == ControllerMode::kWalking) return "already walking";
  if (!atRest()) return "not at rest in double support (stance target not reached or a foot lifted)";
  const BodyTarget& now = stance_.current();
  const Eigen::Vector2d cog = now.cog.head<2>();
  // The footsteps are in the estimate's frame, the gait in the frame of the controller's own
  // targets; their heights part as the estimate's drifts (~1 mm a step). Each step keeps its
  // height relative to the feet as they stand: without this a flat step after a long walk was
  // commanded 25 mm below the floor and landed early and hard. (x, y and yaw: the landing feedback
  // places the swing sole against the measured stance sole.)
  const double drift = meanHeight(now.sole) - meanHeight(measured_soles_);
  const Eigen::Isometry3d target_from_estimate(Eigen::Translation3d(0.0, 0.0, drift));
  std::vector<Footstep> in_target_frame = steps;
  for (Footstep& step : in_target_frame) step.sole = target_from_estimate * step.sole;
  estimate_from_target_ = target_from_estimate.inverse();
  const std::string error = gait ? generator_.start(now.sole[0], now.sole[1], in_target_frame, *gait, cog)
                                 : generator_.start(now.sole[0], now.sole[1], in_target_frame, cog);
  if (!error.empty()) return error;
  step_results_.clear();
  landing_due_.clear();
  landed_ = 0;
  preempted_ = false;
  preempt_requested_ = false;
  mode_ = ControllerMode::kWalking;
  return "";
}

void WalkingController::preempt() {
  if (mode_ != ControllerMode::kWalking) return;
  generator_.stop();
  preempt_requested_ = true;
}

std::string WalkingController::stance(const StanceTarget& target) {
  if (mode_ != ControllerMode::kStanding && mode_ != ControllerMode::kStance)
    return std::string("stance mode needs standing, not ") + toString(mode_);
  if (target.swing_leg && !stance_.target().swing_leg) {
    // Lifting a foot: the COG must already be over the other (support) sole.
    const Leg support = otherLeg(*target.swing_leg);
    const auto corners = soleCorners(stance_.current().sole[index(support)], sole_size_);
    const std::vector<Eigen::Vector2d> hull = convexHull({corners.begin(), corners.end()});
    if (signedDistance(hull, stance_.current().cog.head<2>()) <= 0.0)
      return "the COG is not over the support sole yet: move it there before lifting the foot";
  }
  const std::string error = stance_.command(target);
  if (!error.empty()) return error;
  mode_ = ControllerMode::kStance;
  return "";
}

std::string WalkingController::endStance() {
  if (mode_ != ControllerMode::kStance) return "not in stance mode";
  if (!atRest()) return "both feet must be down and the stance targets reached";
  mode_ = ControllerMode::kStanding;
  return "";
}

void WalkingController::recordLandings(const MeasuredState& measured) {
  const std::size_t completed = generator_.stepsCompleted();
  while (landed_ < completed) {
    landing_due_.push_back(generator_.current().time + kLandingSettleTime);
    ++landed_;
  }
  while (step_results_.size() < landing_due_.size() &&
         (generator_.current().time >= landing_due_[step_results_.size()] || !generator_.active())) {
    const std::size_t i = step_results_.size();
    const Footstep& step = generator_.plan().steps()[i];
    StepResult r;
    r.index = static_cast<int>(i);
    r.leg = step.leg;
    r.planned = estimate_from_target_ * step.sole;
    r.measured = measured.feet[index(step.leg)].sole_pose;
    r.position_error = (r.measured.translation() - r.planned.translation()).norm();
    r.yaw_error = std::abs(wrapAngle(yawOf(r.measured) - yawOf(r.planned)));
    step_results_.push_back(r);
  }
}

void WalkingController::finishWalk() {
  stance_.start(generator_.current());
  preempted_ = preempt_requested_;
  mode_ = ControllerMode::kStanding;
}

std::array<double, 2> plannedLoadShare(const BodyTarget& target, bool walking) {
  if (!target.support[0]) return {0.0, 1.0};
  if (!target.support[1]) return {1.0, 0.0};
  // Double support: the ZMP (walking) or the COG (quasi-static stance) splits the load by its
  // position along the line between the soles.
  const Eigen::Vector2d p = walking ? target.zmp_reference.head<2>() : target.cog.head<2>();
  const Eigen::Vector2d l = target.sole[0].translation().head<2>(), r = target.sole[1].translation().head<2>();
  const double span = (l - r).squaredNorm();
  const double left = span > 1e-9 ? std::clamp((p - r).dot(l - r) / span, 0.0, 1.0) : 0.5;
  return {left, 1.0 - left};
}

BodyTarget WalkingController::compensateCompliance(const BodyTarget& target) {
  const ComplianceCompensation& c = config_.compliance;
  const double alpha = c.filter_time > 0.0 ? std::min(1.0, dt() / c.filter_time) : 1.0;
  const std::array<double, 2> share = plannedLoadShare(target, mode_ == ControllerMode::kWalking);
  BodyTarget compensated = target;
  for (std::size_t j = 0; j < 2; ++j) {
    filtered_load_[j] += alpha * (share[j] * c.robot_weight - filtered_load_[j]);
    // The leg gives by leg_compliance * F under the load F: command the sole that much further down.
    compensated.sole[j].translation() -= c.leg_compliance * filtered_load_[j] * target.sole[j].linear().col(2);
  }
  return compensated;
}

Eigen::Vector3d WalkingController::measuredCom(const MeasuredState& measured, const BalanceState& balance) const {
  const std::size_t j = balance.feet[0].normal_force >= balance.feet[1].normal_force ? 0 : 1;
  const Eigen::Isometry3d waist =
      measured.feet[j].sole_pose * legForwardKinematics(body_.legs[j], measured.joints[j]).inverse();
  return waist * (mass_.empty() ? body_.cog_in_waist : mass_.cogInWaist(measured.joints));
}

BodyTarget WalkingController::compensateTilt(const MeasuredState& measured, const BalanceState& balance,
                                             const BodyTarget& target) {
  const ComplianceCompensation& c = config_.compliance;
  // Waist lean from the IMU, as a yaw-free rotation vector: the commanded waist is upright.
  Eigen::Vector3d lean = Eigen::Vector3d::Zero();
  if (measured.waist_orientation) {
    const Eigen::AngleAxisd r(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                                  *measured.waist_orientation * Eigen::Vector3d::UnitZ()));
    if (std::isfinite(r.angle())) lean = r.angle() * r.axis();
  }
  // Lean rate: the gyro's horizontal part in the world (none without an IMU).
  Eigen::Vector3d lean_rate = Eigen::Vector3d::Zero();
  if (measured.waist_orientation && measured.waist_angular_velocity) {
    lean_rate = *measured.waist_orientation * *measured.waist_angular_velocity;
    lean_rate.z() = 0.0;
    if (!lean_rate.allFinite()) lean_rate.setZero();
  }
  const double rate = c.tilt_filter_time > 0.0 ? std::min(1.0, dt() / c.tilt_filter_time) : 1.0;
  BodyTarget compensated = target;
  for (std::size_t j = 0; j < 2; ++j) {
    const double normal = (measured.feet[j].sensor_pose.linear() * measured.feet[j].force).z();
    // Ankle stabiliser (PD on the waist lean): a loaded sole is turned with the lean, which stiffens
    // and damps the body's rocking on the rubber; an unloaded sole returns to its commanded orientation.
    const bool loaded = target.support[j] && normal > config_.balance.contact_force_threshold;
    const Eigen::Vector3d wanted = loaded ? Eigen::Vector3d(c.sole_tilt_gain * lean + c.sole_tilt_damping * lean_rate)
                                          : Eigen::Vector3d::Zero();
    sole_tilt_[j] += rate * (wanted - sole_tilt_[j]);
    const double angle = sole_tilt_[j].norm();
    if (angle > 0.2) sole_tilt_[j] *= 0.2 / angle;  // never more than the rubber can tilt [rad]
    SoleCopInput cop;
    cop.single_support = mode_ == ControllerMode::kWalking && loaded && !target.support[1 - j];
    cop.measured = balance.feet[j];
    cop.sole = target.sole[j];
    cop.measured_sole = measured.feet[j].sole_pose;
    cop.sole_size = measured.feet[j].sole_size;
    const Eigen::Vector3d turn = sole_tilt_[j] + cop_.update(j, dt(), target, cop);
    if (turn.norm() > 1e-9) {
      compensated.sole[j].linear() =
          Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * target.sole[j].linear();
    }
  }
  return compensated;
}

BodyIkResult WalkingController::solveIk(const BodyTarget& target) const {
  // The waist is placed so that the COG is at target.cog; with a mass model the COG's offset in the
  // waist depends on the legs' joints, so place, solve and re-place (it settles in 2-3 rounds).
  Eigen::Vector3d cog_in_waist = mass_.empty() ? body_.cog_in_waist : mass_.cogInWaist(output_.joints);
  BodyIkResult result;
  std::array<LegJoints, 2> seed = output_.joints;
  for (int round = 0; round < 3; ++round) {
    result.waist = waistPose(target, cog_in_waist);
    for (std::size_t j = 0; j < 2; ++j)
      result.legs[j] = solveLegIkWorld(body_.legs[j], result.waist, target.sole[j], config_.ik, &seed[j]);
    if (mass_.empty() || !result.ok()) break;
    seed = {result.legs[0].joints, result.legs[1].joints};
    const Eigen::Vector3d updated = mass_.cogInWaist(seed);
    const bool settled = (updated - cog_in_waist).norm() < 1e-5;
    cog_in_waist = updated;
    if (settled) break;
  }
  return result;
}

BodyTarget WalkingController::keepInReach(const BodyTarget& target) {
  const Eigen::Isometry3d waist = waistPose(target, mass_.empty() ? body_.cog_in_waist : mass_.cogInWaist(output_.joints));
  double needed = 0.0;
  for (std::size_t j = 0; j < 2; ++j) {
    const LegGeometry& leg = body_.legs[j];
    const Eigen::Vector3d hip = waist * (leg.hip_offset + leg.hip_yaw_to_roll + leg.hip_roll_to_pitch);
    const Eigen::Vector3d ankle = target.sole[j] * Eigen::Vector3d(-(leg.ankle_to_sole + leg.ankle_pitch_to_roll));
    const double length = leg.thigh.norm() + leg.shank.norm() - kReachMargin;
    const double across = (hip - ankle).head<2>().norm();
    if (across >= length) continue;  // out of reach at any height: the IK reports it
    needed = std::max(needed, (hip.z() - ankle.z()) - std::sqrt(length * length - across * across));
  }
  needed = std::min(needed, kMaxReachDrop);
  const double up = kReachDropRate * dt();
  reach_drop_ = std::clamp(needed, reach_drop_ - 0.1 * up, reach_drop_ + up);
  BodyTarget lowered = target;
  lowered.cog.z() -= reach_drop_;
  return lowered;
}

BodyIkResult WalkingController::solveIkWithinLimits(BodyTarget& commanded) {
  const auto at = [&](double offset, BodyTarget* target) {
    *target = commanded;
    target->cog.z() += offset;
    return solveIk(*target);
  };
  const double relax = kHeightRelaxRate * dt();
  const double relaxed = height_offset_ > 0.0 ? std::max(0.0, height_offset_ - relax) : std::min(0.0, height_offset_ + relax);
  BodyTarget relaxed_target;
  const BodyIkResult ik = at(relaxed, &relaxed_target);
  if (ik.ok()) {
    height_offset_ = relaxed;
    commanded = relaxed_target;
    return ik;
  }
  BodyTarget target;
  const int steps = static_cast<int>(kMaxHeightOffset / kHeightSearchStep);
  for (int k = 1; k <= steps; ++k) {
    for (double sign : {1.0, -1.0}) {
      const double offset = height_offset_ + sign * k * kHeightSearchStep;
      if (std::abs(offset) > kMaxHeightOffset) continue;
      BodyIkResult found = at(offset, &target);
      if (!found.ok()) continue;
      height_offset_ = offset;
      commanded = target;
      return found;
    }
  }
  commanded = relaxed_target;  // none solvable: the IK's failure stands (the last references are held)
  return ik;
}

void WalkingController::setMassModel(BodyMassModel mass) { mass_ = std::move(mass); }

const ControllerOutput& WalkingController::update(const MeasuredState& measured) {
  if (mode_ == ControllerMode::kUninitialized || !finite(measured)) {
    if (mode_ == ControllerMode::kUninitialized && measured.joints[0].allFinite() && measured.joints[1].allFinite())
      output_.joints = measured.joints;
    return output_;
  }
  if (mode_ == ControllerMode::kWalking) {
    current_ = generator_.step();
    recordLandings(measured);
    if (!generator_.active()) finishWalk();
  } else {
    current_ = stance_.step();
    if (mode_ == ControllerMode::kStance) {  // the ascertainment balancer's COG shift (Eq. 1)
      current_.cog.head<2>() += cog_offset_;
      current_.zmp_reference.head<2>() += cog_offset_;
    }
  }
  measured_soles_ = {measured.feet[0].sole_pose, measured.feet[1].sole_pose};
  const BalanceState balance = evaluateBalance(measured.feet, config_.balance);
  if (cop_.enabled()) cop_.measureCom(measuredCom(measured, balance), dt());  // a leg FK and the mass model's COM
  BodyTarget commanded = keepInReach(compensateTilt(measured, balance, compensateCompliance(current_)));
  BodyIkResult ik = solveIkWithinLimits(commanded);
  landing_.apply(dt(), commanded, {measured.feet[0].sole_pose, measured.feet[1].sole_pose}, measured.joints, body_,
                 config_.ik, &ik);
  output_.target = current_;
  output_.ik_ok = ik.ok();
  if (ik.ok()) output_.joints = {ik.legs[0].joints, ik.legs[1].joints};
  output_.balance = balance;
  return output_;
}

}  // namespace safe_locomotion::control
