// Angle and pose helpers shared by every module. ROS-free.
#pragma once

#include <Eigen/Geometry>

#include <array>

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
/// The pose's level frame: its position, turned by its yaw alone (upright).
Eigen::Isometry3d levelFrame(const Eigen::Isometry3d& pose);
/// The frame between two soles: at the middle of their origins, turned by their mean yaw, upright.
Eigen::Isometry3d midFootFrame(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right);
/// Perfect localisation: the map -> odom transform that puts the estimated robot where the truth has
/// it, turned by the waist's heading error and shifted so the soles' middle lands on the truth's.
/// Not the soles' headings: a loaded leg twists under the encoders (0.1-0.15 deg a stance), and
/// turning the map by that put a footstep 3 m away 15 mm off.
Eigen::Isometry3d mapFromOdom(const Eigen::Isometry3d& true_waist, const std::array<Eigen::Isometry3d, 2>& true_soles,
                              const Eigen::Isometry3d& estimated_waist,
                              const std::array<Eigen::Isometry3d, 2>& estimated_soles);

}  // namespace safe_locomotion
