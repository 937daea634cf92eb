// Parameters of the simulated robot (config/chidori_robot.yaml) and of the simulation
// (config/chidori_sim.yaml). Defaults live here only; the YAML files document every key. ROS-free.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace safe_locomotion::sim {

/// A configuration file is missing, malformed or out of range; what() names the file and key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The rubber sole and its contact points.
struct SoleConfig {
  double length{0.22};             ///< along the sole x axis [m]
  double width{0.13};              ///< along the sole y axis [m]
  int grid_x{3};                   ///< contact points along x (corners included) [-]
  int grid_y{3};                   ///< contact points along y [-]
  double point_radius{0.004};      ///< radius of each contact sphere [m]
  double rubber_stiffness{3.0e5};  ///< whole-sole rubber stiffness, in series with the foothold [N/m]
  double rubber_damping{4.0e3};    ///< whole-sole rubber damping [N s/m]
};

/// Lumped compliance of leg joints and drive train, a vertical spring in the F/T sensor joint.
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

/// A simulated RGBD camera mounted at a URDF optical frame (REP 103: z forward, x right, y down).
struct CameraConfig {
  std::string name;                ///< e.g. "camera_down"
  std::string frame;               ///< URDF optical frame
  int width{320};                  ///< [px]
  int height{256};                 ///< [px]
  double horizontal_fov{1.0472};   ///< [rad]
  double rate{10.0};               ///< frames per simulated second [Hz]
  double min_range{0.2};           ///< nearer returns are invalid [m]
  double max_range{8.0};           ///< farther returns are invalid [m]
  double depth_noise{0.0015};      ///< depth noise standard deviation at 1 m, grows with z^2 [m]
  double rgb_noise{0.02};          ///< colour noise standard deviation [0, 1]
};

struct RobotConfig {
  std::string root_link{"base_link"};
  std::string waist_link{"waist"};  ///< link whose height and tilt decide a fall
  std::string imu_frame{"imu_link"};
  SoleConfig sole;
  LegComplianceConfig leg_compliance;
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

struct SimConfig {
  double time_step{0.001};             ///< physics step [s]
  std::string solver{"quickstep"};     ///< "quickstep" (iterative) or "world" (dWorldStep, direct)
  int iterations{20};                  ///< quickstep iterations: standing and walking accuracy hold from 15 (docs/simulation.md) [-]
  double over_relaxation{1.3};         ///< quickstep SOR factor w (dWorldSetQuickStepW), in (0, 2) [-]
  double contact_surface_layer{0.0};   ///< penetration ODE leaves uncorrected (dWorldSetContactSurfaceLayer) [m]
  double gravity{9.80665};             ///< [m/s^2]
  double joint_erp{0.2};               ///< ERP of the robot's joints [-]
  double joint_cfm{1e-9};              ///< CFM of the robot's joints [-]
  double servo_gain{300.0};            ///< position servo: commanded velocity = gain * error [1/s]
  /// While every sole point touches the same flat face, only the grid's corners carry the sole
  /// (each a corner's share of the whole-sole stiffness): same force, same support polygon and
  /// CoP range, fewer constraint rows. Partial contacts (edges, steps) use every point.
  bool contact_reduction{true};
  /// simulate three revolute joints with perpendicular axes through one point (the hips) as one
  /// ODE ball joint with a 3-axis motor (both hips: 12 constraint rows and 2 bodies fewer)
  bool ball_joints{true};
  bool universal_joints{true};         ///< simulate intersecting perpendicular joint pairs as one universal joint
  double start_clearance{0.0005};      ///< soles start this far above the floor [m]
  double fall_waist_height{0.45};      ///< fallen when the waist is lower above the floor [m]
  double fall_tilt{0.7854};            ///< fallen when the waist tilts more [rad]
  double gyro_noise{0.001};            ///< [rad/s] standard deviation
  double accel_noise{0.01};            ///< [m/s^2] standard deviation
  double force_noise{0.0};             ///< F/T force noise standard deviation [N]
  std::uint32_t seed{1};               ///< seed of every noise source
  bool cameras_enabled{true};
  /// Simulated camera latency [s]: a frame captured at t is rendered on a worker thread while the
  /// physics runs on and appears in cameraFrame() at t + latency (capped one step under the camera
  /// period), so frames still appear at the camera rate: at t = k / rate, stamped t - latency.
  /// 0: rendered inside step(), no thread. Either way the images depend on the capture time only.
  double camera_latency{0.08};
  RobotConfig robot;
};

/// Reads config/chidori_robot.yaml into `config` (keys absent keep their value). Throws ConfigError.
void loadRobotConfig(const std::string& path, RobotConfig& config);
/// Reads config/chidori_sim.yaml into `config` (keys absent keep their value). Throws ConfigError.
void loadSimConfig(const std::string& path, SimConfig& config);
/// Checks ranges (positive step, iterations >= 1, sizes > 0, ...). Throws ConfigError.
void validate(const SimConfig& config);

}  // namespace safe_locomotion::sim
