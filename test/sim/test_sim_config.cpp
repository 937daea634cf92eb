// The shipped YAML files load and say what the defaults say; typos, wrong types and out-of-range
// values are errors that name the key, and leave the configuration unchanged.
#include "safe_locomotion/sim/sim_config.hpp"
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace safe_locomotion::sim {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SimConfig, ShippedFilesMatchTheDefaults) {
  SimConfig loaded;
  robot::loadRobotHardware("config/chidori_robot.yaml", loaded.robot);
  loadSimConfig("config/chidori_sim.yaml", loaded);
  const SimConfig d;
  EXPECT_EQ(loaded.time_step, d.time_step);
  EXPECT_EQ(loaded.solver, d.solver);
  EXPECT_EQ(loaded.iterations, d.iterations);
  EXPECT_EQ(loaded.servo_gain, d.servo_gain);
  EXPECT_EQ(loaded.universal_joints, d.universal_joints);
  EXPECT_EQ(loaded.over_relaxation, d.over_relaxation);
  EXPECT_EQ(loaded.contact_surface_layer, d.contact_surface_layer);
  EXPECT_EQ(loaded.contact_reduction, d.contact_reduction);
  EXPECT_EQ(loaded.camera_latency, d.camera_latency);
  EXPECT_EQ(loaded.fall_tilt, d.fall_tilt);
  EXPECT_EQ(loaded.gyro_noise, d.gyro_noise);
  EXPECT_EQ(loaded.accel_noise, d.accel_noise);
  EXPECT_EQ(loaded.gyro_bias, d.gyro_bias);
  EXPECT_EQ(loaded.accel_bias, d.accel_bias);
  EXPECT_EQ(loaded.force_noise, d.force_noise);
  EXPECT_EQ(loaded.torque_noise, d.torque_noise);
  EXPECT_EQ(loaded.force_bias, d.force_bias);
  EXPECT_EQ(loaded.torque_bias, d.torque_bias);
  EXPECT_EQ(loaded.force_dropout_sensor, d.force_dropout_sensor);
  EXPECT_EQ(loaded.force_dropout_start, d.force_dropout_start);
  EXPECT_EQ(loaded.force_dropout_duration, d.force_dropout_duration);
  EXPECT_EQ(loaded.body_contacts, d.body_contacts);
  EXPECT_EQ(loaded.self_collision, d.self_collision);
  EXPECT_EQ(loaded.body_contact_stiffness, d.body_contact_stiffness);
  EXPECT_EQ(loaded.body_contact_damping, d.body_contact_damping);
  EXPECT_EQ(loaded.body_contact_friction, d.body_contact_friction);
  EXPECT_EQ(loaded.foot_clearance, d.foot_clearance);
  EXPECT_EQ(loaded.seed, d.seed);
  EXPECT_EQ(loaded.robot.sole.grid_x, d.robot.sole.grid_x);
  EXPECT_EQ(loaded.robot.sole.rubber_stiffness, d.robot.sole.rubber_stiffness);
  EXPECT_EQ(loaded.robot.leg_compliance.stiffness, d.robot.leg_compliance.stiffness);
  EXPECT_EQ(loaded.robot.initial_posture, d.robot.initial_posture);
  ASSERT_EQ(loaded.robot.force_sensors.size(), 2u);
  EXPECT_EQ(loaded.robot.force_sensors[1].frame, "r_ankle_ft");
  ASSERT_EQ(loaded.robot.cameras.size(), 2u);
  EXPECT_EQ(loaded.robot.cameras[0].width, 320);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(loaded.robot.cameras[i].depth_noise, d.robot.cameras[i].depth_noise);
    EXPECT_EQ(loaded.robot.cameras[i].depth_max_incidence, d.robot.cameras[i].depth_max_incidence);
    EXPECT_EQ(loaded.robot.cameras[i].depth_baseline, d.robot.cameras[i].depth_baseline);
    EXPECT_EQ(loaded.robot.cameras[i].depth_edge_jump, d.robot.cameras[i].depth_edge_jump);
  }
  EXPECT_GE(loaded.iterations, 15);  // fewer fail the standing and stiffness accuracy tests
}

TEST(SimConfig, OverridesApply) {
  SimConfig c;
  loadSimConfig(
      writeTemp("override.yaml", "time_step: 0.0005\ncameras:\n  camera_front: {width: 160, height: 128}\n"), c);
  EXPECT_EQ(c.time_step, 0.0005);
  EXPECT_EQ(c.robot.cameras[1].width, 160);
  EXPECT_EQ(c.robot.cameras[0].width, 320);
}

