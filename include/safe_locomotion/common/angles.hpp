// Angle and pose helpers shared by every module. ROS-free.
#pragma once

#include <Eigen/Geometry>

namespace safe_locomotion {

/// Angle wrapped into (-pi, pi] [rad].
double wrapAngle(double angle);
/// Yaw of a pose's x axis projected on the horizontal plane [rad].
double yawOf(const Eigen::Isometry3d& pose);
/// Yaw of a rotation's x axis projected on the horizontal plane [rad].
double yawOf(const Eigen::Matrix3d& rotation);
/// Circular mean of two angles [rad].
double meanYaw(double a, double b);
/// True when the pose is finite and its rotation orthonormal within 1e-6 with determinant +1.
bool isValidPose(const Eigen::Isometry3d& pose);
/// The rotation with its yaw replaced by `yaw`, keeping its tilt (roll and pitch of the z axis).
Eigen::Matrix3d withYaw(const Eigen::Matrix3d& rotation, double yaw);
/// The frame between two soles: at the middle of their origins, turned by their mean yaw, upright.
Eigen::Isometry3d midFootFrame(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right);

}  // namespace safe_locomotion
