// Stance mode in simulation (the quasi-static foothold ascertainment motion): the COG moves onto the
// left foot, the right foot lifts 5 cm, holds 10 s and comes back down, the COG returns between the
// feet. No fall, and the measured ZMP (from the F/T sensors) stays inside the support polygon all the
// time, inside the left sole alone while the right foot is up.
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kLift = 0.05;      // [m]
constexpr double kHoldTime = 10.0;  // [s]

TEST(Stance, CogOntoOneFootLiftHoldAndReturn) {
  WalkingRig rig(scenario::loadScenario("config/worlds/flat.yaml"));
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  ASSERT_FALSE(HasFatalFailure());
  sc::ControllerHost& host = rig.host();
  const sc::WalkingController& controller = rig.controller();
  const sc::BodyTarget start = controller.output().target;
  const Eigen::Isometry3d left = start.sole[0], right = start.sole[1];

  // Balance checks on every tick from here on.
  double worst_margin = 1.0;
  int invalid_ticks = 0;
  bool right_lifted = false;
  double worst_single_margin = 1.0;
  rig.on_tick = [&](const sc::ControllerOutput& out) {
    if (!out.balance.valid) {
      ++invalid_ticks;
      return;
    }
    worst_margin = std::min(worst_margin, out.balance.margin);
    if (right_lifted) {
      const auto corners = sc::soleCorners(rig.sim().linkPose("l_sole"), Eigen::Vector2d(0.22, 0.13));
      const double m = sc::signedDistance(sc::convexHull({corners.begin(), corners.end()}), out.balance.zmp.head<2>());
      worst_single_margin = std::min(worst_single_margin, m);
    }
  };
  const auto go = [&](const sc::StanceTarget& target, const char* what, double timeout) {
    const Outcome status = host.stance(target);
    ASSERT_TRUE(status.isOk()) << what << ": " << status.message;
    // Converged: the commanded state equals the target (StanceMode's tolerances).
    ASSERT_TRUE(rig.runUntil(
        [&] {
          const sc::BodyTarget& t = controller.output().target;
          const bool cog = (t.cog - target.cog).norm() < 1e-4;
          const bool sole = !target.swing_leg ||
                            (t.sole[sc::index(*target.swing_leg)].translation() - target.swing_sole.translation()).norm() < 1e-4;
          return cog && sole;
        },
        timeout))
        << what << ": fell or did not converge by t=" << rig.sim().time();
  };

  sc::StanceTarget over_left;
  over_left.cog = Eigen::Vector3d(left.translation().x(), left.translation().y(), start.cog.z());
  go(over_left, "COG onto the left foot", 10.0);
  ASSERT_FALSE(HasFatalFailure());
  rig.sim().run(0.5);

  sc::StanceTarget lift = over_left;
  lift.swing_leg = sc::Leg::kRight;
  lift.swing_sole = right;
  lift.swing_sole.translation().z() += kLift;
  right_lifted = true;
  go(lift, "lift the right foot", 10.0);
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_NEAR(rig.sim().linkPose("r_sole").translation().z() - right.translation().z(), kLift, 0.01);
  ASSERT_TRUE(!rig.runUntil([] { return false; }, kHoldTime) && !rig.sim().fallen()) << "fell while holding";
  EXPECT_LT(rig.sim().state().wrenches[1].force.norm(), 30.0) << "the right foot is in the air";

  sc::StanceTarget lower = over_left;
  lower.swing_leg = sc::Leg::kRight;
  lower.swing_sole = right;
  go(lower, "lower the right foot", 10.0);
  ASSERT_FALSE(HasFatalFailure());
  right_lifted = false;
  sc::StanceTarget both = over_left;  // double support again, soles held
  ASSERT_TRUE(host.stance(both).isOk());
  rig.sim().run(0.3);

  sc::StanceTarget back;
  back.cog = start.cog;
  go(back, "COG back between the feet", 10.0);
  ASSERT_FALSE(HasFatalFailure());
  rig.sim().run(0.5);
  EXPECT_TRUE(host.endStance().isOk());
  EXPECT_EQ(controller.mode(), sc::ControllerMode::kStanding);

  EXPECT_FALSE(rig.sim().fallen());
  EXPECT_EQ(invalid_ticks, 0) << "ticks without any foot in contact";
  EXPECT_GT(worst_margin, 0.0) << "measured ZMP left the support polygon [m]";
  EXPECT_GT(worst_single_margin, 0.0) << "measured ZMP left the left sole while the right foot was up [m]";
  EXPECT_LT(rig.sim().linkPose("r_sole").translation().z() - right.translation().z(), 0.005);
  std::cout << "worst ZMP margin: " << worst_margin * 1000 << " mm (support polygon), " << worst_single_margin * 1000
            << " mm (left sole alone)\n";
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
