// YAML -> RobotHardware (config/chidori_robot.yaml).
#include "safe_locomotion/robot/robot_hardware.hpp"

#include <algorithm>

namespace safe_locomotion::robot {

void readCameraConfig(const YamlReader& r, const YAML::Node& node, const std::string& where, CameraConfig& c) {
  r.expectKeys(node, where, {"name", "frame", "width", "height", "horizontal_fov", "rate", "min_range", "max_range",
                             "depth_noise", "depth_max_incidence", "depth_baseline", "depth_edge_jump", "rgb_noise"});
  r.read(node, "name", where, c.name);
  r.read(node, "frame", where, c.frame);
  r.read(node, "width", where, c.width);
  r.read(node, "height", where, c.height);
  r.read(node, "horizontal_fov", where, c.horizontal_fov);
  r.read(node, "rate", where, c.rate);
  r.read(node, "min_range", where, c.min_range);
  r.read(node, "max_range", where, c.max_range);
  r.read(node, "depth_noise", where, c.depth_noise);
  r.read(node, "depth_max_incidence", where, c.depth_max_incidence);
  r.read(node, "depth_baseline", where, c.depth_baseline);
  r.read(node, "depth_edge_jump", where, c.depth_edge_jump);
  r.read(node, "rgb_noise", where, c.rgb_noise);
}

void loadRobotHardware(const std::string& path, RobotHardware& hardware) {
  const YamlReader r = YamlReader::fromFile(path);
  const YAML::Node& root = r.root();
  r.expectKeys(root, "", {"root_link", "waist_link", "imu_frame", "sole", "leg_compliance", "force_sensors", "cameras",
                          "initial_posture"});
  RobotHardware c = hardware;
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
    r.expectList(sensors, "force_sensors");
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
        r.fail(sensors[i], where, "needs name, joint, frame and sole_frame");
      }
      c.force_sensors.push_back(fs);
    }
  }
  if (const YAML::Node cameras = root["cameras"]) {
    r.expectList(cameras, "cameras");
    c.cameras.clear();
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const std::string where = "cameras[" + std::to_string(i) + "]";
      CameraConfig camera;
      readCameraConfig(r, cameras[i], where, camera);
      if (camera.name.empty() || camera.frame.empty()) r.fail(cameras[i], where, "needs name and frame");
      c.cameras.push_back(camera);
    }
  }
  if (const YAML::Node posture = root["initial_posture"]) {
    if (!posture.IsMap()) r.fail(posture, "initial_posture", "must be a map joint: angle");
    c.initial_posture.clear();
    for (const auto& item : posture) {
      const std::string joint = item.first.as<std::string>();
      double angle = 0.0;
      r.read(posture, joint, "initial_posture", angle);
      c.initial_posture[joint] = angle;
    }
  }
  hardware = c;
}

void validate(const RobotHardware& c) {
  const auto fail = [](const std::string& key, const std::string& why) { throw ConfigError("'" + key + "': " + why); };
  const SoleConfig& s = c.sole;
  if (!(s.length > 0.0 && s.width > 0.0)) fail("sole.length/width", "must be > 0 [m]");
  if (s.grid_x < 1 || s.grid_y < 1 || s.grid_x > 20 || s.grid_y > 20) fail("sole.grid_x/grid_y", "must be in 1..20");
  if (!(s.point_radius > 0.0 && 2 * s.point_radius < std::min(s.length, s.width))) {
    fail("sole.point_radius", "must be > 0 and smaller than half the sole");
  }
  if (!(s.rubber_stiffness > 0.0 && s.rubber_damping >= 0.0)) fail("sole.rubber_*", "stiffness > 0, damping >= 0");
  const LegComplianceConfig& l = c.leg_compliance;
  if (l.enabled && !(l.stiffness > 0.0 && l.damping >= 0.0)) fail("leg_compliance", "stiffness > 0, damping >= 0");
  if (c.force_sensors.size() != 2) fail("force_sensors", "a biped has two: left, then right");
  for (const CameraConfig& camera : c.cameras) {
    if (!(camera.rate > 0.0)) fail("cameras." + camera.name + ".rate", "must be > 0 [Hz]");
    if (camera.width <= 0 || camera.height <= 0) fail("cameras." + camera.name, "width, height must be > 0 [px]");
  }
}

}  // namespace safe_locomotion::robot
