// Measured ZMP from the soles' 6-axis force/torque sensors, against the support polygon. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace safe_locomotion::control {

/// One foot's force/torque reading and where the foot is.
struct FootWrench {
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};   ///< in the sensor frame; the ground's push on the foot
                                                    ///< as the sensor passes it on (+z when standing) [N]
  Eigen::Vector3d torque{Eigen::Vector3d::Zero()};  ///< in the sensor frame, about its origin [N m]
  Eigen::Isometry3d sensor_pose{Eigen::Isometry3d::Identity()};  ///< sensor frame in the world [m]
  Eigen::Isometry3d sole_pose{Eigen::Isometry3d::Identity()};    ///< sole frame in the world [m]
  Eigen::Vector2d sole_size{0.22, 0.13};  ///< sole rectangle, x length and y width, centred on the sole frame [m]
};

/// Parameters of the balance monitor.
struct BalanceParameters {
  double contact_force_threshold{50.0};  ///< a foot is in contact above this normal force [N] (hrpsys Stabilizer)
};

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const BalanceParameters& parameters);

/// One foot's share.
struct FootZmp {
  bool contact{false};                           ///< normal force above the threshold
  double normal_force{0.0};                      ///< world-vertical force [N]
  Eigen::Vector3d zmp{Eigen::Vector3d::Zero()};  ///< on the horizontal plane through the sole origin [m]
};

/// The balance state of one tick.
struct BalanceState {
  bool valid{false};                   ///< at least one foot in contact (else zmp/margin are meaningless)
  Eigen::Vector3d zmp{Eigen::Vector3d::Zero()};  ///< combined ZMP, z = force-weighted sole height [m]
  double total_normal_force{0.0};      ///< [N]
  std::array<FootZmp, 2> feet;         ///< by index(Leg)
  std::vector<Eigen::Vector2d> support_polygon;  ///< convex hull of the contacting soles, counter-clockwise [m]
  double margin{0.0};  ///< signed distance of the ZMP to the polygon edge, > 0 inside [m]
  std::string message;  ///< why not valid
};

/// ZMP of one foot: with the wrench (f, tau) at the sensor origin s in world axes and h = s_z - z_sole,
/// p_x = s_x + (-tau_y - h f_x) / f_z, p_y = s_y + (tau_x - h f_y) / f_z (Kajita's book, Eq. 3.26).
FootZmp footZmp(const FootWrench& foot, const BalanceParameters& parameters);

/// Combines both feet: p = sum_j f_zj p_j / sum_j f_zj over the contacting feet, the support polygon
/// and the ZMP's margin. Non-finite input gives valid = false with a message.
BalanceState evaluateBalance(const std::array<FootWrench, 2>& feet, const BalanceParameters& parameters);

}  // namespace safe_locomotion::control
