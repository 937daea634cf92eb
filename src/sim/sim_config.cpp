// YAML -> RobotConfig / SimConfig. Every key is optional (the struct holds the default); unknown
// keys and wrong types are errors, so a typo never silently falls back to a default.
#include "safe_locomotion/sim/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

namespace safe_locomotion::sim {
namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ConfigError(file + ": '" + key + "': " + why);
  }
  void expectKeys(const YAML::Node& node, const std::string& where, const std::set<std::string>& keys) const {
    if (!node.IsMap()) fail(where, "must be a map");
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      if (keys.count(key) == 0) fail(where.empty() ? key : where + "." + key, "unknown key");
    }
  }
  template <typename T>
  void read(const YAML::Node& node, const std::string& key, const std::string& where, T& value) const {
    const YAML::Node child = node[key];
    if (!child) return;
    try {
      value = child.as<T>();
    } catch (const YAML::Exception&) {
      fail(where.empty() ? key : where + "." + key, "wrong type");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) fail(where.empty() ? key : where + "." + key, "must be finite");
    }
  }
};

YAML::Node loadFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("cannot open '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML error: " + e.what());
  }
}

void readCamera(const Reader& r, const YAML::Node& node, const std::string& where, CameraConfig& c) {
  r.expectKeys(node, where, {"name", "frame", "width", "height", "horizontal_fov", "rate", "min_range", "max_range",
                             "depth_noise", "rgb_noise"});
  r.read(node, "name", where, c.name);
  r.read(node, "frame", where, c.frame);
  r.read(node, "width", where, c.width);
  r.read(node, "height", where, c.height);
  r.read(node, "horizontal_fov", where, c.horizontal_fov);
  r.read(node, "rate", where, c.rate);
  r.read(node, "min_range", where, c.min_range);
  r.read(node, "max_range", where, c.max_range);
  r.read(node, "depth_noise", where, c.depth_noise);
  r.read(node, "rgb_noise", where, c.rgb_noise);
}

}  // namespace

void loadRobotConfig(const std::string& path, RobotConfig& config) {
  const Reader r{path};
  const YAML::Node root = loadFile(path);
  r.expectKeys(root, "", {"root_link", "waist_link", "imu_frame", "sole", "leg_compliance", "force_sensors", "cameras",
                          "initial_posture"});
  RobotConfig c = config;
  r.read(root, "root_link", "", c.root_link);
  r.read(root, "waist_link", "", c.waist_link);
  r.read(root, "imu_frame", "", c.imu_frame);
  if (const YAML::Node sole = root["sole"]) {
    r.expectKeys(sole, "sole",
                 {"length", "width", "grid_x", "grid_y", "point_radius", "rubber_stiffness", "rubber_damping"});
    r.read(sole, "length", "sole", c.sole.length);
    r.read(sole, "width", "sole", c.sole.width);
    r.read(sole, "grid_x", "sole", c.sole.grid_x);
    r.read(sole, "grid_y", "sole", c.sole.grid_y);
    r.read(sole, "point_radius", "sole", c.sole.point_radius);
    r.read(sole, "rubber_stiffness", "sole", c.sole.rubber_stiffness);
    r.read(sole, "rubber_damping", "sole", c.sole.rubber_damping);
  }
  if (const YAML::Node leg = root["leg_compliance"]) {
    r.expectKeys(leg, "leg_compliance", {"enabled", "stiffness", "damping"});
    r.read(leg, "enabled", "leg_compliance", c.leg_compliance.enabled);
    r.read(leg, "stiffness", "leg_compliance", c.leg_compliance.stiffness);
    r.read(leg, "damping", "leg_compliance", c.leg_compliance.damping);
  }
  if (const YAML::Node sensors = root["force_sensors"]) {
    if (!sensors.IsSequence()) r.fail("force_sensors", "must be a list");
    c.force_sensors.clear();
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const std::string where = "force_sensors[" + std::to_string(i) + "]";
      r.expectKeys(sensors[i], where, {"name", "joint", "frame", "sole_frame"});
      ForceSensorConfig fs;
      r.read(sensors[i], "name", where, fs.name);
      r.read(sensors[i], "joint", where, fs.joint);
      r.read(sensors[i], "frame", where, fs.frame);
      r.read(sensors[i], "sole_frame", where, fs.sole_frame);
      if (fs.name.empty() || fs.joint.empty() || fs.frame.empty() || fs.sole_frame.empty()) {
        r.fail(where, "needs name, joint, frame and sole_frame");
      }
      c.force_sensors.push_back(fs);
    }
  }
  if (const YAML::Node cameras = root["cameras"]) {
    if (!cameras.IsSequence()) r.fail("cameras", "must be a list");
    c.cameras.clear();
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      CameraConfig camera;
      readCamera(r, cameras[i], "cameras[" + std::to_string(i) + "]", camera);
      if (camera.name.empty() || camera.frame.empty()) {
        r.fail("cameras[" + std::to_string(i) + "]", "needs name and frame");
      }
      c.cameras.push_back(camera);
    }
  }
  if (const YAML::Node posture = root["initial_posture"]) {
    if (!posture.IsMap()) r.fail("initial_posture", "must be a map joint: angle");
    c.initial_posture.clear();
    for (const auto& item : posture) {
      const std::string joint = item.first.as<std::string>();
      double angle = 0.0;
      r.read(posture, joint, "initial_posture", angle);
      c.initial_posture[joint] = angle;
    }
  }
  config = c;
}

