// The robot, described once: the URDF's kinematic tree and masses plus the hardware facts of the
// robot YAML (sensor frames, sole geometry, compliance). Built once and shared by the simulator,
// the walking controller, the state estimator and the balance monitor. ROS-free.
#pragma once

#include "safe_locomotion/common/leg.hpp"
#include "safe_locomotion/robot/robot_hardware.hpp"
#include "safe_locomotion/robot/robot_model.hpp"

#include <Eigen/Geometry>

#include <string>

namespace safe_locomotion::robot {

struct RobotDescription {
  RobotModel model;
  RobotHardware hardware;

  /// Force sensor of a leg.
  const ForceSensorConfig& forceSensor(Leg leg) const { return hardware.force_sensors.at(index(leg)); }
  /// Fixed transform between two links of the tree at the zero posture, `to` in `from` [m]; both
  /// must be connected by fixed joints only when the result is used as a constant.
  Eigen::Isometry3d fixedTransform(const std::string& from, const std::string& to) const;
  /// Total mass [kg].
  double mass() const { return model.totalMass(); }
  /// Series stiffness of the sole rubber and the leg compliance, per leg [N/m].
  double legStiffness() const;
};

/// Parses the URDF once and reads the robot YAML (empty path: defaults), then checks that every
/// frame the hardware names (root, waist, IMU, sensors, soles, cameras) exists in the tree.
/// Throws RobotModelError or ConfigError with the file and the missing name.
RobotDescription loadRobotDescription(const std::string& urdf_path, const std::string& hardware_path);
/// Same, from a parsed model and hardware.
RobotDescription makeRobotDescription(RobotModel model, RobotHardware hardware);

}  // namespace safe_locomotion::robot
