// A walk whose swing shin would pass through a tall bar (a fixed box from 0.15 to 0.45 m high across
// the left leg's path; the foot swings under it): with whole-body contact the shin hits the bar, the
// contact is reported with a real force, and the shin does not pass through.
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kBarRear = 0.20;  // the bar's rear face [m]: 7 cm ahead of the standing left knee
constexpr double kBarDepth = 0.04;

scenario::Scenario barScenario() {
  scenario::Scenario scene = scenario::loadScenario("config/worlds/flat.yaml");
  scenario::Object bar;
  bar.name = "shin_bar";
  bar.shape = scenario::Shape::kBox;
  bar.size = Eigen::Vector3d(kBarDepth, 0.12, 0.30);
  bar.pose.translation() = Eigen::Vector3d(kBarRear + 0.5 * kBarDepth, 0.1, 0.15 + 0.5 * 0.30);
  bar.material = "floor";
  bar.fixed = true;
  scene.objects.push_back(bar);
  return scene;
}

TEST(WalkingBodyContact, SwingShinHitsATallBarAndTheContactIsReported) {
  WalkingRig rig(barScenario());
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  ASSERT_TRUE(rig.sim().bodyContacts().empty())
      << "the bar must be clear of the standing robot: " << rig.sim().bodyContacts().front().link << " touches "
      << rig.sim().bodyContacts().front().object;
  // The left foot steps 0.25 m forward, under the bar: its shin sweeps through where the bar is.
  const std::vector<sc::Footstep> steps{{sc::Leg::kLeft, sole(0.25, 0.1)}, {sc::Leg::kRight, sole(0.25, -0.1)}};
  double worst_force = 0.0;
  double shin_front = -1.0;  // the left shank's farthest x at the bar's height
  std::string link;
  rig.on_tick = [&](const sc::ControllerOutput&) {
    for (const sim::BodyContact& c : rig.sim().bodyContacts()) {
      if (c.object != "shin_bar") continue;
      if (c.force.norm() > worst_force) worst_force = c.force.norm(), link = c.link;
    }
    // The shank's axis (its box centre line) at the bar's lowest point, 0.15 m above the floor.
    const Eigen::Isometry3d shank = rig.sim().linkPose("l_shank_link");
    const Eigen::Vector3d knee = shank.translation();
    const Eigen::Vector3d ankle = shank * Eigen::Vector3d(0.0, 0.0, -0.3);
    if (knee.z() > 0.15 && ankle.z() < 0.15) {
      const double s = (knee.z() - 0.15) / (knee.z() - ankle.z());
      shin_front = std::max(shin_front, knee.x() + s * (ankle.x() - knee.x()));
    }
  };
  rig.walk(steps, 15.0);  // the walk itself may fail: the bar stops the leg
  std::cout << "strongest contact with the bar: " << link << " " << worst_force << " N; the shank's axis reached x = "
            << shin_front << " m; onsets " << rig.sim().bodyContactOnsets() << "; walk: "
            << rig.lastOutcome().status.message << "\n";
  EXPECT_GT(worst_force, 50.0) << "no real contact with the bar reported";
  EXPECT_TRUE(link == "l_shank_link" || link == "l_ankle_pitch_link" || link == "l_ankle_roll_link" || link == "l_thigh_link")
      << "the left leg's shin region should touch it, not " << link;
  EXPECT_GE(rig.sim().bodyContactOnsets(), 1u);
  // Passing through would carry the shank's axis beyond the bar's front face; the shank's own front
  // face (5 cm ahead of its axis) stops at the bar's rear face, give or take the contact's compression.
  EXPECT_LT(shin_front, kBarRear + kBarDepth) << "the shin passed through the bar";
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
