// The simulator builds its robot from the one robot model (robot/robot_model.hpp).
#pragma once

#include "safe_locomotion/robot/robot_model.hpp"

namespace safe_locomotion::sim {

using robot::JointInfo;
using robot::LinkGeometry;
using robot::LinkInfo;
using robot::RobotModel;
using robot::RobotModelError;

}  // namespace safe_locomotion::sim