void loadSimConfig(const std::string& path, SimConfig& config) {
  const Reader r{path};
  const YAML::Node root = loadFile(path);
  r.expectKeys(root, "", {"time_step", "solver", "iterations", "over_relaxation",
                          "contact_surface_layer", "contact_reduction", "gravity", "joint_erp", "joint_cfm", "servo_gain",
                          "ball_joints", "universal_joints",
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
    if (!cameras.IsMap()) r.fail("cameras", "must be a map camera_name: settings");
    for (const auto& item : cameras) {
      const std::string name = item.first.as<std::string>();
      bool found = false;
      for (CameraConfig& camera : c.robot.cameras) {
        if (camera.name != name) continue;
        readCamera(r, item.second, "cameras." + name, camera);
        found = true;
      }
      if (!found) r.fail("cameras." + name, "no such camera on the robot");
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
  if (!(c.start_clearance >= 0.0)) fail("start_clearance", "must be >= 0 [m]");
  if (!(c.fall_waist_height >= 0.0)) fail("fall_waist_height", "must be >= 0 [m]");
  if (!(c.fall_tilt > 0.0)) fail("fall_tilt", "must be > 0 [rad]");
  if (!(c.gyro_noise >= 0.0 && c.accel_noise >= 0.0 && c.force_noise >= 0.0)) fail("*_noise", "must be >= 0");
  const SoleConfig& s = c.robot.sole;
  if (!(s.length > 0.0 && s.width > 0.0)) fail("sole.length/width", "must be > 0 [m]");
  if (s.grid_x < 1 || s.grid_y < 1 || s.grid_x > 20 || s.grid_y > 20) fail("sole.grid_x/grid_y", "must be in 1..20");
  if (!(s.point_radius > 0.0 && 2 * s.point_radius < std::min(s.length, s.width))) {
    fail("sole.point_radius", "must be > 0 and smaller than half the sole");
  }
  if (!(s.rubber_stiffness > 0.0 && s.rubber_damping >= 0.0)) fail("sole.rubber_*", "stiffness > 0, damping >= 0");
  const LegComplianceConfig& l = c.robot.leg_compliance;
  if (l.enabled && !(l.stiffness > 0.0 && l.damping >= 0.0)) fail("leg_compliance", "stiffness > 0, damping >= 0");
  for (const CameraConfig& camera : c.robot.cameras) {
    if (!(camera.rate > 0.0)) fail("cameras." + camera.name + ".rate", "must be > 0 [Hz]");
    if (camera.width <= 0 || camera.height <= 0) fail("cameras." + camera.name, "width, height must be > 0 [px]");
  }
}

}  // namespace safe_locomotion::sim
