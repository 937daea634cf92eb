#include "safe_locomotion/control/swing_trajectory.hpp"

#include <algorithm>

namespace safe_locomotion::control {

double quinticBlend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

Eigen::Isometry3d swingSolePose(const Eigen::Isometry3d& lift_off, const Eigen::Isometry3d& touch_down,
                                const SwingShape& shape, double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  const Eigen::Vector3d p0 = lift_off.translation();
  const Eigen::Vector3d p1 = touch_down.translation();
  const double apex = std::max(p0.z(), p1.z()) + shape.height;

  // Vertical: up to the apex in the first half, down in the second (each a rest-to-rest quintic).
  const double z = tau < 0.5 ? p0.z() + (apex - p0.z()) * quinticBlend(2.0 * tau)
                             : apex + (p1.z() - apex) * quinticBlend(2.0 * tau - 1.0);
  // Horizontal and orientation: rest-to-rest over the middle of the swing only.
  const double delay = std::clamp(shape.horizontal_delay, 0.0, 0.49);
  const double s = quinticBlend((tau - delay) / (1.0 - 2.0 * delay));

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond q0(lift_off.linear());
  const Eigen::Quaterniond q1(touch_down.linear());
  pose.linear() = q0.slerp(s, q1).normalized().toRotationMatrix();
  pose.translation() << p0.x() + (p1.x() - p0.x()) * s, p0.y() + (p1.y() - p0.y()) * s, z;
  return pose;
}

}  // namespace safe_locomotion::control
