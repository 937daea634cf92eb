// Walking on the flat floor (config/worlds/flat.yaml) with the controller hosted in the simulator:
// 10 steps forward, 4 sideways, then a 90 degree turn in place. Every sole lands within 2 cm and
// 3 degrees of its footstep, measured on the simulated sole, and the robot never falls.
#include "walking_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace safe_locomotion::walking_test {
namespace {

constexpr double kMaxPositionError = 0.02;        // [m]
constexpr double kMaxYawError = 3.0 * M_PI / 180;  // [rad]
constexpr double kHalfWidth = 0.1;                 // feet at y = +-0.1 m (urdf/chidori.urdf hip width)
constexpr double kStride = 0.1;                    // forward step: each foot moves twice this [m]

struct Segment {
  const char* name;
  std::vector<sc::Footstep> steps;
};

// n steps forward of `stride` (the last brings the feet side by side) from x0.
std::vector<sc::Footstep> forward(int n, double stride, double x0) {
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < n; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    const double x = x0 + stride * std::min(i + 1, n - 1);
    steps.push_back({leg, sole(x, leg == sc::Leg::kLeft ? kHalfWidth : -kHalfWidth)});
  }
  return steps;
}

// n sideways steps to the left (+y) of `shift` each pair, feet at x.
std::vector<sc::Footstep> sideways(int n, double shift, double x) {
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < n; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kLeft : sc::Leg::kRight;
    const double y = shift * (i / 2 + 1) + (leg == sc::Leg::kLeft ? kHalfWidth : -kHalfWidth);
    steps.push_back({leg, sole(x, y)});
  }
  return steps;
}

// Turning in place about (x, y) by `total` [rad] in steps of 20 degrees (the step envelope's
// max_turn_out), the left foot leading.
std::vector<sc::Footstep> turn(double x, double y, double total) {
  std::vector<sc::Footstep> steps;
  double yaw = 0.0;
  for (int i = 0; yaw < total - 1e-9 || i % 2 == 1; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kLeft : sc::Leg::kRight;
    if (leg == sc::Leg::kLeft) yaw = std::min(total, yaw + M_PI / 9);
    const double side = leg == sc::Leg::kLeft ? kHalfWidth : -kHalfWidth;
    steps.push_back({leg, sole(x - std::sin(yaw) * side, y + std::cos(yaw) * side, 0.0, yaw)});
  }
  return steps;
}

TEST(WalkingFlat, ForwardSidewaysAndTurnLandOnTheFootsteps) {
  WalkingRig rig(scenario::loadScenario("config/worlds/flat.yaml"));
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  ASSERT_FALSE(HasFatalFailure());
  const std::vector<Segment> segments{
      {"10 steps forward", forward(10, kStride, 0.0)},
      {"4 steps sideways", sideways(4, 0.1, kStride * 9)},
      {"turn 90 degrees in place", turn(kStride * 9, 0.2, M_PI / 2)},
  };
  double worst_position = 0.0, worst_yaw = 0.0, worst_estimate = 0.0;
  int landed = 0;
  for (const Segment& segment : segments) {
    ASSERT_TRUE(rig.walk(segment.steps)) << segment.name << ": " << rig.lastOutcome().status.message << " at t=" << rig.sim().time();
    ASSERT_TRUE(rig.runUntil([&] { return rig.controller().atRest(); }, 3.0)) << segment.name << ": no rest";
    const std::vector<Landing>& results = rig.landings();
    ASSERT_EQ(results.size(), segment.steps.size()) << segment.name;
    for (const Landing& r : results) {
      EXPECT_LT(r.error(), kMaxPositionError)
          << segment.name << " step " << r.index << ": landed " << r.truth.translation().transpose()
          << " planned " << r.planned.translation().transpose();
      EXPECT_LT(r.yawError(), kMaxYawError) << segment.name << " step " << r.index;
      worst_position = std::max(worst_position, r.error());
      worst_yaw = std::max(worst_yaw, r.yawError());
      worst_estimate = std::max(worst_estimate, r.estimateError());
      ++landed;
    }
    EXPECT_FALSE(rig.sim().fallen()) << segment.name;
  }
  std::size_t planned = 0;
  for (const Segment& segment : segments) planned += segment.steps.size();
  EXPECT_EQ(landed, static_cast<int>(planned));
  std::cout << "worst sole error over " << landed << " steps: " << worst_position * 1000 << " mm, "
            << worst_yaw * 180 / M_PI << " deg; worst estimate error " << worst_estimate * 1000 << " mm\n";
}

// The estimate (stance-foot anchor, leg kinematics, IMU tilt) against the simulator's truth over a
// 20-step walk: drift of at most 1 cm per metre walked, at the soles and the waist.
TEST(WalkingFlat, StateEstimateDriftsLessThanOneCentimetrePerMetre) {
  WalkingRig rig(scenario::loadScenario("config/worlds/flat.yaml"));
  ASSERT_TRUE(rig.standUp()) << "did not settle to standing";
  ASSERT_FALSE(HasFatalFailure());
  const std::vector<sc::Footstep> steps = forward(20, 0.1, 0.0);
  const Eigen::Vector3d start = rig.sim().linkPose("base_link").translation();
  ASSERT_TRUE(rig.walk(steps)) << rig.lastOutcome().status.message << " at t=" << rig.sim().time();
  rig.sim().run(0.5);
  const double walked = (rig.sim().linkPose("base_link").translation() - start).head<2>().norm();
  ASSERT_GT(walked, 1.7);
  const double base_error = (rig.sim().linkPose("base_link").translation() - rig.host().estimate().base.translation()).norm();
  const double sole_error = std::max(rig.soleEstimateError(sc::Leg::kLeft), rig.soleEstimateError(sc::Leg::kRight));
  EXPECT_LT(sole_error, 0.01 * walked) << "sole drift over " << walked << " m";
  EXPECT_LT(base_error, 0.01 * walked) << "waist drift over " << walked << " m";
  std::cout << "estimate drift over " << walked << " m: soles " << sole_error * 1000 << " mm ("
            << sole_error / walked * 1000 << " mm/m), base " << base_error * 1000 << " mm\n";
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
