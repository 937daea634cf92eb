// The one robot description: urdf/chidori.urdf parsed once with config/chidori_robot.yaml; every
// frame the hardware names must exist, else a clear error.
#include "safe_locomotion/robot/robot_description.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace safe_locomotion::robot {
namespace {

TEST(RobotDescription, ChidoriFromItsUrdfAndYaml) {
  const RobotDescription d = loadRobotDescription("urdf/chidori.urdf", "config/chidori_robot.yaml");
  EXPECT_NEAR(d.mass(), 67.0, 0.05);
  EXPECT_EQ(d.forceSensor(Leg::kLeft).sole_frame, "l_sole");
  EXPECT_EQ(d.forceSensor(Leg::kRight).frame, "r_ankle_ft");
  EXPECT_NEAR(d.hardware.sole.size().x(), 0.22, 1e-12);
  // Rubber 3.0e5 in series with the leg's 3.834e4 N/m (config/chidori_robot.yaml).
  EXPECT_NEAR(d.legStiffness(), 1.0 / (1.0 / 3.0e5 + 1.0 / 3.834e4), 1.0);
  // The F/T sensor sits above the sole (fixed joints of the URDF).
  const Eigen::Isometry3d sensor_in_sole = d.fixedTransform("l_sole", "l_ankle_ft");
  EXPECT_GT(sensor_in_sole.translation().z(), 0.0);
  EXPECT_NEAR(sensor_in_sole.translation().head<2>().norm(), 0.0, 0.05);
}

TEST(RobotDescription, MissingFramesAreNamed) {
  const RobotModel model = RobotModel::fromFile("urdf/chidori.urdf");
  const struct { void (*change)(RobotHardware&); const char* expected; } cases[] = {
      {[](RobotHardware& h) { h.imu_frame = "no_imu"; }, "imu_frame 'no_imu'"},
      {[](RobotHardware& h) { h.force_sensors[0].sole_frame = "foot"; }, "sole_frame 'foot'"},
      {[](RobotHardware& h) { h.force_sensors[1].joint = "r_nothing"; }, "joint 'r_nothing'"},
      {[](RobotHardware& h) { h.cameras[0].frame = "nowhere"; }, "frame 'nowhere'"},
      {[](RobotHardware& h) { h.initial_posture["l_wrist"] = 0.1; }, "'l_wrist'"},
      {[](RobotHardware& h) { h.force_sensors.pop_back(); }, "two"},
      {[](RobotHardware& h) { h.sole.length = -1.0; }, "sole.length"},
  };
  for (const auto& c : cases) {
    RobotHardware h;
    c.change(h);
    try {
      makeRobotDescription(model, h);
      ADD_FAILURE() << "accepted; expected an error with " << c.expected;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(RobotDescription, BadFilesAreErrors) {
  EXPECT_THROW(loadRobotDescription("/nonexistent.urdf", ""), RobotModelError);
  std::ofstream("/tmp/robot_bad_key.yaml") << "sole:\n  lenght: 0.2\n";
  try {
    loadRobotDescription("urdf/chidori.urdf", "/tmp/robot_bad_key.yaml");
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: 'sole.lenght': unknown key"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safe_locomotion::robot

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
