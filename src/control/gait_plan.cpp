#include "safe_locomotion/control/gait_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace safe_locomotion::control {
namespace {

bool finiteAtLeast(double value, double minimum) { return std::isfinite(value) && value >= minimum; }
bool finiteAbove(double value, double minimum) { return std::isfinite(value) && value > minimum; }

Eigen::Vector3d midpoint(const std::array<Eigen::Isometry3d, 2>& soles) {
  return 0.5 * (soles[0].translation() + soles[1].translation());
}

// Bounds beyond which no CHIDORI step is meaningful: a step longer than 10 s, a swing higher than
// the shin (a 2 m swing made the robot fall).
constexpr double kMaxStepTime = 10.0;      // [s]
constexpr double kMaxSwingHeight = 0.25;   // [m]

// The sole must face down onto a walkable surface: its z axis at most 60 degrees from vertical.
bool isUpright(const Eigen::Isometry3d& sole) { return sole.linear()(2, 2) > 0.5; }

}  // namespace

std::string validateTiming(const Footstep& step) {
  if (!(std::isfinite(step.step_time) && step.step_time >= 0.0 && step.step_time <= kMaxStepTime))
    return "step_time must be 0 (the gait's) or in (0, 10] [s]";
  if (!(std::isfinite(step.swing_height) && step.swing_height >= 0.0 && step.swing_height <= kMaxSwingHeight))
    return "swing_height must be 0 (the gait's) or in (0, 0.25] [m]";
  return "";
}

std::string validate(const GaitParameters& p) {
  if (!(finiteAbove(p.step_time, 0.0) && p.step_time <= kMaxStepTime)) return "step_time must be in (0, 10] [s]";
  if (!(std::isfinite(p.double_support_ratio) && p.double_support_ratio > 0.0 && p.double_support_ratio < 1.0))
    return "double_support_ratio must be in (0, 1) [-]";
  if (!(finiteAtLeast(p.swing_height, 0.0) && p.swing_height <= kMaxSwingHeight))
    return "swing_height must be in [0, 0.25] [m]";
  if (!(finiteAtLeast(p.swing_horizontal_delay, 0.0) && p.swing_horizontal_delay < 0.5))
    return "swing_horizontal_delay must be in [0, 0.5) [-]";
  if (!finiteAtLeast(p.start_hold_time, 0.0)) return "start_hold_time must be a finite number >= 0 [s]";
  if (!finiteAbove(p.initial_double_support_time, 0.0))
    return "initial_double_support_time must be a finite number > 0 [s]";
  if (!finiteAbove(p.final_double_support_time, 0.0))
    return "final_double_support_time must be a finite number > 0 [s]";
  if (!finiteAtLeast(p.settle_time, 0.0)) return "settle_time must be a finite number >= 0 [s]";
  if (!finiteAtLeast(p.max_swing_speed, 0.0)) return "max_swing_speed must be a finite number >= 0 [m/s]";
  if (!finiteAtLeast(p.max_swing_yaw_rate, 0.0)) return "max_swing_yaw_rate must be a finite number >= 0 [rad/s]";
  if (!finiteAtLeast(p.reach_drop_start, 0.0)) return "reach_drop_start must be a finite number >= 0 [m]";
  if (!finiteAtLeast(p.reach_drop_gain, 0.0) || p.reach_drop_gain > 1.0)
    return "reach_drop_gain must be in [0, 1] [-]";
  return "";
}

double minimumStepTime(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const GaitParameters& p) {
  double swing = 0.0;
  if (p.max_swing_speed > 0.0) swing = (to.translation() - from.translation()).norm() / p.max_swing_speed;
  if (p.max_swing_yaw_rate > 0.0)
    swing = std::max(swing, std::abs(wrapAngle(yawOf(to) - yawOf(from))) / p.max_swing_yaw_rate);
  return swing / (1.0 - p.double_support_ratio);
}

