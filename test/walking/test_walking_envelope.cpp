// The step envelope is what the robot walks: every step of the planner's successor set
// (config/chidori_footsteps.yaml), from a standing stance and in the middle of a walk, on flat
// ground, lands within 2 cm with no fall. The trials follow each other in one run; each is laid out
// on the map (the floor, from where the soles are, as a planner with chidori_sim's perfect
// localisation would) and walked in the odometry frame; each landing is measured against the other
// sole (the step placed against the step asked for), free of the odometry's drift over the run. Each trial steps the right foot to the successor, then
// brings the left beside it (nominal separation); the next trial starts where the last ended.
// The test runs the envelope's corners (its limits) and the set's extremes (every combination of
// its smallest and largest dx, lateral and turn, and dx = 0); WALKING_ENVELOPE_FULL=1 (scripts/soak)
// runs the corners and all of the set.
#include "safe_locomotion/planner/footstep_model.hpp"
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kMaxError = 0.02;  // [m]
// The swing sole `offset` (dx, lateral, outward turn) from `stance`, for `swing`.
Eigen::Isometry3d stepFrom(const Eigen::Isometry3d& stance, sc::Leg swing, double dx, double lateral, double turn) {
  const double side = swing == sc::Leg::kLeft ? 1.0 : -1.0;
  Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
  flat.translation() = stance.translation();
  flat.rotate(Eigen::AngleAxisd(yawOf(stance), Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d target = flat * Eigen::Translation3d(dx, side * lateral, 0.0);
  target.rotate(Eigen::AngleAxisd(side * turn, Eigen::Vector3d::UnitZ()));
  return target;
}

// The envelope's own corners (its limits, not only the successor grid inside them): forward and
// back, the narrowest and widest separation, in place and at either turn limit, where the soles keep
// their gap.
std::vector<planner::StepOffset> envelopeCorners(const planner::FootstepModel& model) {
  const planner::StepLimits& l = model.limits;
  std::vector<planner::StepOffset> corners;
  for (const double dx : {-l.max_backward, 0.0, l.max_forward})
    for (const double lateral : {l.min_lateral, l.max_lateral})
      for (const double turn : {-l.max_turn_in, 0.0, l.max_turn_out}) {
        const planner::StepOffset offset{dx, lateral, turn};
        const planner::FootPose2D swing{dx, -lateral, -turn};  // the right foot from the left at the origin
        if (planner::withinStepLimits(model, {}, swing, sc::Leg::kRight)) corners.push_back(offset);
      }
  return corners;
}

std::vector<planner::StepOffset> successorsUnderTest(const planner::FootstepModel& model) {
  std::vector<planner::StepOffset> chosen = envelopeCorners(model);
  if (const char* full = std::getenv("WALKING_ENVELOPE_FULL"); full && std::string(full) == "1") {
    chosen.insert(chosen.end(), model.successors.begin(), model.successors.end());
    return chosen;
  }
  std::set<double> dx, lateral, turn;
  for (const planner::StepOffset& s : model.successors) {
    dx.insert(s.dx);
    lateral.insert(s.lateral);
    turn.insert(s.turn);
  }
  const auto extremes = [](const std::set<double>& v) { return std::set<double>{*v.begin(), *v.rbegin()}; };
  std::set<double> dxs = extremes(dx);
  dxs.insert(0.0);
  for (const planner::StepOffset& s : model.successors) {
    if (dxs.count(s.dx) && extremes(lateral).count(s.lateral) && extremes(turn).count(s.turn)) chosen.push_back(s);
  }
  return chosen;
}

class WalkingEnvelope : public ::testing::TestWithParam<bool> {};

TEST_P(WalkingEnvelope, EverySuccessorLandsWithin2cm) {
  const bool mid_walk = GetParam();
  const planner::FootstepModel model = planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const std::vector<planner::StepOffset> successors = successorsUnderTest(model);
  ASSERT_GT(successors.size(), 8u);
  // The trials walk on from where the last ended, mid-walk ones 0.55-0.7 m forward each: the floor
  // is made large enough (flat.yaml's ends 4 m ahead, where the mid-walk trials once walked off it).
  scenario::Scenario world = scenario::loadScenario("config/worlds/flat.yaml");
  world.floor.size = {400.0, 400.0};
  world.floor.center = {0.0, 0.0};
  WalkingRig rig(world);
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  double worst = 0.0;
  int trials = 0;
  for (const planner::StepOffset& s : successors) {
    std::array<Eigen::Isometry3d, 2> now = rig.trueSoles();
    for (Eigen::Isometry3d& sole : now) sole = stepFrom(sole, sc::Leg::kLeft, 0.0, 0.0, 0.0);  // on the floor, flat
    for (Eigen::Isometry3d& sole : now) sole.translation().z() = 0.0;
    std::vector<sc::Footstep> steps;
    Eigen::Isometry3d left = now[0], right = now[1];
    if (mid_walk) {  // two 0.2 m steps first, so the successor is taken with the body moving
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
    const std::string what = "successor dx " + std::to_string(s.dx) + " lateral " + std::to_string(s.lateral) +
                             " turn " + std::to_string(s.turn * 180 / M_PI) + " deg";
    ASSERT_TRUE(rig.walk(steps)) << what << ": " << rig.lastOutcome().status.message;
    ASSERT_EQ(rig.landings().size(), steps.size()) << what;
    for (const Landing& l : rig.landings()) {
      EXPECT_LT(l.relativeError(), kMaxError) << what << ", step " << l.index << ": landed "
                                              << l.truth.translation().transpose() << " planned "
                                              << l.planned.translation().transpose();
      worst = std::max(worst, l.relativeError());
    }
    ++trials;
  }
  EXPECT_FALSE(rig.sim().fallen());
  std::cout << (mid_walk ? "mid-walk" : "from standing") << ": " << trials << " successors, worst landing "
            << worst * 1000 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(FromStandingAndMidWalk, WalkingEnvelope, ::testing::Values(false, true));

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
