// The walking controller configuration: the shipped file, defaults, and rejected files.
#include "safe_locomotion/control/walking_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sc = safe_locomotion::control;

TEST(WalkingConfig, ShippedFileLoadsAndBuildsControllers) {
  const sc::WalkingControllerConfig c = sc::loadWalkingControllerConfig("config/walking_controller.yaml");
  EXPECT_EQ(c.preview.dt, 0.001);
  EXPECT_EQ(c.stance.dt, 0.001);
  EXPECT_EQ(c.preview.zmp_weight, 1.0);
  EXPECT_EQ(c.preview.input_weight, 1e-6);
  EXPECT_EQ(c.preview.preview_time, 1.6);
  EXPECT_EQ(c.balance.contact_force_threshold, 50.0);
  EXPECT_EQ(c.ik.max_iterations, 100);
  EXPECT_EQ(sc::validate(c), "");
  // The file restates the library defaults apart from the control period.
  sc::WalkingControllerConfig defaults;
  EXPECT_EQ(c.preview.cog_height, defaults.preview.cog_height);
  EXPECT_EQ(c.gait.step_time, defaults.gait.step_time);
  EXPECT_EQ(c.gait.start_hold_time, defaults.gait.start_hold_time);
  EXPECT_EQ(c.stance.max_linear_velocity, defaults.stance.max_linear_velocity);
  EXPECT_EQ(c.cog_in_waist, defaults.cog_in_waist);
}

TEST(WalkingConfig, AbsentKeysKeepDefaults) {
  const sc::WalkingControllerConfig c = sc::parseWalkingControllerConfig("gait:\n  step_time: 0.8\n");
  EXPECT_EQ(c.gait.step_time, 0.8);
  EXPECT_EQ(c.gait.double_support_ratio, sc::GaitParameters{}.double_support_ratio);
  EXPECT_EQ(c.preview.dt, sc::PreviewControlParameters{}.dt);
  EXPECT_EQ(sc::parseWalkingControllerConfig("").gait.step_time, sc::GaitParameters{}.step_time);
}

TEST(WalkingConfig, BadFilesAreRejectedWithTheKey) {
  struct Case { const char* yaml; const char* expected_in_message; };
  const std::vector<Case> cases{
      {"gait:\n  step_tme: 0.8\n", "gait.step_tme: unknown key"},
      {"gait:\n  step_time: fast\n", "gait.step_time: must be a number"},
      {"gait:\n  step_time: .nan\n", "gait.step_time: must be finite"},
      {"gait:\n  step_time: -1\n", "step_time must be"},
      {"gait:\n  double_support_ratio: 1.5\n", "double_support_ratio"},
      {"preview: 3\n", "preview: must be a map"},
      {"control_period: 0\n", "dt must be"},
      {"cog_in_waist: [0, 0]\n", "cog_in_waist: must be a list of 3 numbers"},
      {"ik:\n  max_iterations: 2.5\n", "ik.max_iterations: must be an integer"},
      {"balance:\n  contact_force_threshold: -5\n", "contact_force_threshold"},
      {"stance: {max_linear_velocity: 0}\n", "max_linear_velocity"},
      {"gait: [1, 2\n", "not valid YAML"},
      {"walk: {}\n", "walk: unknown key"},
      {"landing_feedback: {enabled: maybe}\n", "landing_feedback.enabled: must be true or false"},
      {"landing_feedback: {ramp_time: -0.1}\n", "landing_feedback: ramp_time"},
      {"landing_feedback: {max_offset: 0}\n", "max_offset > 0"},
  };
  for (const Case& c : cases) {
    try {
      sc::parseWalkingControllerConfig(c.yaml, "test.yaml");
      ADD_FAILURE() << c.yaml << ": accepted";
    } catch (const sc::WalkingConfigError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.expected_in_message), std::string::npos) << c.yaml << " -> " << message;
      EXPECT_EQ(message.rfind("test.yaml", 0), 0u) << message;
    }
  }
  EXPECT_THROW(sc::loadWalkingControllerConfig("no/such/walking.yaml"), sc::WalkingConfigError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
