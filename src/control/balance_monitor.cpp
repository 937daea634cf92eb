#include "safe_locomotion/control/balance_monitor.hpp"

#include "safe_locomotion/control/support_polygon.hpp"

#include <cmath>
#include <utility>

namespace safe_locomotion::control {

std::string validate(const BalanceParameters& p) {
  if (!std::isfinite(p.contact_force_threshold) || p.contact_force_threshold <= 0.0)
    return "contact_force_threshold must be a finite number > 0 [N]";
  return "";
}

FootZmp footZmp(const FootWrench& foot, const BalanceParameters& parameters) {
  FootZmp out;
  const Eigen::Matrix3d R = foot.sensor_pose.linear();
  const Eigen::Vector3d f = R * foot.force;   // world axes
  const Eigen::Vector3d tau = R * foot.torque;
  const Eigen::Vector3d s = foot.sensor_pose.translation();
  const double z_sole = foot.sole_pose.translation().z();
  out.normal_force = f.z();
  out.zmp << s.head<2>(), z_sole;
  if (!(f.z() > parameters.contact_force_threshold)) return out;
  out.contact = true;
  // Moments about the ZMP vanish: tau + (s - p) x f has no horizontal component (Kajita Eq. 3.26).
  const double h = s.z() - z_sole;
  out.zmp.x() = s.x() + (-tau.y() - h * f.x()) / f.z();
  out.zmp.y() = s.y() + (tau.x() - h * f.y()) / f.z();
  return out;
}

BalanceState evaluateBalance(const std::array<FootWrench, 2>& feet, const BalanceParameters& parameters) {
  BalanceState state;
  for (const FootWrench& foot : feet) {
    if (!foot.force.allFinite() || !foot.torque.allFinite() || !isValidPose(foot.sensor_pose) ||
        !isValidPose(foot.sole_pose) || !foot.sole_size.allFinite() || (foot.sole_size.array() <= 0.0).any()) {
      state.message = "non-finite wrench, invalid pose or sole size";
      return state;
    }
  }
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(8);  // both soles' corners: one allocation a tick, not four
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < 2; ++j) {
    state.feet[j] = footZmp(feet[j], parameters);
    if (!state.feet[j].contact) continue;
    weighted += state.feet[j].normal_force * state.feet[j].zmp;
    state.total_normal_force += state.feet[j].normal_force;
    for (const Eigen::Vector2d& corner : soleCorners(feet[j].sole_pose, feet[j].sole_size)) corners.push_back(corner);
  }
  if (state.total_normal_force <= 0.0) {
    state.message = "no foot in contact (normal force below the threshold on both)";
    return state;
  }
  state.valid = true;
  state.zmp = weighted / state.total_normal_force;
  state.support_polygon = convexHull(std::move(corners));
  state.margin = signedDistance(state.support_polygon, state.zmp.head<2>());
  return state;
}

}  // namespace safe_locomotion::control
