// Stepping onto a fixed block as high as the step envelope's max_step_up (0.10 m) and off it again
// (the block built in code on the flat world), with 0.25 m strides onto and off it: no fall, every
// sole lands within 2 cm and 3 degrees of its footstep, on top of the block when the footstep is
// there, measured on the simulated sole. Then the step envelope's lateral successors onto and off
// the block (0.25 m ahead, the longest stride with a height change, at every lateral separation of
// the successor set), and the turned ones at the extremes of lateral separation and turn, from
// standing and in the middle of a walk.
#include "safe_locomotion/planner/footstep_model.hpp"
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kBlockHeight = 0.10;  // [m]

scenario::Scenario blockScenario(double centre_x = 0.45, double length = 0.24) {
  scenario::Scenario scene = scenario::loadScenario("config/worlds/flat.yaml");
  scenario::Material block = scene.materials.at("floor");
  block.name = "block";
  block.label_id = 1;
  scene.materials["block"] = block;
  scenario::Object box;
  box.name = "step_block";
  box.shape = scenario::Shape::kBox;
  // x from 0.33 to 0.57 m: the soles on it (x 0.45 +- 0.11) keep 1 cm from both edges, the soles
  // before and after it (x 0.2 and 0.7) 2 cm.
  box.size = Eigen::Vector3d(length, 0.8, kBlockHeight);
  box.pose.translation() = Eigen::Vector3d(centre_x, 0.0, kBlockHeight / 2);
  box.material = "block";
  box.fixed = true;
  scene.objects.push_back(box);
  return scene;
}

TEST(WalkingBlock, StepsOntoABlockAndOffIt) {
  WalkingRig rig(blockScenario());
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  ASSERT_FALSE(HasFatalFailure());
  const std::vector<sc::Footstep> steps{{sc::Leg::kRight, sole(0.2, -0.1)},
                                        {sc::Leg::kLeft, sole(0.45, 0.1, kBlockHeight)},
                                        {sc::Leg::kRight, sole(0.45, -0.1, kBlockHeight)},
                                        {sc::Leg::kLeft, sole(0.7, 0.1)},
                                        {sc::Leg::kRight, sole(0.7, -0.1)}};
  double highest_sole = 0.0;
  rig.on_tick = [&](const sc::ControllerOutput&) {
    highest_sole = std::max(highest_sole, std::min(rig.sim().linkPose("l_sole").translation().z(),
                                                   rig.sim().linkPose("r_sole").translation().z()));
  };
  ASSERT_TRUE(rig.walk(steps)) << rig.lastOutcome().status.message << " at t=" << rig.sim().time();
  ASSERT_TRUE(rig.runUntil([&] { return rig.controller().atRest(); }, 3.0)) << "no rest";
  const std::vector<Landing>& results = rig.landings();
  ASSERT_EQ(results.size(), steps.size());
  double worst = 0.0;
  for (const Landing& r : results) {
    worst = std::max(worst, r.error());
    EXPECT_LT(r.error(), 0.02) << "step " << r.index << ": landed " << r.truth.translation().transpose()
                               << " planned " << r.planned.translation().transpose();
    EXPECT_LT(r.yawError(), 3.0 * M_PI / 180) << "step " << r.index;
    EXPECT_LT(r.estimateError(), 0.015) << "step " << r.index << ": estimated " << r.estimated.translation().transpose();
  }
  // Both feet stood on the block at once (the lower sole was up there), and the robot is back down.
  EXPECT_GT(highest_sole, kBlockHeight - 0.01);
  EXPECT_NEAR(rig.sim().linkPose("l_sole").translation().z(), 0.0, 0.01);
  EXPECT_NEAR(rig.sim().linkPose("r_sole").translation().z(), 0.0, 0.01);
  EXPECT_FALSE(rig.sim().fallen());
  std::cout << "worst sole error over " << results.size() << " steps: " << worst * 1000 << " mm\n";
}

