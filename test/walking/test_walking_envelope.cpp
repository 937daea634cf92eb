// The step envelope is what the robot walks: the envelope's corners (its limits) and every step of
// the planner's successor set (config/chidori_footsteps.yaml), from a standing stance and in the
// middle of a walk, on flat ground, land within 2 cm with no fall (test/support/envelope_trials.hpp:
// how a trial is laid out and measured). The test runs the corners and the set's extremes (every
// combination of its smallest and largest dx, lateral and turn, and dx = 0); WALKING_ENVELOPE_FULL=1
// (scripts/soak) runs the corners and all of the set.
#include "envelope_trials.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <set>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kMaxError = 0.02;  // [m]

std::vector<planner::StepOffset> offsetsUnderTest(const planner::FootstepModel& model) {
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
  for (const planner::StepOffset& s : model.successors)
    if (dxs.count(s.dx) && extremes(lateral).count(s.lateral) && extremes(turn).count(s.turn)) chosen.push_back(s);
  return chosen;
}

class WalkingEnvelope : public ::testing::TestWithParam<bool> {};

TEST_P(WalkingEnvelope, EverySuccessorLandsWithin2cm) {
  const bool mid_walk = GetParam();
  const planner::FootstepModel model = planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const std::vector<planner::StepOffset> offsets = offsetsUnderTest(model);
  ASSERT_GT(envelopeCorners(model).size(), 8u);
  WalkingRig rig(envelopeWorld());
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  const EnvelopeTrials result = walkEnvelopeTrials(rig, model, offsets, mid_walk, kMaxError);
  for (const std::string& failure : result.failures) ADD_FAILURE() << failure;
  EXPECT_EQ(result.trials, static_cast<int>(offsets.size()));
  EXPECT_FALSE(rig.sim().fallen());
  std::cout << (mid_walk ? "mid-walk" : "from standing") << ": " << result.trials << " successors, worst landing "
            << result.worst * 1000 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(FromStandingAndMidWalk, WalkingEnvelope, ::testing::Values(false, true));

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
