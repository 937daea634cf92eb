// Swing-foot trajectory between two footholds. ROS-free.
#pragma once

#include <Eigen/Geometry>

namespace safe_locomotion::control {

/// Quintic time scaling 10s^3 - 15s^4 + 6s^5 of s in [0, 1] (clamped): zero velocity and
/// acceleration at both ends [-].
double quinticBlend(double s);

/// Shape of a swing (independent of timing).
struct SwingShape {
  double height{0.05};            ///< apex above the higher of the two footholds [m], >= 0
  double horizontal_delay{0.15};  ///< fraction of the swing at each end with vertical motion only [-], in [0, 0.5)
};

/// Sole pose at normalised swing time tau in [0, 1] from `lift_off` to `touch_down`. Height: a quintic
/// rise to max(z0, z1) + height at tau = 0.5 and a quintic descent, so velocity and acceleration are
/// zero at lift-off, apex and touch-down. Horizontal position and orientation (slerp, hence yaw) follow
/// a quintic over [delay, 1 - delay], so the foot leaves and meets the ground vertically.
Eigen::Isometry3d swingSolePose(const Eigen::Isometry3d& lift_off, const Eigen::Isometry3d& touch_down,
                                const SwingShape& shape, double tau);

}  // namespace safe_locomotion::control
