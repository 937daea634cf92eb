// The per-tick output of the walking and stance controllers: what the driver turns into joint
// references with leg IK. ROS-free.
#pragma once

#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/common/leg.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>

namespace safe_locomotion::control {

using safe_locomotion::index;
using safe_locomotion::Leg;
using safe_locomotion::otherLeg;
using safe_locomotion::isValidPose;
using safe_locomotion::meanYaw;
using safe_locomotion::wrapAngle;
using safe_locomotion::yawOf;

/// Commanded body state at one controller tick, all in one fixed (world / odom) frame.
struct BodyTarget {
  double time{0.0};                                           ///< since the motion started [s]
  Eigen::Vector3d cog{Eigen::Vector3d::Zero()};               ///< centre of gravity [m]
  Eigen::Vector3d cog_velocity{Eigen::Vector3d::Zero()};      ///< [m/s]
  Eigen::Vector3d cog_acceleration{Eigen::Vector3d::Zero()};  ///< [m/s^2]
  Eigen::Vector3d zmp_reference{Eigen::Vector3d::Zero()};     ///< reference ZMP; z = ground height [m]
  Eigen::Vector3d model_zmp{Eigen::Vector3d::Zero()};         ///< cart-table ZMP of the COG motion [m]
  double waist_yaw{0.0};                                      ///< waist / torso yaw (mean foot yaw) [rad]
  std::array<Eigen::Isometry3d, 2> sole{Eigen::Isometry3d::Identity(),
                                        Eigen::Isometry3d::Identity()};  ///< sole frames, by index(Leg)
  std::array<bool, 2> support{true, true};  ///< the leg is meant to bear weight, by index(Leg)
  int step_index{-1};  ///< footstep being executed (0-based); -1 before the first and in stance mode

  /// Waist orientation: yaw only, upright [-].
  Eigen::Quaterniond waistOrientation() const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(waist_yaw, Eigen::Vector3d::UnitZ()));
  }
};

}  // namespace safe_locomotion::control
