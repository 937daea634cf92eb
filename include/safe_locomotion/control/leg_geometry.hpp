// Kinematic description of one 6-DoF leg (hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle
// roll), by hand or read from a URDF with urdfdom. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"
#include "safe_locomotion/robot/robot_model.hpp"

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <string>

namespace safe_locomotion::control {

/// Number of leg joints.
constexpr int kLegJoints = 6;
/// Joint angles in chain order: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll [rad].
using LegJoints = Eigen::Matrix<double, kLegJoints, 1>;

/// Leg chain with the axes z, x, y, y, y, x (joint frames parallel to the waist at q = 0). Each offset
/// is the position of the next frame in the previous joint's frame [m].
struct LegGeometry {
  Leg side{Leg::kLeft};
  Eigen::Vector3d hip_offset{0.0, 0.08, 0.0};          ///< waist frame -> hip yaw joint [m]
  Eigen::Vector3d hip_yaw_to_roll{0.0, 0.0, 0.0};      ///< hip yaw -> hip roll joint [m]
  Eigen::Vector3d hip_roll_to_pitch{0.0, 0.0, 0.0};    ///< hip roll -> hip pitch joint [m]
  Eigen::Vector3d thigh{0.0, 0.0, -0.30};              ///< hip pitch -> knee [m]
  Eigen::Vector3d shank{0.0, 0.0, -0.30};              ///< knee -> ankle pitch [m]
  Eigen::Vector3d ankle_pitch_to_roll{0.0, 0.0, 0.0};  ///< ankle pitch -> ankle roll joint [m]
  Eigen::Vector3d ankle_to_sole{0.0, 0.0, -0.08};      ///< ankle roll joint -> sole frame [m]
  LegJoints lower;                                     ///< joint lower limits [rad]
  LegJoints upper;                                     ///< joint upper limits [rad]
  std::array<std::string, kLegJoints> joint_names;     ///< joint names (URDF names when read from one)

  /// The left leg of defaultLegGeometry(): CHIDORI-like limits, names "l_hip_yaw_joint" ...
  LegGeometry();
};

/// Empty string when valid (finite, lower <= upper, non-zero thigh and shank), else why not.
std::string validate(const LegGeometry& geometry);

/// The test geometry: hip width 0.16 m, thigh and shank 0.30 m, ankle to sole 0.08 m, limits of a
/// CHIDORI-like leg (right leg mirrored), joint names "l_hip_yaw_joint" ... / "r_...".
LegGeometry defaultLegGeometry(Leg side);

/// The URDF cannot give a leg of the supported structure; what() says why.
class LegGeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Link names that delimit a leg in a URDF.
struct LegUrdfNames {
  std::string waist_link{"waist"};  ///< the frame IK works in
  std::string sole_link;            ///< "" = "l_sole" / "r_sole" by side
};

/// Reads the chain waist -> sole from a URDF file: the six revolute joints' origins (fixed joints in
/// between folded in), axes and limits. Throws LegGeometryError when the file cannot be parsed, the
/// chain is missing, has other than six revolute joints, non-zero joint rotations, or axes other than
/// z, x, y, y, y, x.
LegGeometry legGeometryFromUrdf(const std::string& urdf_path, Leg side, const LegUrdfNames& names = {});
/// Same, from the parsed robot model (the robot description's): no second URDF parse.
LegGeometry legGeometryFromModel(const robot::RobotModel& model, Leg side, const LegUrdfNames& names = {});
/// Same, from URDF text.
LegGeometry legGeometryFromUrdfString(const std::string& urdf_xml, Leg side, const LegUrdfNames& names = {});

}  // namespace safe_locomotion::control