TEST(SimConfig, BadFilesAreErrorsAndChangeNothing) {
  const struct {
    const char* name;
    const char* yaml;
    const char* key;  // the error names it
  } cases[] = {
      {"typo", "time_stepp: 0.001\n", "time_stepp"},
      {"wrong_type", "iterations: many\n", "iterations"},
      {"negative_step", "time_step: -1\n", "time_step"},
      {"bad_solver", "solver: magic\n", "solver"},
      {"unknown_camera", "cameras:\n  camera_side: {width: 10}\n", "camera_side"},
      {"nan", "gravity: .nan\n", "gravity"},
      {"yaml_syntax", "time_step: [0.001\n", "YAML"},
      {"over_relaxation_2", "over_relaxation: 2.0\n", "over_relaxation"},
      {"negative_surface_layer", "contact_surface_layer: -0.001\n", "contact_surface_layer"},
      {"negative_latency", "camera_latency: -0.05\n", "camera_latency"},
      {"reduction_not_bool", "contact_reduction: sometimes\n", "contact_reduction"},
      {"negative_force_noise", "force_noise: -0.1\n", "force_noise"},
      {"nan_gyro_bias", "gyro_bias: .nan\n", "gyro_bias"},
      {"unknown_dropout_sensor", "force_dropout_sensor: lfsensr\n", "force_dropout_sensor"},
      {"negative_dropout", "force_dropout_duration: -1\n", "force_dropout_duration"},
      {"zero_body_stiffness", "body_contact_stiffness: 0\n", "body_contact_stiffness"},
      {"huge_foot_clearance", "foot_clearance: 0.5\n", "foot_clearance"},
  };
  for (const auto& c : cases) {
    SimConfig config;
    const SimConfig before = config;
    try {
      loadSimConfig(writeTemp(std::string(c.name) + ".yaml", c.yaml), config);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << c.name << ": " << e.what();
    }
    EXPECT_EQ(config.time_step, before.time_step) << c.name;
    EXPECT_EQ(config.solver, before.solver) << c.name;
    EXPECT_EQ(config.iterations, before.iterations) << c.name;
  }
  SimConfig config;
  EXPECT_THROW(loadSimConfig("no/such/file.yaml", config), ConfigError);
  EXPECT_THROW(robot::loadRobotHardware(writeTemp("robot_bad.yaml", "sole: {grid_x: two}\n"), config.robot), ConfigError);
  EXPECT_THROW(robot::loadRobotHardware(writeTemp("robot_bad2.yaml", "force_sensors: [{name: x}]\n"), config.robot),
               ConfigError);
}

TEST(Simulator, InconsistentInputsAreRejected) {
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  scenario::Scenario scene = test::flatScenario();
  scene.objects.push_back(test::box("b", "unobtainium", {0.1, 0.1, 0.1}, {1, 0, 0.05}));
  EXPECT_THROW(Simulator(model, test::quietConfig(), scene), ConfigError);

  SimConfig bad_frame = test::quietConfig();
  bad_frame.robot.force_sensors[0].frame = "l_nowhere";
  EXPECT_THROW(Simulator(model, bad_frame, test::flatScenario()), ConfigError);
  SimConfig bad_joint = test::quietConfig();
  bad_joint.robot.force_sensors[0].joint = "l_knee_joint";  // movable: not a sensor joint
  EXPECT_THROW(Simulator(model, bad_joint, test::flatScenario()), ConfigError);
  SimConfig bad_posture = test::quietConfig();
  bad_posture.robot.initial_posture["l_elbow_joint"] = 0.3;  // fixed joint
  EXPECT_THROW(Simulator(model, bad_posture, test::flatScenario()), ConfigError);

  Simulator sim(model, test::quietConfig(), test::flatScenario());
  const Eigen::VectorXd before = sim.jointReferences();
  EXPECT_THROW(sim.setJointReferences(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  Eigen::VectorXd nan_ref = before;
  nan_ref[0] = std::nan("");
  EXPECT_THROW(sim.setJointReferences(nan_ref), std::invalid_argument);
  EXPECT_FALSE(sim.setJointReference("l_knee_joint", std::nan("")));
  EXPECT_FALSE(sim.setJointReference("no_joint", 0.1));
  EXPECT_EQ(sim.jointReferences(), before);
  // A failed reset keeps the old world running.
  scenario::Scenario broken = test::flatScenario();
  broken.floor.material = "missing";
  EXPECT_THROW(sim.reset(broken, 5), ConfigError);
  EXPECT_EQ(sim.scenario().name, "test_flat");
  EXPECT_EQ(sim.config().seed, test::quietConfig().seed);
  sim.run(0.01);
  EXPECT_FALSE(sim.fallen());
  EXPECT_THROW(sim.linkPose("no_link"), std::out_of_range);
  EXPECT_THROW(sim.objectPose("no_object"), std::out_of_range);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
