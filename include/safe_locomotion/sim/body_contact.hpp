// A contact of the robot's body other than its soles (ground truth of the simulation). ROS-free.
#pragma once

#include <Eigen/Core>

#include <string>

namespace safe_locomotion::sim {

/// All the contact points of one robot link with one object (or a link of the other leg) in a step.
struct BodyContact {
  std::string link;    ///< URDF link that touches
  std::string object;  ///< scenario object, "floor", or the other leg's URDF link
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};     ///< total force on the link, world frame [N]
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< mean of the contact points, world [m]
  int points{0};       ///< contact points
};

}  // namespace safe_locomotion::sim
