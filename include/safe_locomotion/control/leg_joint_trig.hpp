// Sines and cosines of a leg's six joint angles, remembered per thread: a control tick turns the
// leg chain (forward kinematics) and the mass model (COG) by the same measured and solved angles,
// and sin/cos were a third of their cost. ROS-free.
#pragma once

#include "safe_locomotion/control/leg_geometry.hpp"

#include <array>

namespace safe_locomotion::control {

/// std::sin and std::cos of each joint angle.
struct LegJointTrig {
  std::array<double, kLegJoints> sin;
  std::array<double, kLegJoints> cos;
};

/// The same numbers as std::sin(q(i)) and std::cos(q(i)); the last 8 answers per thread are kept,
/// keyed by the angles' bits.
LegJointTrig legJointTrig(const LegJoints& q);

}  // namespace safe_locomotion::control
