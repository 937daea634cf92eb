// Joint angles of both legs for a BodyTarget (the step the driver runs every tick). ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"

#include <array>

namespace safe_locomotion::control {

/// Both legs and where the COG sits in the waist frame.
struct BodyModel {
  std::array<LegGeometry, 2> legs{defaultLegGeometry(Leg::kLeft), defaultLegGeometry(Leg::kRight)};  ///< by index(Leg)
  Eigen::Vector3d cog_in_waist{0.0, 0.0, -0.02};  ///< COG in the waist frame, taken as fixed [m]
};

/// Result of solveBodyIk().
struct BodyIkResult {
  Eigen::Isometry3d waist{Eigen::Isometry3d::Identity()};  ///< waist pose used [m]
  std::array<IkResult, 2> legs;                            ///< by index(Leg)
  /// True when both legs are kOk.
  bool ok() const { return legs[0].status == IkStatus::kOk && legs[1].status == IkStatus::kOk; }
};

/// Waist pose for a target: upright with yaw waist_yaw, placed so that the COG (cog_in_waist in the
/// waist frame) is at target.cog [m].
Eigen::Isometry3d waistPose(const BodyTarget& target, const Eigen::Vector3d& cog_in_waist);

/// IK of both soles relative to waistPose(target); `seed` (previous tick's joints) when given.
BodyIkResult solveBodyIk(const BodyTarget& target, const BodyModel& model, const IkOptions& options = {},
                         const std::array<LegJoints, 2>* seed = nullptr);

}  // namespace safe_locomotion::control
