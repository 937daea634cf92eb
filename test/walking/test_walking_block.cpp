// Stepping onto a fixed block as high as the step envelope's max_step_up (0.10 m) and off it again
// (the block built in code on the flat world), with 0.25 m strides onto and off it: no fall, every
// sole lands within 2 cm and 3 degrees of its footstep, on top of the block when the footstep is
// there, measured on the simulated sole.
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kBlockHeight = 0.10;  // [m]

scenario::Scenario blockScenario() {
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
  box.size = Eigen::Vector3d(0.24, 0.8, kBlockHeight);
  box.pose.translation() = Eigen::Vector3d(0.45, 0.0, kBlockHeight / 2);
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

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
