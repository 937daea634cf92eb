// Objects that are not fixed behave as such: pushed off-centre they slide or tip, and a plank
// balanced on a support tips under a sole. Fixed objects stay where the scenario puts them.
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::sim {
namespace {

double tiltOf(const Eigen::Isometry3d& pose) { return std::acos(std::clamp(pose.linear()(2, 2), -1.0, 1.0)); }

struct PushCase {
  const char* name;
  Eigen::Vector3d size;  // box [m]
  double mass;           // [kg]
  double force;          // horizontal push along +x [N]
  double push_height;    // above the floor [m]
  bool expect_tip;       // else expect a slide
};

std::ostream& operator<<(std::ostream& os, const PushCase& c) { return os << c.name; }

class Push : public ::testing::TestWithParam<PushCase> {};

TEST_P(Push, FreeBoxSlidesOrTipsFixedBoxStays) {
  const PushCase& c = GetParam();
  scenario::Scenario scene = test::flatScenario();
  scene.materials["wood"] = test::material("wood", 4, 2e5, 1e3, 0.5);
  const Eigen::Vector3d centre(1.0, 0.5, 0.5 * c.size.z());
  scene.objects.push_back(test::box("free_box", "wood", c.size, centre, false, c.mass));
  scene.objects.push_back(test::box("fixed_box", "wood", c.size, centre + Eigen::Vector3d(0, -1.0, 0)));
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), scene);
  sim.run(0.3);  // settle on the floor
  const Eigen::Isometry3d free_start = sim.objectPose("free_box");
  EXPECT_LT(std::abs(free_start.translation().z() - centre.z()), 2e-3) << c.name << ": rests on the floor";

  // Off-centre push: at the given height and 3 cm to the side of the centre line.
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d at =
        sim.objectPose("free_box") * Eigen::Vector3d(-0.5 * c.size.x(), 0.03, c.push_height - 0.5 * c.size.z());
    ASSERT_TRUE(sim.applyObjectForce("free_box", {c.force, 0, 0}, at)) << c.name;
    EXPECT_FALSE(sim.applyObjectForce("fixed_box", {c.force, 0, 0}, at)) << c.name << ": fixed objects take no force";
    sim.step();
  }
  sim.run(1.0);
  const Eigen::Isometry3d free_end = sim.objectPose("free_box");
  const double moved = (free_end.translation() - free_start.translation()).head<2>().norm();
  if (c.expect_tip) {
    EXPECT_GT(tiltOf(free_end), 0.5) << c.name << ": should tip";
  } else {
    EXPECT_GT(moved, 0.05) << c.name << ": should slide";
    EXPECT_LT(tiltOf(free_end), 0.1) << c.name << ": should slide, not tip";
  }
  EXPECT_EQ(sim.objectPose("fixed_box").translation(), centre + Eigen::Vector3d(0, -1.0, 0)) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Boxes, Push,
                         ::testing::Values(
                             // Tipping needs F h > m g w/2 = 2.9 N, sliding F > mu m g = 11.8 N.
                             PushCase{"tall_box_tips", {0.12, 0.12, 0.4}, 2.4, 8.0, 0.38, true},
                             // Low and wide: slides at F > 14.7 N, would tip only at F > 88 N.
                             PushCase{"flat_box_slides", {0.3, 0.3, 0.1}, 3.0, 30.0, 0.05, false}),
                         [](const auto& info) { return std::string(info.param.name); });

// A plank balanced on a narrow support is an unstable foothold: pressed at one end by the sole it
// tips; the same plank fixed holds and pushes back.
TEST(UnfixedFoothold, PlankTipsUnderTheSole) {
  for (const bool fixed : {false, true}) {
    SimConfig config = test::quietConfig();
    config.start_clearance = 0.05;  // robot in a rig, soles above the plank
    config.robot.initial_posture["l_hip_pitch_joint"] = -0.5;
    config.robot.initial_posture["l_knee_joint"] = 1.0;
    config.robot.initial_posture["l_ankle_pitch_joint"] = -0.5;
    scenario::Scenario scene = test::flatScenario();
    scene.materials["plank"] = test::material("plank", 6, 2e5, 1e3, 0.8);
    const double sole_x = 0.02;  // l_sole x at start, urdf/chidori.urdf
    const double centre_x = sole_x + 0.25;
    scene.objects.push_back(test::box("support", "plank", {0.05, 0.20, 0.05}, {centre_x, 0.14, 0.025}));
    scene.objects.push_back(test::box("plank", "plank", {0.60, 0.20, 0.02}, {centre_x, 0.14, 0.06}, fixed, 2.0));
    Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, scene);
    sim.setBaseFixed(true);
    sim.run(0.3);
    const Eigen::Isometry3d start = sim.objectPose("plank");
    ASSERT_LT(tiltOf(start), 0.01) << "fixed=" << fixed << ": the plank must start balanced, tilt " << tiltOf(start)
                                   << " at " << start.translation().transpose();
    // Lower the left ankle 4 cm: 1.3 cm past first contact with the plank.
    const double theta = std::acos((0.6 * std::cos(0.5) + 0.04) / 0.6);
    for (int i = 0; i <= 100; ++i) {
      const double q = -0.5 + (-theta + 0.5) * i / 100.0;
      sim.setJointReference("l_hip_pitch_joint", q);
      sim.setJointReference("l_knee_joint", -2 * q);
      sim.setJointReference("l_ankle_pitch_joint", q);
      sim.run(0.01);
    }
    sim.run(0.5);
    const double tilt = tiltOf(sim.objectPose("plank"));
    const double force = sim.state().wrenches[0].force.z();
    if (fixed) {
      EXPECT_LT(tilt, 1e-6) << "a fixed plank never moves";
      EXPECT_GT(force, 100.0) << "a fixed plank carries the sole";
    } else {
      EXPECT_GT(tilt, 0.08) << "a free plank tips under an off-centre sole";
      EXPECT_LT(force, 60.0) << "a tipped plank gives way";
    }
  }
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
