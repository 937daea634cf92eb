// Forward and inverse kinematics of a 6-DoF leg (analytic start, damped least-squares refinement,
// joint limits reported, never clamped). ROS-free.
#pragma once

#include "safe_locomotion/control/leg_geometry.hpp"

#include <Eigen/Geometry>

#include <array>
#include <string>

namespace safe_locomotion::control {

/// Outcome of an IK solve.
enum class IkStatus {
  kOk,           ///< pose reached within tolerance, all joints within limits
  kUnreachable,  ///< no joint angles reach the pose (too far); `joints` is the closest found
  kJointLimit,   ///< the pose is reached only with a joint outside its limits (`limit_joint`)
  kInvalidInput  ///< NaN / non-rigid target or invalid geometry; `joints` is the seed
};

/// Name of a status ("ok", "unreachable", ...).
const char* toString(IkStatus status);

/// Result of solveLegIk().
struct IkResult {
  IkStatus status{IkStatus::kInvalidInput};
  LegJoints joints{LegJoints::Zero()};  ///< solution (unclamped) [rad]
  double position_error{0.0};           ///< |p_target - p_FK(joints)| [m]
  double orientation_error{0.0};        ///< angle of R_target R_FK(joints)^T [rad]
  int limit_joint{-1};                  ///< first joint outside its limits, -1 if none
  int iterations{0};                    ///< refinement iterations
  std::string message;                  ///< human-readable reason when not kOk
};

/// Tolerances of the solver.
struct IkOptions {
  double position_tolerance{1e-6};     ///< accepted position residual [m]
  double orientation_tolerance{1e-6};  ///< accepted orientation residual [rad]
  int max_iterations{100};             ///< damped least-squares iterations [-]
  double limit_margin{1e-9};           ///< a joint this far past its limit still counts as inside [rad]
};

/// Sole frame in the waist frame for joint angles `q` [m].
Eigen::Isometry3d legForwardKinematics(const LegGeometry& geometry, const LegJoints& q);

/// Joint frames (position of each joint's axis point, axis in the waist frame) and the sole frame.
struct LegChainPose {
  std::array<Eigen::Vector3d, kLegJoints> joint_position;  ///< [m]
  std::array<Eigen::Vector3d, kLegJoints> joint_axis;      ///< unit [-]
  Eigen::Isometry3d sole{Eigen::Isometry3d::Identity()};
};
/// Full chain pose for `q` (for the Jacobian and for drawing).
LegChainPose legChainPose(const LegGeometry& geometry, const LegJoints& q);
/// 6x6 geometric Jacobian of the sole (rows: linear, angular velocity in the waist frame).
Eigen::Matrix<double, 6, 6> legJacobian(const LegGeometry& geometry, const LegJoints& q);

/// Closed-form solution for a leg whose hip axes meet in one point and whose ankle axes meet in one
/// point (Kajita et al., "Introduction to Humanoid Robotics", adapted to this joint order); for other
/// geometries it is an approximation. Out-of-reach targets give the stretched leg. No limit check.
LegJoints analyticLegIk(const LegGeometry& geometry, const Eigen::Isometry3d& sole_in_waist);

/// IK of the sole pose in the waist frame: analytic start (or `seed` when given and closer), then
/// damped least-squares on the exact chain until the tolerances hold; then the limit check.
IkResult solveLegIk(const LegGeometry& geometry, const Eigen::Isometry3d& sole_in_waist,
                    const IkOptions& options = {}, const LegJoints* seed = nullptr);

/// Convenience: the same with waist and sole poses in a common (world) frame.
IkResult solveLegIkWorld(const LegGeometry& geometry, const Eigen::Isometry3d& waist_in_world,
                         const Eigen::Isometry3d& sole_in_world, const IkOptions& options = {},
                         const LegJoints* seed = nullptr);

}  // namespace safe_locomotion::control
