// Walking plans through the robot's own legs (urdf/chidori.urdf): with the default COG height every
// tick of flat walking, stepping up and down a 0.08 m block, stepping down 0.10 m and turning 90
// degrees in place has an exact, in-limit IK solution. Runs in the package root.
#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/gait_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

// Feet at +-0.1 m: n forward steps of `stride`, closing with the feet side by side.
std::vector<sc::Footstep> forward(int n, double stride) {
  std::vector<sc::Footstep> steps;
  for (int i = 0; i <= n; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    steps.push_back({leg, sole(stride * std::min(i + 1, n), leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  return steps;
}

// Turning in place about (x, 0) by `total` in steps of 30 degrees, at height z.
void appendTurn(std::vector<sc::Footstep>& steps, double x, double z, double total) {
  double yaw = 0.0;
  for (int i = 0; yaw < total - 1e-9 || i % 2 == 1; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kLeft : sc::Leg::kRight;
    if (leg == sc::Leg::kLeft) yaw = std::min(total, yaw + M_PI / 6);
    const double side = leg == sc::Leg::kLeft ? 0.1 : -0.1;
    steps.push_back({leg, sole(x - std::sin(yaw) * side, std::cos(yaw) * side, z, yaw)});
  }
}

}  // namespace

TEST(WalkingIk, WaistIsPlacedSoThatTheCogFollowsTheTarget) {
  sc::BodyTarget t;
  t.cog << 0.4, -0.2, 0.7;
  t.waist_yaw = 0.6;
  const Eigen::Vector3d cog_in_waist(0.01, 0.0, -0.02);
  const Eigen::Isometry3d waist = sc::waistPose(t, cog_in_waist);
  EXPECT_LT((waist * cog_in_waist - t.cog).norm(), 1e-12);
  EXPECT_NEAR(sc::yawOf(waist), 0.6, 1e-12);
  EXPECT_NEAR(waist.linear()(2, 2), 1.0, 1e-12);  // upright
}

TEST(WalkingIk, EveryTickOfTheTestWalksHasAnInLimitSolution) {
  sc::BodyModel body;
  body.legs = {sc::legGeometryFromUrdf("urdf/chidori.urdf", sc::Leg::kLeft),
               sc::legGeometryFromUrdf("urdf/chidori.urdf", sc::Leg::kRight)};
  std::vector<sc::Footstep> turn{{sc::Leg::kRight, sole(0.25, -0.1, -0.1)}, {sc::Leg::kLeft, sole(0.25, 0.1, -0.1)}};
  appendTurn(turn, 0.25, -0.1, M_PI / 2);
  struct Case { const char* name; std::vector<sc::Footstep> steps; };
  const std::vector<Case> cases{
      {"10 steps of 0.2 m", forward(10, 0.2)},
      {"onto a 0.08 m block and off", {{sc::Leg::kRight, sole(0.2, -0.1)}, {sc::Leg::kLeft, sole(0.45, 0.1, 0.08)},
                                        {sc::Leg::kRight, sole(0.45, -0.1, 0.08)}, {sc::Leg::kLeft, sole(0.7, 0.1)},
                                        {sc::Leg::kRight, sole(0.7, -0.1)}}},
      {"down 0.10 m, then turn 90 degrees", turn},
  };
  for (const Case& c : cases) {
    sc::GaitGenerator generator(sc::PreviewControlParameters{}, sc::GaitParameters{});
    ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), c.steps), "") << c.name;
    std::array<sc::LegJoints, 2> previous{sc::LegJoints::Zero(), sc::LegJoints::Zero()};
    int ticks = 0, failures = 0;
    while (generator.active()) {
      const sc::BodyTarget& t = generator.step();
      const sc::BodyIkResult r = sc::solveBodyIk(t, body, {}, ticks > 0 ? &previous : nullptr);
      ++ticks;
      if (!r.ok() && ++failures <= 3) {
        ADD_FAILURE() << c.name << " t=" << t.time << ": left " << sc::toString(r.legs[0].status) << " "
                      << r.legs[0].message << "; right " << sc::toString(r.legs[1].status) << " " << r.legs[1].message;
      }
      if (ticks > 1) {
        // Joint references are continuous: under 0.05 rad per 5 ms tick (10 rad/s).
        for (std::size_t j = 0; j < 2; ++j)
          EXPECT_LT((r.legs[j].joints - previous[j]).cwiseAbs().maxCoeff(), 0.05) << c.name << " t=" << t.time;
      }
      previous = {r.legs[0].joints, r.legs[1].joints};
    }
    EXPECT_EQ(failures, 0) << c.name << " over " << ticks << " ticks";
    const sc::Footstep& last = c.steps.back();
    EXPECT_LT((generator.current().sole[sc::index(last.leg)].translation() - last.sole.translation()).norm(), 1e-12);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
