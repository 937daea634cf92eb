// The one step envelope: read from the planner's footstep model file, mirrored per leg, in the
// stance sole's frame; every limit refuses with its name.
#include "safe_locomotion/common/yaml_reader.hpp"
#include "safe_locomotion/robot/step_envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace safe_locomotion::robot {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

TEST(StepEnvelope, ReadFromTheFootstepModelFile) {
  StepEnvelope e;
  e.max_forward = 9.0;
  loadStepEnvelope("config/chidori_footsteps.yaml", e);
  EXPECT_DOUBLE_EQ(e.max_forward, 0.30);
  EXPECT_DOUBLE_EQ(e.max_backward, 0.15);
  EXPECT_DOUBLE_EQ(e.min_lateral, 0.16);
  EXPECT_DOUBLE_EQ(e.max_lateral, 0.32);
  EXPECT_NEAR(e.max_turn_out, 20 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(e.max_step_up, 0.10);
  EXPECT_DOUBLE_EQ(e.max_step_down, 0.10);
  EXPECT_DOUBLE_EQ(e.max_stride_with_height, 0.25);
  EXPECT_DOUBLE_EQ(e.height_change_threshold, 0.02);
}

TEST(StepEnvelope, AStepUpOrDownStridesAtMostMaxStrideWithHeight) {
  StepEnvelope e;
  e.max_stride_with_height = 0.25;
  const Eigen::Isometry3d stance = pose(0.0, 0.1, 0.0, 0.0);
  const auto right = [](double dx, double dz) { return pose(dx, -0.1, dz, 0.0); };
  EXPECT_EQ(checkStep(e, Leg::kRight, stance, right(0.30, 0.02)), "");  // within the threshold: a flat step
  EXPECT_EQ(checkStep(e, Leg::kRight, stance, right(0.25, 0.10)), "");
  EXPECT_EQ(checkStep(e, Leg::kRight, stance, right(-0.15, -0.10)), "");
  EXPECT_NE(checkStep(e, Leg::kRight, stance, right(0.26, 0.05)).find("max_stride_with_height"), std::string::npos);
  EXPECT_NE(checkStep(e, Leg::kRight, stance, right(0.28, -0.04)).find("max_stride_with_height"), std::string::npos);
  EXPECT_TRUE(strideAllowed(e, 0.26, 0.05, 0.02));  // a measured stance's slack
}

TEST(StepEnvelope, EachLimitMirroredPerLegInTheStanceFrame) {
  const StepEnvelope e;
  // The stance sole is rotated 90 deg: "forward" is +y of the world.
  const double yaw = M_PI / 2;
  const Eigen::Isometry3d stance = pose(1.0, 2.0, 0.1, yaw);
  const auto target = [&](Leg swing, double dx, double lateral, double dz, double turn) {
    const double side = swing == Leg::kLeft ? 1.0 : -1.0;
    const Eigen::Vector3d local(dx, side * lateral, dz);
    const Eigen::Vector3d world = stance * local;
    return pose(world.x(), world.y(), world.z(), yaw + side * turn);
  };
  const struct { double dx, lateral, dz, turn; const char* why; } cases[] = {
      {0.0, 0.2, 0.0, 0.0, ""},
      {0.30, 0.2, 0.0, 0.0, ""},
      {0.31, 0.2, 0.0, 0.0, "max_forward"},
      {-0.16, 0.2, 0.0, 0.0, "max_backward"},
      {0.1, 0.15, 0.0, 0.0, "min_lateral"},
      {0.1, 0.33, 0.0, 0.0, "max_lateral"},
      {0.1, 0.2, 0.0, 0.34, ""},
      {0.1, 0.2, 0.0, 0.36, "max_turn_out"},
      {0.1, 0.2, 0.0, -0.36, "max_turn_in"},
      {0.2, 0.2, 0.10, 0.0, ""},
      {0.2, 0.2, 0.11, 0.0, "max_step_up"},
      {0.2, 0.2, -0.11, 0.0, "max_step_down"},
  };
  for (Leg swing : {Leg::kLeft, Leg::kRight}) {
    for (const auto& c : cases) {
      const std::string why = checkStep(e, swing, stance, target(swing, c.dx, c.lateral, c.dz, c.turn));
      if (*c.why == '\0') {
        EXPECT_EQ(why, "") << toString(swing) << " dx " << c.dx << " lateral " << c.lateral;
      } else {
        EXPECT_NE(why.find(c.why), std::string::npos) << toString(swing) << ": '" << why << "', expected " << c.why;
      }
    }
  }
  // The tolerance gives a measured stance its slack.
  EXPECT_EQ(checkStep(e, Leg::kLeft, stance, target(Leg::kLeft, 0.305, 0.2, 0, 0), 0.01), "");
}

TEST(StepEnvelope, BadFilesAreErrorsWithTheLine) {
  std::ofstream("/tmp/envelope_bad.yaml") << "sole: {length: 0.2}\nlimits:\n  max_forwrd: 0.3\n";
  StepEnvelope e;
  try {
    loadStepEnvelope("/tmp/envelope_bad.yaml", e);
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(":3: 'limits.max_forwrd': unknown key"), std::string::npos) << error.what();
  }
  std::ofstream("/tmp/envelope_bad2.yaml") << "limits:\n  min_lateral: 0.4\n";
  EXPECT_THROW(loadStepEnvelope("/tmp/envelope_bad2.yaml", e), ConfigError);
  EXPECT_DOUBLE_EQ(e.min_lateral, 0.16) << "nothing half-applied";
}

}  // namespace
}  // namespace safe_locomotion::robot
