// Parameters of the simulation (config/chidori_sim.yaml); the robot's hardware comes from the robot
// description (config/chidori_robot.yaml). Defaults live here only; the YAML files document every key. ROS-free.
#pragma once

#include "safe_locomotion/robot/robot_hardware.hpp"

#include <cstdint>
#include <string>

namespace safe_locomotion::sim {

using safe_locomotion::ConfigError;
using robot::CameraConfig;
using robot::ForceSensorConfig;
using robot::LegComplianceConfig;
using robot::SoleConfig;
/// The simulated robot's hardware: the robot description's (config/chidori_robot.yaml).
using RobotConfig = robot::RobotHardware;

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
  /// Sole stiction: a touching sole point is pulled back to where it touched down within this time
  /// (rubber on a floor does not creep; an iterative solver's friction would) [s]; 0: off.
  double stiction_time{0.02};
  double stiction_slip{0.005};  ///< a point farther than this from its anchor has slipped: re-anchored there [m]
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

/// Reads config/chidori_sim.yaml into `config` (keys absent keep their value). Throws ConfigError.
void loadSimConfig(const std::string& path, SimConfig& config);
/// Checks ranges (positive step, iterations >= 1, sizes > 0, ...) and the robot hardware. Throws ConfigError.
void validate(const SimConfig& config);

}  // namespace safe_locomotion::sim
