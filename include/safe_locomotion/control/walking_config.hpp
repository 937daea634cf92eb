// All walking / stance controller parameters in one typed struct, read from YAML
// (config/walking_controller.yaml documents every key). ROS-free.
#pragma once

#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/gait_plan.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"
#include "safe_locomotion/control/preview_controller.hpp"
#include "safe_locomotion/control/stance_mode.hpp"

#include <stdexcept>
#include <string>

namespace safe_locomotion::control {

/// Everything the driver needs to build its walking and stance controllers.
struct WalkingControllerConfig {
  PreviewControlParameters preview;  ///< preview.dt is the control period
  GaitParameters gait;
  StanceParameters stance;           ///< stance.dt == preview.dt
  BalanceParameters balance;
  IkOptions ik;
  Eigen::Vector3d cog_in_waist{0.0, 0.0, -0.02};  ///< BodyModel::cog_in_waist [m]
};

/// A configuration file is unreadable or invalid; what() names the file, key and reason.
class WalkingConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Empty string when every part is valid, else the first reason.
std::string validate(const WalkingControllerConfig& config);

/// Reads a YAML file; absent keys keep their defaults, unknown keys and bad values throw
/// WalkingConfigError (nothing is half-applied).
WalkingControllerConfig loadWalkingControllerConfig(const std::string& path);
/// Same from YAML text; `source` names it in messages.
WalkingControllerConfig parseWalkingControllerConfig(const std::string& yaml, const std::string& source = "<string>");

}  // namespace safe_locomotion::control
