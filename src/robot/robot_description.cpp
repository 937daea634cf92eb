#include "safe_locomotion/robot/robot_description.hpp"

#include <stdexcept>

namespace safe_locomotion::robot {

Eigen::Isometry3d RobotDescription::fixedTransform(const std::string& from, const std::string& to) const {
  const int a = model.linkIndex(from), b = model.linkIndex(to);
  if (a < 0) throw std::out_of_range("no link '" + from + "' in the robot model");
  if (b < 0) throw std::out_of_range("no link '" + to + "' in the robot model");
  const std::vector<Eigen::Isometry3d> links = model.forwardKinematics(Eigen::VectorXd::Zero(model.dofNames().size()));
  return links[a].inverse() * links[b];
}

double RobotDescription::legStiffness() const {
  double compliance = 1.0 / hardware.sole.rubber_stiffness;
  if (hardware.leg_compliance.enabled) compliance += 1.0 / hardware.leg_compliance.stiffness;
  return 1.0 / compliance;
}

RobotDescription makeRobotDescription(RobotModel model, RobotHardware hardware) {
  validate(hardware);
  const auto need = [&model](const std::string& link, const std::string& what) {
    if (model.linkIndex(link) < 0) throw ConfigError(what + " '" + link + "' is not a link or frame of the URDF");
  };
  need(hardware.root_link, "root_link");
  need(hardware.waist_link, "waist_link");
  need(hardware.imu_frame, "imu_frame");
  for (const ForceSensorConfig& fs : hardware.force_sensors) {
    need(fs.frame, "force sensor " + fs.name + " frame");
    need(fs.sole_frame, "force sensor " + fs.name + " sole_frame");
    if (model.jointIndex(fs.joint) < 0) throw ConfigError("force sensor " + fs.name + " joint '" + fs.joint + "' is not in the URDF");
  }
  for (const CameraConfig& camera : hardware.cameras) need(camera.frame, "camera " + camera.name + " frame");
  for (const auto& [joint, angle] : hardware.initial_posture) {
    if (model.dofIndex(joint) < 0) throw ConfigError("initial_posture: '" + joint + "' is not a movable joint of the URDF");
    (void)angle;
  }
  return RobotDescription{std::move(model), std::move(hardware)};
}

RobotDescription loadRobotDescription(const std::string& urdf_path, const std::string& hardware_path) {
  RobotHardware hardware;
  if (!hardware_path.empty()) loadRobotHardware(hardware_path, hardware);
  return makeRobotDescription(RobotModel::fromFile(urdf_path), std::move(hardware));
}

}  // namespace safe_locomotion::robot
