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
  /// Whole-body contact: every link's URDF collision primitives touch the world's objects (the
  /// soles keep their point grid); false: only the soles touch anything.
  bool body_contacts{true};
  bool self_collision{true};           ///< the two legs' primitives touch each other (with body_contacts)
  double body_contact_stiffness{1e5};  ///< a link's cover, in series with the material, per primitive pair [N/m]
  double body_contact_damping{1e3};    ///< [N s/m]
  double body_contact_friction{0.5};   ///< friction coefficient of a link's cover (the lower of it and the material's) [-]
  /// The foot plate's collision box starts this far above the sole plane, out of the way of the
  /// sole's own contact points under load [m].
  double foot_clearance{0.01};
  double start_clearance{0.0005};      ///< soles start this far above the floor [m]
  double fall_waist_height{0.45};      ///< fallen when the waist is lower above the floor [m]
  double fall_tilt{0.7854};            ///< fallen when the waist tilts more [rad]
  double gyro_noise{0.001};            ///< [rad/s] standard deviation
  double accel_noise{0.01};            ///< [m/s^2] standard deviation
  double gyro_bias{0.002};             ///< std of each run's constant gyro offset per axis [rad/s]
  double accel_bias{0.02};             ///< std of each run's constant accelerometer offset per axis [m/s^2]
  /// F/T force noise, standard deviation per axis [N]: an ATI Axia80 (SI-500-20, Fz range 900 N)
  /// counts unloaded jumps beyond 0.05 % of full scale (0.45 N) as abnormal; a third of that bound
  /// (0.45 N itself made the Fig. 6 planned walk fall, seed 1).
  double force_noise{0.15};
  double torque_noise{0.0033};         ///< F/T torque noise per axis [N m] (a third of 0.05 % of its 20 N m)
  /// Std of each sensor's constant force offset per axis, per run [N]: what is left of the offset
  /// calibration (assumed: about the Axia80's 0.45 N unloaded-noise bound). Drawn from a stream of
  /// its own, so switching it leaves the run's other noise as it was.
  double force_bias{0.5};
  double torque_bias{0.02};            ///< std of each sensor's constant torque offset per axis, per run [N m]
  /// Fault injection: this F/T sensor (a force_sensors name; "" = none) stops streaming during
  /// [force_dropout_start, force_dropout_start + force_dropout_duration): its reading and stamp hold.
  std::string force_dropout_sensor;
  double force_dropout_start{0.0};     ///< [s]
  double force_dropout_duration{0.0};  ///< [s]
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
