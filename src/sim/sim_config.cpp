// YAML -> SimConfig (common/yaml_reader.hpp: every key optional, unknown keys and wrong types are
// errors with the key path and line).
#include "safe_locomotion/sim/sim_config.hpp"

#include "safe_locomotion/common/yaml_reader.hpp"

#include <utility>

namespace safe_locomotion::sim {

void loadSimConfig(const std::string& path, SimConfig& config) {
  const YamlReader r = YamlReader::fromFile(path);
  const YAML::Node& root = r.root();
  r.expectKeys(root, "", {"time_step", "solver", "iterations", "over_relaxation",
                          "contact_surface_layer", "contact_reduction", "gravity", "joint_erp", "joint_cfm", "servo_gain",
                          "ball_joints", "universal_joints", "stiction_time", "stiction_slip", "body_contacts",
                          "self_collision", "body_contact_stiffness", "body_contact_damping",
                          "body_contact_friction", "foot_clearance",
                          "start_clearance", "fall_waist_height", "fall_tilt", "gyro_noise", "accel_noise",
                          "gyro_bias", "accel_bias", "force_noise", "torque_noise", "force_bias", "torque_bias",
                          "force_dropout_sensor", "force_dropout_start", "force_dropout_duration", "seed", "cameras_enabled", "camera_latency", "cameras"});
  SimConfig c = config;
  r.read(root, "time_step", "", c.time_step);
  r.read(root, "solver", "", c.solver);
  r.read(root, "iterations", "", c.iterations);
  r.read(root, "over_relaxation", "", c.over_relaxation);
  r.read(root, "contact_surface_layer", "", c.contact_surface_layer);
  r.read(root, "contact_reduction", "", c.contact_reduction);
  r.read(root, "gravity", "", c.gravity);
  r.read(root, "joint_erp", "", c.joint_erp);
  r.read(root, "joint_cfm", "", c.joint_cfm);
  r.read(root, "servo_gain", "", c.servo_gain);
  r.read(root, "ball_joints", "", c.ball_joints);
  r.read(root, "stiction_time", "", c.stiction_time);
  r.read(root, "stiction_slip", "", c.stiction_slip);
  r.read(root, "universal_joints", "", c.universal_joints);
  r.read(root, "body_contacts", "", c.body_contacts);
  r.read(root, "self_collision", "", c.self_collision);
  r.read(root, "body_contact_stiffness", "", c.body_contact_stiffness);
  r.read(root, "body_contact_damping", "", c.body_contact_damping);
  r.read(root, "body_contact_friction", "", c.body_contact_friction);
  r.read(root, "foot_clearance", "", c.foot_clearance);
  r.read(root, "start_clearance", "", c.start_clearance);
  r.read(root, "fall_waist_height", "", c.fall_waist_height);
  r.read(root, "fall_tilt", "", c.fall_tilt);
  r.read(root, "gyro_noise", "", c.gyro_noise);
  r.read(root, "accel_noise", "", c.accel_noise);
  r.read(root, "gyro_bias", "", c.gyro_bias);
  r.read(root, "accel_bias", "", c.accel_bias);
  r.read(root, "force_noise", "", c.force_noise);
  r.read(root, "torque_noise", "", c.torque_noise);
  r.read(root, "force_bias", "", c.force_bias);
  r.read(root, "torque_bias", "", c.torque_bias);
  r.read(root, "force_dropout_sensor", "", c.force_dropout_sensor);
  r.read(root, "force_dropout_start", "", c.force_dropout_start);
  r.read(root, "force_dropout_duration", "", c.force_dropout_duration);
  r.read(root, "seed", "", c.seed);
  r.read(root, "cameras_enabled", "", c.cameras_enabled);
  r.read(root, "camera_latency", "", c.camera_latency);
  // Camera settings by name override the robot's camera list (resolution, rate, noise).
  if (const YAML::Node cameras = root["cameras"]) {
    if (!cameras.IsMap()) r.fail(cameras, "cameras", "must be a map camera_name: settings");
    for (const auto& item : cameras) {
      const std::string name = item.first.as<std::string>();
      bool found = false;
      for (CameraConfig& camera : c.robot.cameras) {
        if (camera.name != name) continue;
        robot::readCameraConfig(r, item.second, "cameras." + name, camera);
        found = true;
      }
      if (!found) r.fail(item.first, "cameras." + name, "no such camera on the robot");
    }
  }
  validate(c);
  config = c;
}

void validate(const SimConfig& c) {
  const auto fail = [](const std::string& key, const std::string& why) { throw ConfigError("'" + key + "': " + why); };
  if (!(c.time_step > 0.0 && c.time_step <= 0.01)) fail("time_step", "must be in (0, 0.01] [s]");
  if (c.solver != "quickstep" && c.solver != "world") fail("solver", "must be 'quickstep' or 'world'");
  if (c.iterations < 1 || c.iterations > 10000) fail("iterations", "must be in 1..10000");
  if (!(c.over_relaxation > 0.0 && c.over_relaxation < 2.0)) fail("over_relaxation", "must be in (0, 2)");
  if (!(c.contact_surface_layer >= 0.0 && c.contact_surface_layer < 0.01)) {
    fail("contact_surface_layer", "must be in [0, 0.01) [m]");
  }
  if (!(c.camera_latency >= 0.0 && c.camera_latency <= 1.0)) fail("camera_latency", "must be in [0, 1] [s]");
  if (!(c.gravity >= 0.0)) fail("gravity", "must be >= 0 [m/s^2]");
  if (!(c.joint_erp > 0.0 && c.joint_erp <= 1.0)) fail("joint_erp", "must be in (0, 1]");
  if (!(c.joint_cfm >= 0.0)) fail("joint_cfm", "must be >= 0");
  if (!(c.servo_gain > 0.0)) fail("servo_gain", "must be > 0 [1/s]");
  if (!(c.stiction_time == 0.0 || (c.stiction_time >= 2 * c.time_step && c.stiction_time <= 10.0)))
    fail("stiction_time", "must be 0 (off) or in [2 time_step, 10] [s]");
  if (!(c.stiction_slip > 0.0 && c.stiction_slip <= 0.1)) fail("stiction_slip", "must be in (0, 0.1] [m]");
  if (!(c.start_clearance >= 0.0)) fail("start_clearance", "must be >= 0 [m]");
  if (!(c.body_contact_stiffness > 0.0 && c.body_contact_stiffness < 1e9)) {
    fail("body_contact_stiffness", "must be in (0, 1e9) [N/m]");
  }
  if (!(c.body_contact_damping >= 0.0 && c.body_contact_damping < 1e9)) fail("body_contact_damping", "must be in [0, 1e9) [N s/m]");
  if (!(c.body_contact_friction >= 0.0 && c.body_contact_friction <= 10.0)) fail("body_contact_friction", "must be in [0, 10]");
  if (!(c.foot_clearance >= 0.0 && c.foot_clearance <= 0.1)) fail("foot_clearance", "must be in [0, 0.1] [m]");
  if (!(c.fall_waist_height >= 0.0)) fail("fall_waist_height", "must be >= 0 [m]");
  if (!(c.fall_tilt > 0.0)) fail("fall_tilt", "must be > 0 [rad]");
  for (const auto& [key, value] : {std::pair<const char*, double>{"gyro_noise", c.gyro_noise}, {"accel_noise", c.accel_noise},
                                   {"gyro_bias", c.gyro_bias}, {"accel_bias", c.accel_bias},
                                   {"force_noise", c.force_noise}, {"torque_noise", c.torque_noise},
                                   {"force_bias", c.force_bias}, {"torque_bias", c.torque_bias}}) {
    if (!(value >= 0.0 && value < 1e3)) fail(key, "must be in [0, 1000)");
  }
  if (!(c.force_dropout_start >= 0.0 && c.force_dropout_start < 1e9)) fail("force_dropout_start", "must be >= 0 [s]");
  if (!(c.force_dropout_duration >= 0.0 && c.force_dropout_duration < 1e9)) {
    fail("force_dropout_duration", "must be >= 0 [s]");
  }
  if (!c.force_dropout_sensor.empty()) {
    bool known = false;
    for (const ForceSensorConfig& fs : c.robot.force_sensors) known = known || fs.name == c.force_dropout_sensor;
    if (!known) fail("force_dropout_sensor", "'" + c.force_dropout_sensor + "' is not a force sensor of the robot");
  }
  robot::validate(c.robot);
}

}  // namespace safe_locomotion::sim
