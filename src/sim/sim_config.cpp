// YAML -> SimConfig (common/yaml_reader.hpp: every key optional, unknown keys and wrong types are
// errors with the key path and line).
#include "safe_locomotion/sim/sim_config.hpp"

#include "safe_locomotion/common/yaml_reader.hpp"

namespace safe_locomotion::sim {

void loadSimConfig(const std::string& path, SimConfig& config) {
  const YamlReader r = YamlReader::fromFile(path);
  const YAML::Node& root = r.root();
  r.expectKeys(root, "", {"time_step", "solver", "iterations", "over_relaxation",
                          "contact_surface_layer", "contact_reduction", "gravity", "joint_erp", "joint_cfm", "servo_gain",
                          "ball_joints", "universal_joints", "stiction_time", "stiction_slip",
                          "start_clearance", "fall_waist_height", "fall_tilt", "gyro_noise", "accel_noise",
                          "force_noise", "seed", "cameras_enabled", "camera_latency", "cameras"});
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
  r.read(root, "start_clearance", "", c.start_clearance);
  r.read(root, "fall_waist_height", "", c.fall_waist_height);
  r.read(root, "fall_tilt", "", c.fall_tilt);
  r.read(root, "gyro_noise", "", c.gyro_noise);
  r.read(root, "accel_noise", "", c.accel_noise);
  r.read(root, "force_noise", "", c.force_noise);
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
  if (!(c.fall_waist_height >= 0.0)) fail("fall_waist_height", "must be >= 0 [m]");
  if (!(c.fall_tilt > 0.0)) fail("fall_tilt", "must be > 0 [rad]");
  if (!(c.gyro_noise >= 0.0 && c.accel_noise >= 0.0 && c.force_noise >= 0.0)) fail("*_noise", "must be >= 0");
  robot::validate(c.robot);
}

}  // namespace safe_locomotion::sim
