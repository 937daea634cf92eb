// What the robot's hardware is, beyond its URDF (config/chidori_robot.yaml): sole and its rubber,
// the legs' lumped compliance, force sensors, IMU, camera mounts, start posture. The same facts
// serve the simulator (which builds them) and the controller (which relies on them). ROS-free.
#pragma once

#include "safe_locomotion/common/yaml_reader.hpp"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace safe_locomotion::robot {

/// The rubber sole and its contact points.
struct SoleConfig {
  double length{0.22};             ///< along the sole x axis [m]
  double width{0.13};              ///< along the sole y axis [m]
  int grid_x{3};                   ///< contact points along x (corners included) [-]
  int grid_y{3};                   ///< contact points along y [-]
  double point_radius{0.004};      ///< radius of each contact sphere [m]
  double rubber_stiffness{3.0e5};  ///< whole-sole rubber stiffness, in series with the foothold [N/m]
  double rubber_damping{4.0e3};    ///< whole-sole rubber damping [N s/m]

  /// Length and width of the sole rectangle, centred on the sole frame [m].
  Eigen::Vector2d size() const { return {length, width}; }
};

/// Lumped compliance of leg joints and drive train, a vertical spring below the F/T sensor (the
/// joint encoders do not see it; the state estimator models it from the measured force).
struct LegComplianceConfig {
  bool enabled{true};
  double stiffness{3.834e4};  ///< along the sensor z axis [N/m]
  double damping{1.5e3};      ///< [N s/m]
};

/// A 6-axis force/torque sensor between ankle and foot.
struct ForceSensorConfig {
  std::string name;        ///< e.g. "lfsensor"
  std::string joint;       ///< URDF fixed joint the wrench is measured across (ankle above, foot below)
  std::string frame;       ///< URDF frame the wrench is expressed in and taken about
  std::string sole_frame;  ///< URDF frame of the sole below this sensor
};

/// An RGBD camera mounted at a URDF optical frame (REP 103: z forward, x right, y down).
struct CameraConfig {
  std::string name;                ///< e.g. "camera_down"
  std::string frame;               ///< URDF optical frame
  int width{320};                  ///< [px]
  int height{256};                 ///< [px]
  double horizontal_fov{1.0472};   ///< [rad]
  double rate{10.0};               ///< frames per second [Hz]
  double min_range{0.2};           ///< nearer returns are invalid [m]
  double max_range{8.0};           ///< farther returns are invalid [m]
  double depth_noise{0.0015};      ///< depth noise standard deviation at 1 m, grows with z^2 [m]
  /// Depth is missing where the ray meets the surface more obliquely than this (0: never) [rad].
  double depth_max_incidence{1.3963};
  /// Structured light: the projector sits this far along +x of the optical frame; depth is missing
  /// where the projector cannot see the surface (the shadow beside a nearer edge) (0: never) [m].
  /// A Kinect v1's 7.5 cm (the Astra is built alike).
  double depth_baseline{0.075};
  /// Depth is missing on both pixels of a jump larger than this fraction of the nearer depth (an
  /// object's outline; 0: never) [-]. 5 %: assumed.
  double depth_edge_jump{0.05};
  double rgb_noise{0.02};          ///< colour noise standard deviation [0, 1]
};

struct RobotHardware {
  std::string root_link{"base_link"};
  std::string waist_link{"waist"};  ///< link whose height and tilt decide a fall; the legs' IK frame
  std::string imu_frame{"imu_link"};
  SoleConfig sole;
  LegComplianceConfig leg_compliance;
  /// By leg: [0] left, [1] right.
  std::vector<ForceSensorConfig> force_sensors{
      {"lfsensor", "l_foot_joint", "l_ankle_ft", "l_sole"},
      {"rfsensor", "r_foot_joint", "r_ankle_ft", "r_sole"},
  };
  std::vector<CameraConfig> cameras{
      {"camera_down", "camera_down_optical_frame"},
      {"camera_front", "camera_front_optical_frame"},
  };
  std::map<std::string, double> initial_posture{
      {"l_hip_pitch_joint", -0.3}, {"l_knee_joint", 0.6}, {"l_ankle_pitch_joint", -0.3},
      {"r_hip_pitch_joint", -0.3}, {"r_knee_joint", 0.6}, {"r_ankle_pitch_joint", -0.3},
  };  ///< joint angles at start; unlisted joints start at 0 [rad]
};

/// Reads config/chidori_robot.yaml into `hardware` (keys absent keep their value). Throws ConfigError.
void loadRobotHardware(const std::string& path, RobotHardware& hardware);
/// Reads one camera's settings (name, frame, resolution, rate, noise) at `where` of `reader`.
void readCameraConfig(const YamlReader& reader, const YAML::Node& node, const std::string& where, CameraConfig& camera);
/// Checks ranges (sole size, grid, stiffnesses, camera sizes and rates). Throws ConfigError.
void validate(const RobotHardware& hardware);

}  // namespace safe_locomotion::robot