// (lateral separation [m], from standing): the left foot steps onto the block 0.25 m ahead of the
// right with that separation, the right joins it beside, the left steps off 0.25 m ahead with the
// same separation, the right joins it. From standing the first of them is the walk's first step;
// mid-walk a 0.25 m step of the right foot comes before (the block 0.25 m further).
class BlockSuccessors : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(BlockSuccessors, LandOnAndOffTheBlockWithin2cm) {
  const auto [lateral, from_standing] = GetParam();
  const planner::FootstepModel model = planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const double stride = model.limits.max_stride_with_height;
  ASSERT_GE(lateral, model.limits.min_lateral);
  ASSERT_LE(lateral, model.limits.max_lateral);
  const double approach = from_standing ? 0.0 : stride;
  // The soles on the block (at approach + stride +- 0.11) keep 1 cm from its edges.
  WalkingRig rig(blockScenario(approach + stride));
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  std::vector<sc::Footstep> steps;
  double right_y = -0.1;
  if (!from_standing) steps.push_back({sc::Leg::kRight, sole(approach, right_y)});
  const double on = approach + stride, off = on + stride;
  const double left_on = right_y + lateral, right_on = left_on - model.nominal_separation;
  const double left_off = right_on + lateral, right_off = left_off - model.nominal_separation;
  steps.push_back({sc::Leg::kLeft, sole(on, left_on, kBlockHeight)});
  steps.push_back({sc::Leg::kRight, sole(on, right_on, kBlockHeight)});
  steps.push_back({sc::Leg::kLeft, sole(off, left_off)});
  steps.push_back({sc::Leg::kRight, sole(off, right_off)});
  const Eigen::Isometry3d odom_from_map = rig.odomFromMap();
  for (sc::Footstep& step : steps) step.sole = odom_from_map * step.sole;
  ASSERT_TRUE(rig.walk(steps)) << rig.lastOutcome().status.message << " at t=" << rig.sim().time();
  ASSERT_EQ(rig.landings().size(), steps.size());
  double worst = 0.0;
  for (const Landing& l : rig.landings()) {
    worst = std::max(worst, l.relativeError());
    EXPECT_LT(l.relativeError(), 0.02) << "step " << l.index << ": landed " << l.truth.translation().transpose()
                                       << " planned " << l.planned.translation().transpose();
  }
  EXPECT_FALSE(rig.sim().fallen());
  std::cout << (from_standing ? "from standing" : "mid-walk") << ", lateral " << lateral << " m: worst landing "
            << worst * 1000 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(LateralSuccessors, BlockSuccessors,
                         ::testing::Combine(::testing::Values(0.16, 0.20, 0.24, 0.28), ::testing::Bool()));

// A turned successor up onto the block or down off it: the left foot steps 0.25 m ahead of the
// right (the longest stride with a height change) at the successor's separation and turn. Up: the
// right then joins on the block at heading 0 and both step down straight. Down: both step up
// straight, the left steps down turned, the right joins on the floor. The block's edges lie between
// the soles (at least 7 mm from each: a 20 deg turned sole is 0.25 m long along x).
struct TurnedStep {
  double lateral;  // [m]
  double turn;     // outward [rad]
  bool up;
  bool from_standing;
};

std::ostream& operator<<(std::ostream& out, const TurnedStep& t) {
  return out << (t.up ? "up" : "down") << ", lateral " << t.lateral << " m, turn " << t.turn * 180 / M_PI << " deg, "
             << (t.from_standing ? "from standing" : "mid-walk");
}

constexpr double kHalfLength = 0.11, kHalfWidth = 0.065;  // config/chidori_footsteps.yaml's sole [m]

double halfExtentX(double yaw) { return kHalfLength * std::cos(yaw) + kHalfWidth * std::abs(std::sin(yaw)); }

planner::FootPose2D pose2d(const Eigen::Isometry3d& sole) {
  return {sole.translation().x(), sole.translation().y(), yawOf(sole)};
}

// The successors at the longest stride with a height change (the only stride that puts one sole
// on a block ahead and the other off it), turned: the extremes of lateral separation and turn;
// WALKING_BLOCK_FULL=1 (scripts/soak) all of them.
std::vector<TurnedStep> turnedSteps() {
  const planner::FootstepModel model = planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const char* full_env = std::getenv("WALKING_BLOCK_FULL");
  const bool full = full_env && std::string(full_env) == "1";
  std::set<double> laterals, turns;
  for (const planner::StepOffset& s : model.successors) {
    laterals.insert(s.lateral);
    turns.insert(s.turn);
  }
  std::vector<TurnedStep> steps;
  for (const planner::StepOffset& s : model.successors) {
    const bool extreme = (s.lateral == *laterals.begin() || s.lateral == *laterals.rbegin()) &&
                         (s.turn == *turns.begin() || s.turn == *turns.rbegin());
    if (std::abs(s.dx - model.limits.max_stride_with_height) > 1e-9 || s.turn == 0.0 || !(full || extreme)) continue;
    for (const bool up : {true, false})
      for (const bool from_standing : {true, false}) steps.push_back({s.lateral, s.turn, up, from_standing});
  }
  return steps;
}

class TurnedBlockSuccessors : public ::testing::TestWithParam<TurnedStep> {};

TEST_P(TurnedBlockSuccessors, LandOnOrOffTheBlockWithin2cm) {
  const TurnedStep t = GetParam();
  const planner::FootstepModel model = planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const double stride = model.limits.max_stride_with_height, separation = model.nominal_separation;
  const double approach = t.from_standing ? 0.0 : stride, right_y = -0.1, on = approach + stride;
  std::vector<sc::Footstep> steps;
  if (!t.from_standing) steps.push_back({sc::Leg::kRight, sole(approach, right_y)});
  double block_start = 0.0, block_end = 0.0;
  if (t.up) {
    const Eigen::Isometry3d left_on = sole(on, right_y + t.lateral, kBlockHeight, t.turn);
    const Eigen::Isometry3d right_on = sole(on + 0.05, right_y + t.lateral - separation, kBlockHeight);
    const Eigen::Isometry3d left_off = sole(on + 0.05 + stride, right_y + t.lateral);
    steps.insert(steps.end(), {{sc::Leg::kLeft, left_on}, {sc::Leg::kRight, right_on}, {sc::Leg::kLeft, left_off},
                               {sc::Leg::kRight, sole(on + 0.05 + stride, right_y + t.lateral - separation)}});
    block_start = 0.5 * (approach + kHalfLength + on - halfExtentX(t.turn));
    block_end = 0.5 * (on + 0.05 + kHalfLength + on + 0.05 + stride - kHalfLength);
  } else {
    const Eigen::Isometry3d left_off = sole(on + stride, right_y + t.lateral, 0.0, t.turn);
    steps.insert(steps.end(), {{sc::Leg::kLeft, sole(on, right_y + separation, kBlockHeight)},
                               {sc::Leg::kRight, sole(on, right_y, kBlockHeight)},
                               {sc::Leg::kLeft, left_off},
                               {sc::Leg::kRight, sole(on + stride + 0.05, right_y + t.lateral - separation)}});
    block_start = 0.5 * (approach + kHalfLength + on - kHalfLength);
    block_end = 0.5 * (on + kHalfLength + on + stride - halfExtentX(t.turn));
  }
  // Every step inside the envelope; the soles on the block and off it clear of its edges by 7 mm.
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const sc::Footstep& stance = steps[i - 1];
    EXPECT_TRUE(planner::withinStepLimits(model, pose2d(stance.sole), pose2d(steps[i].sole), steps[i].leg)) << "step " << i;
  }
  for (const sc::Footstep& step : steps) {
    const double x = step.sole.translation().x(), extent = halfExtentX(yawOf(step.sole));
    const bool on_block = step.sole.translation().z() > 0.0;
    if (on_block) EXPECT_TRUE(x - extent >= block_start + 0.007 && x + extent <= block_end - 0.007) << x;
    else EXPECT_TRUE(x + extent <= block_start - 0.007 || x - extent >= block_end + 0.007) << x;
  }
  ASSERT_FALSE(HasFailure()) << "the trial's geometry";
  WalkingRig rig(blockScenario(0.5 * (block_start + block_end), block_end - block_start));
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  const Eigen::Isometry3d odom_from_map = rig.odomFromMap();
  for (sc::Footstep& step : steps) step.sole = odom_from_map * step.sole;
  ASSERT_TRUE(rig.walk(steps)) << rig.lastOutcome().status.message << " at t=" << rig.sim().time();
  ASSERT_EQ(rig.landings().size(), steps.size());
  double worst = 0.0, worst_yaw = 0.0;
  for (const Landing& l : rig.landings()) {
    worst = std::max(worst, l.relativeError());
    worst_yaw = std::max(worst_yaw, l.yawError());
    EXPECT_LT(l.relativeError(), 0.02) << "step " << l.index << ": landed " << l.truth.translation().transpose()
                                       << " planned " << l.planned.translation().transpose();
    EXPECT_LT(l.yawError(), 3.0 * M_PI / 180) << "step " << l.index;
  }
  EXPECT_FALSE(rig.sim().fallen());
  std::cout << t << ": worst landing " << worst * 1000 << " mm, " << worst_yaw * 180 / M_PI << " deg\n";
}

INSTANTIATE_TEST_SUITE_P(TurnedSuccessors, TurnedBlockSuccessors, ::testing::ValuesIn(turnedSteps()));

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
