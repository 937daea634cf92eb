// One foothold ascertainment trial: what was measured where (Eq. 5 inputs, Eq. 6 result). ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>

namespace safe_locomotion::safety {

/// A pose with the name of its frame.
struct StampedPose {
  std::string frame_id;
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};                 ///< [m]
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};    ///< unit quaternion
};

/// One ascertainment trial as recorded and stored (the valid ranges are in trial_validation.hpp).
struct Trial {
  std::int64_t id{0};            ///< row id, assigned on record
  double stamp{0.0};             ///< wall time [s since the Unix epoch]; 0 on record = now
  std::string label;             ///< material label, non-empty
  StampedPose foothold;          ///< where it was measured
  double delta_force{0.0};       ///< dF_z [N], > 0
  double delta_position{0.0};    ///< dP_z [m], > 0
  double stiffness{0.0};         ///< k [N/m]; 0 on record = dF_z / dP_z (Eq. 5)
  double safety_cost{0.0};       ///< c_s of this trial (Eq. 6 with the parameters at record time)
  std::string source;            ///< "ascertainment", "manual", "import:<file>", ...; "" on record = "ascertainment"
};

}  // namespace safe_locomotion::safety
