#include "envelope_trials.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::walking_test {
namespace {

// The swing sole `offset` (dx, lateral, outward turn) from `stance`, for `swing`.
Eigen::Isometry3d stepFrom(const Eigen::Isometry3d& stance, sc::Leg swing, double dx, double lateral, double turn) {
  const double side = swing == sc::Leg::kLeft ? 1.0 : -1.0;
  Eigen::Isometry3d target = levelFrame(stance) * Eigen::Translation3d(dx, side * lateral, 0.0);
  target.rotate(Eigen::AngleAxisd(side * turn, Eigen::Vector3d::UnitZ()));
  return target;
}

std::string describe(const planner::StepOffset& s) {
  return "step dx " + std::to_string(s.dx) + " lateral " + std::to_string(s.lateral) + " turn " +
         std::to_string(s.turn * 180 / M_PI) + " deg";
}

}  // namespace

std::vector<planner::StepOffset> envelopeCorners(const planner::FootstepModel& model) {
  const planner::StepLimits& l = model.limits;
  std::vector<planner::StepOffset> corners;
  for (const double dx : {-l.max_backward, 0.0, l.max_forward})
    for (const double lateral : {l.min_lateral, l.max_lateral})
      for (const double turn : {-l.max_turn_in, 0.0, l.max_turn_out}) {
        const planner::FootPose2D swing{dx, -lateral, -turn};  // the right foot from the left at the origin
        if (planner::withinStepLimits(model, {}, swing, sc::Leg::kRight)) corners.push_back({dx, lateral, turn});
      }
  return corners;
}

scenario::Scenario envelopeWorld() {
  scenario::Scenario world = scenario::loadScenario("config/worlds/flat.yaml");
  world.floor.size = {400.0, 400.0};  // flat.yaml's ends 4 m ahead, where long runs of trials walked off it
  world.floor.center = {0.0, 0.0};
  return world;
}

EnvelopeTrials walkEnvelopeTrials(WalkingRig& rig, const planner::FootstepModel& model,
                                  const std::vector<planner::StepOffset>& offsets, bool mid_walk, double max_error) {
  EnvelopeTrials result;
  for (const planner::StepOffset& s : offsets) {
    // The left sole where it stands, level on the floor.
    Eigen::Isometry3d left = levelFrame(rig.trueSoles()[0]);
    left.translation().z() = 0.0;
    Eigen::Isometry3d right;
    std::vector<sc::Footstep> steps;
    if (mid_walk) {
      right = stepFrom(left, sc::Leg::kRight, 0.2, model.nominal_separation, 0.0);
      left = stepFrom(right, sc::Leg::kLeft, 0.2, model.nominal_separation, 0.0);
      steps.push_back({sc::Leg::kRight, right});
      steps.push_back({sc::Leg::kLeft, left});
    }
    right = stepFrom(left, sc::Leg::kRight, s.dx, s.lateral, s.turn);
    steps.push_back({sc::Leg::kRight, right});
    steps.push_back({sc::Leg::kLeft, stepFrom(right, sc::Leg::kLeft, 0.0, model.nominal_separation, 0.0)});
    const Eigen::Isometry3d odom_from_map = rig.odomFromMap();
    for (sc::Footstep& step : steps) step.sole = odom_from_map * step.sole;
    const double start = rig.sim().time();
    const bool walked = rig.walk(steps) && rig.landings().size() == steps.size();
    result.walk_time += rig.sim().time() - start;
    if (!walked) {
      result.failures.push_back(describe(s) + ": " + rig.lastOutcome().status.message);
      if (rig.sim().fallen()) break;
      continue;
    }
    for (const Landing& l : rig.landings()) {
      if (l.relativeError() >= max_error)
        result.failures.push_back(describe(s) + ", landing " + std::to_string(l.index) + " " +
                                  std::to_string(1000 * l.relativeError()) + " mm");
      result.worst = std::max(result.worst, l.relativeError());
    }
    ++result.trials;
  }
  return result;
}

}  // namespace safe_locomotion::walking_test