std::string GaitPlan::build(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                            const std::vector<Footstep>& steps, const GaitParameters& parameters,
                            GaitPlan& plan) {
  if (std::string error = validate(parameters); !error.empty()) return "gait parameters: " + error;
  if (!isValidPose(left_sole) || !isValidPose(right_sole))
    return "current sole poses must be finite rigid transforms";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Footstep& step = steps[i];
    std::ostringstream where;
    where << "footstep " << i << ": ";
    if (step.leg != Leg::kLeft && step.leg != Leg::kRight) return where.str() + "leg must be LEFT or RIGHT";
    if (!isValidPose(step.sole)) return where.str() + "sole pose must be a finite rigid transform";
    if (!isUpright(step.sole)) return where.str() + "sole is tilted more than 60 degrees from horizontal";
    if (const std::string timing = validateTiming(step); !timing.empty()) return where.str() + timing;
  }

  GaitPlan result;
  result.parameters_ = parameters;
  result.steps_ = steps;
  result.initial_soles_ = {left_sole, right_sole};
  std::array<Eigen::Isometry3d, 2> soles = result.initial_soles_;
  // Each step's own time (or the gait's), lengthened where the swing needs more (timing
  // adaptation), splits into the double support before it and its swing.
  std::vector<double> step_times;
  for (const Footstep& step : steps) {
    const double own = step.step_time > 0.0 ? step.step_time : parameters.step_time;
    step_times.push_back(std::max(own, minimumStepTime(soles[index(step.leg)], step.sole, parameters)));
    soles[index(step.leg)] = step.sole;
  }
  soles = result.initial_soles_;
  const auto stepTime = [&](int i) { return step_times[static_cast<std::size_t>(i)]; };
  double t = 0.0;
  auto add = [&](PhaseType type, double duration, int step_index, const Eigen::Vector3d& zmp_begin,
                 const Eigen::Vector3d& zmp_end) -> Phase& {
    Phase phase;
    phase.type = type;
    phase.begin = t;
    phase.end = t + duration;
    phase.step_index = step_index;
    phase.zmp_begin = zmp_begin;
    phase.zmp_end = zmp_end;
    phase.sole_begin = soles;
    t = phase.end;
    result.phases_.push_back(phase);
    return result.phases_.back();
  };

  const int n = static_cast<int>(steps.size());
  if (n > 0) {
    const Leg first_support = otherLeg(steps[0].leg);
    if (parameters.start_hold_time > 0.0)
      add(PhaseType::kDoubleSupport, parameters.start_hold_time, 0, midpoint(soles), midpoint(soles));
    add(PhaseType::kDoubleSupport, parameters.initial_double_support_time, 0, midpoint(soles),
        soles[index(first_support)].translation());
  }
  for (int i = 0; i < n; ++i) {
    const Footstep& step = steps[static_cast<std::size_t>(i)];
    const Eigen::Vector3d support = soles[index(otherLeg(step.leg))].translation();
    Phase& swing = add(PhaseType::kSingleSupport, stepTime(i) * (1.0 - parameters.double_support_ratio), i, support, support);
    swing.swing_leg = step.leg;
    swing.swing_target = step.sole;
    swing.swing_height = step.swing_height > 0.0 ? step.swing_height : parameters.swing_height;
    soles[index(step.leg)] = step.sole;
    if (i + 1 < n) {
      const Leg next_support = otherLeg(steps[static_cast<std::size_t>(i + 1)].leg);
      add(PhaseType::kDoubleSupport, stepTime(i + 1) * parameters.double_support_ratio, i + 1, support,
          soles[index(next_support)].translation());
    } else {
      add(PhaseType::kDoubleSupport, parameters.final_double_support_time, n, support, midpoint(soles));
    }
  }
  add(PhaseType::kSettle, parameters.settle_time, n, midpoint(soles), midpoint(soles));
  // Ground height for the COG: each phase's target is its support sole's height in single support
  // and the LOWER sole's in double support, so neither leg is stretched beyond its nominal length
  // when the feet stand at different heights (the higher leg bends instead; where its ankle would
  // leave its range, the walking controller raises the COG). Each change between
  // two phases is a quintic spread over both of them, so the COG rises or sinks gently (a 0.08 m
  // step within a 0.16 s double support alone would need ~2 g).
  // A single support is lowered for the reach of its swing target, a double support for the span
  // of its soles (see GaitParameters::reach_drop_start).
  const auto reachDrop = [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    const double span = (a.translation() - b.translation()).head<2>().norm();
    return parameters.reach_drop_gain * std::max(0.0, span - parameters.reach_drop_start);
  };
  auto& phases = result.phases_;
  for (Phase& phase : phases) {
    if (phase.type == PhaseType::kSingleSupport) {
      const Eigen::Isometry3d& support = phase.sole_begin[index(otherLeg(phase.swing_leg))];
      phase.height_target = support.translation().z() - reachDrop(support, phase.swing_target);
    } else {
      phase.height_target = std::min(phase.sole_begin[0].translation().z(), phase.sole_begin[1].translation().z()) -
                            reachDrop(phase.sole_begin[0], phase.sole_begin[1]);
    }
  }
  plan = std::move(result);
  return "";
}

std::size_t GaitPlan::phaseAt(double t) const {
  // First phase whose end is beyond t; the last one for t at or past the end.
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), t,
                                   [](double time, const Phase& phase) { return time < phase.end; });
  return it == phases_.end() ? phases_.size() - 1 : static_cast<std::size_t>(it - phases_.begin());
}

double GaitPlan::walkEnd() const {
  return phases_.empty() ? 0.0 : phases_.back().begin;
}

double GaitPlan::landingTime(std::size_t step) const {
  for (const Phase& phase : phases_)
    if (phase.type == PhaseType::kSingleSupport && phase.step_index == static_cast<int>(step)) return phase.end;
  return walkEnd();
}

double GaitPlan::groundHeight(double t) const {
  if (phases_.empty()) return std::min(initial_soles_[0].translation().z(), initial_soles_[1].translation().z());
  double height = phases_.front().height_target;
  for (std::size_t i = 0; i + 1 < phases_.size(); ++i) {
    const double change = phases_[i + 1].height_target - phases_[i].height_target;
    if (change == 0.0) continue;
    const double begin = phases_[i].begin;
    const double window = phases_[i + 1].end - begin;
    height += change * quinticBlend(window > 0.0 ? (t - begin) / window : 1.0);
  }
  return height;
}

GaitPlanSample GaitPlan::sample(double t) const {
  GaitPlanSample out;
  if (phases_.empty()) {
    out.sole = initial_soles_;
    out.zmp = midpoint(initial_soles_);
    out.ground_height = groundHeight(0.0);
    return out;
  }
  const Phase& phase = phases_[phaseAt(t)];
  const double length = phase.end - phase.begin;
  const double tau = length > 0.0 ? std::clamp((t - phase.begin) / length, 0.0, 1.0) : 1.0;
  out.step_index = phase.step_index;
  out.sole = phase.sole_begin;
  out.zmp = phase.zmp_begin + (phase.zmp_end - phase.zmp_begin) * tau;
  out.ground_height = groundHeight(t);
  if (phase.type == PhaseType::kSingleSupport) {
    const SwingShape shape{phase.swing_height, parameters_.swing_horizontal_delay};
    out.sole[index(phase.swing_leg)] =
        swingSolePose(phase.sole_begin[index(phase.swing_leg)], phase.swing_target, shape, tau);
    out.support[index(phase.swing_leg)] = false;
  }
  return out;
}

}  // namespace safe_locomotion::control
