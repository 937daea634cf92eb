// The robot as the controller host sees it: what its sensors measure (read) and the joint position
// references it takes (write). The simulator implements it in-process (sim::SimulatedRobot); a real
// CHIDORI's driver would implement it over its own bus (an hrpsys bridge, ros_control's hardware
// interface). Nothing here is ground truth: no link poses, no contact states. ROS-free.
//
// Contract for an implementation:
// - read() returns the latest complete sample; time is monotonic within a run (it may restart at 0
//   after a reset, which the host treats as a new run);
// - joints are in description.model.dofNames() order, wrenches in hardware.force_sensors order, each
//   in its sensor frame about its origin, the force the foot exerts on the leg (+z when standing),
//   offset-calibrated; the IMU's orientation is that of its attitude filter (tilt from gravity; its
//   yaw may drift and the host does not rely on it);
// - write() takes one reference per movable joint [rad]; it is called at most once per read().
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace safe_locomotion::robot {

/// A 6-axis wrench.
struct Wrench {
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};   ///< [N]
  Eigen::Vector3d torque{Eigen::Vector3d::Zero()};  ///< [N m]
};

/// Reading of the waist IMU, in the IMU frame.
struct ImuReading {
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};  ///< world from IMU frame (attitude filter)
  Eigen::Vector3d angular_velocity{Eigen::Vector3d::Zero()};       ///< [rad/s]
  Eigen::Vector3d linear_acceleration{0.0, 0.0, 9.80665};          ///< specific force [m/s^2]
};

/// One sample of the robot's own sensors.
struct RobotMeasurement {
  double time{0.0};              ///< [s]
  Eigen::VectorXd q;             ///< joint encoders [rad]
  Eigen::VectorXd dq;            ///< joint velocities [rad/s]
  std::vector<Wrench> wrenches;  ///< per force sensor, in its frame
  /// When each wrench was sampled [s]; empty: every wrench is fresh at `time`. A sensor whose stamp
  /// stops advancing has stopped streaming (its wrench is then the last one it sent).
  std::vector<double> wrench_time;
  ImuReading imu;
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  /// The latest sample of the robot's sensors.
  virtual const RobotMeasurement& read() = 0;
  /// Joint position references, one per movable joint [rad].
  virtual void write(const Eigen::VectorXd& q_ref) = 0;
};

}  // namespace safe_locomotion::robot
