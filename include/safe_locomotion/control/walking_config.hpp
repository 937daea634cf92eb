// All walking / stance controller parameters in one typed struct, read from YAML
// (config/walking_controller.yaml documents every key). ROS-free.
#pragma once

#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/gait_plan.hpp"
#include "safe_locomotion/control/cop_stabilizer.hpp"
#include "safe_locomotion/control/landing_feedback.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"
#include "safe_locomotion/control/preview_controller.hpp"
#include "safe_locomotion/control/stance_mode.hpp"

#include <stdexcept>
#include <string>

namespace safe_locomotion::control {

/// Feed-forward of the legs' own compliance: the legs (drive train and sole rubber) give under load
/// like a spring, so each leg is commanded longer by the sag its planned load causes (without it the
/// robot rolls toward the loaded foot when it shifts its weight). The planned, not the measured, load
/// is used: extending a leg by its measured force closes a loop of gain one and makes the robot hop.
struct ComplianceCompensation {
  double leg_compliance{0.0};  ///< sole sag per unit of normal force along the sole z axis [m/N], >= 0; 0: off
  double robot_weight{657.0};  ///< M g, the load shared between the feet [N], > 0
  double filter_time{0.02};    ///< time constant of the low-pass on the planned load [s], >= 0
  /// Ankle stabiliser: each loaded sole is turned by sole_tilt_gain * lean + sole_tilt_damping *
  /// d(lean)/dt of the waist (IMU). A loaded sole tilts on its rubber (CHIDORI: ~840 N m/rad, barely
  /// above m g z_c), so the body rocks slowly and far on it; this stiffens and damps that rocking.
  double sole_tilt_gain{0.0};     ///< [-], in [-2, 2]; 0: off
  double sole_tilt_damping{0.0};  ///< [s], in [-1, 1]
  double tilt_filter_time{0.01};  ///< low-pass on the commanded sole turn [s], >= 0
};

/// Everything the driver needs to build its walking and stance controllers.
struct WalkingControllerConfig {
  PreviewControlParameters preview;  ///< preview.dt is the control period
  GaitParameters gait;
  StanceParameters stance;           ///< stance.dt == preview.dt
  BalanceParameters balance;
  IkOptions ik;
  ComplianceCompensation compliance;
  LandingFeedbackParameters landing;
  CopStabilizerParameters cop;       ///< DCM feedback on the single-support sole's CoP (walking only)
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
