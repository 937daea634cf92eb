#include "safe_locomotion/common/angles.hpp"

#include <cmath>

namespace safe_locomotion {

double wrapAngle(double angle) {
  // remainder() returns an angle within [-pi, pi] itself (the quotient rounds to 0; at +-pi to even),
  // but at a cost: the controller wraps a dozen joint angles a tick.
  if (angle > -M_PI && angle <= M_PI) return angle;
  double wrapped = std::remainder(angle, 2.0 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

double yawOf(const Eigen::Matrix3d& rotation) { return std::atan2(rotation(1, 0), rotation(0, 0)); }

double yawOf(const Eigen::Isometry3d& pose) { return yawOf(Eigen::Matrix3d(pose.linear())); }

double meanYaw(double a, double b) { return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b)); }

bool isValidPose(const Eigen::Isometry3d& pose) {
  if (!pose.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = pose.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && R.determinant() > 0.0;
}

Eigen::Matrix3d withYaw(const Eigen::Matrix3d& rotation, double yaw) {
  // rotation = Rz(own yaw) * tilt; swap the first factor.
  return Eigen::AngleAxisd(yaw - yawOf(rotation), Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotation;
}

Eigen::Isometry3d levelFrame(const Eigen::Isometry3d& pose) {
  Eigen::Isometry3d frame(Eigen::AngleAxisd(yawOf(pose), Eigen::Vector3d::UnitZ()));
  frame.translation() = pose.translation();
  return frame;
}

Eigen::Isometry3d midFootFrame(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = 0.5 * (left.translation() + right.translation());
  frame.linear() = Eigen::AngleAxisd(meanYaw(yawOf(left), yawOf(right)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return frame;
}

Eigen::Isometry3d mapFromOdom(const Eigen::Isometry3d& true_waist, const std::array<Eigen::Isometry3d, 2>& true_soles,
                              const Eigen::Isometry3d& estimated_waist,
                              const std::array<Eigen::Isometry3d, 2>& estimated_soles) {
  Eigen::Isometry3d map_from_odom = Eigen::Isometry3d::Identity();
  map_from_odom.linear() =
      Eigen::AngleAxisd(wrapAngle(yawOf(true_waist) - yawOf(estimated_waist)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d true_middle = 0.5 * (true_soles[0].translation() + true_soles[1].translation());
  const Eigen::Vector3d estimated_middle = 0.5 * (estimated_soles[0].translation() + estimated_soles[1].translation());
  map_from_odom.translation() = true_middle - map_from_odom.linear() * estimated_middle;
  return map_from_odom;
}

}  // namespace safe_locomotion
