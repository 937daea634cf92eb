#include "safe_locomotion/safety/trial_validation.hpp"

#include <cmath>
#include <sstream>

namespace safe_locomotion::safety {
namespace {

std::string number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

std::string validatePose(const StampedPose& pose) {
  if (!pose.position.allFinite()) return "foothold position must be finite [m]";
  const double norm = pose.orientation.coeffs().norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    return "foothold orientation must be a unit quaternion, its norm is " + number(norm);
  }
  return {};
}

}  // namespace

std::string validateNewTrial(const Trial& trial) {
  if (trial.label.empty()) return "label must not be empty";
  if (!std::isfinite(trial.stamp) || trial.stamp < 0.0) {
    return "stamp must be finite and >= 0 [s] (0 = now), got " + number(trial.stamp);
  }
  if (!std::isfinite(trial.delta_force) || trial.delta_force <= 0.0) {
    return "delta_force must be finite and > 0 [N], got " + number(trial.delta_force);
  }
  if (!std::isfinite(trial.delta_position) || trial.delta_position <= 0.0) {
    return "delta_position must be finite and > 0 [m], got " + number(trial.delta_position);
  }
  if (trial.stiffness != 0.0) {
    if (!std::isfinite(trial.stiffness) || trial.stiffness < 0.0) {
      return "stiffness must be finite and > 0 [N/m] (0 = dF/dP), got " + number(trial.stiffness);
    }
    const double eq5 = trial.delta_force / trial.delta_position;
    if (std::abs(trial.stiffness - eq5) > kStiffnessTolerance * eq5) {
      return "stiffness " + number(trial.stiffness) + " N/m differs from dF/dP = " + number(eq5) +
             " N/m by more than 2 %";
    }
  }
  return validatePose(trial.foothold);
}

std::string validateStoredTrial(const Trial& trial) {
  if (!std::isfinite(trial.stamp) || trial.stamp <= 0.0) {
    return "stamp must be finite and > 0 [s since the Unix epoch], got " + number(trial.stamp);
  }
  if (!std::isfinite(trial.stiffness) || trial.stiffness <= 0.0) {
    return "stiffness must be finite and > 0 [N/m], got " + number(trial.stiffness);
  }
  if (!std::isfinite(trial.safety_cost) || trial.safety_cost < 0.0) {
    return "safety_cost must be finite and >= 0, got " + number(trial.safety_cost);
  }
  if (trial.source.empty()) return "source must not be empty";
  return validateNewTrial(trial);
}

std::string validateManualCost(double safety_cost) {
  if (!std::isfinite(safety_cost) || safety_cost < 0.0) {
    return "safety cost must be finite and >= 0, got " + number(safety_cost);
  }
  return {};
}

}  // namespace safe_locomotion::safety
