#include "safe_locomotion/safety/trial_validation.hpp"

#include "safe_locomotion/safety/text_check.hpp"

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

// NaN fails every comparison, so a NaN is never inside a range.
bool inRange(double value, double low, double high) { return value >= low && value <= high; }

std::string range(double low, double high, const char* unit) {
  return "[" + number(low) + ", " + number(high) + "]" + (unit[0] != '\0' ? std::string(" ") + unit : "");
}

std::string outOfRange(const char* field, double value, double low, double high, const char* unit) {
  return std::string(field) + " must be in " + range(low, high, unit) + ", got " + number(value);
}

std::string validatePose(const StampedPose& pose) {
  std::string problem = validateText("foothold frame_id", pose.frame_id, kMaxFrameIdBytes, true);
  if (!problem.empty()) return problem;
  for (int axis = 0; axis < 3; ++axis) {
    const double value = pose.position[axis];
    if (!inRange(value, -kMaxPositionMagnitude, kMaxPositionMagnitude)) {
      const std::string field = std::string("foothold position ") + "xyz"[axis];
      return outOfRange(field.c_str(), value, -kMaxPositionMagnitude, kMaxPositionMagnitude, "m");
    }
  }
  const double norm = pose.orientation.coeffs().norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    return "foothold orientation must be a unit quaternion, its norm is " + number(norm);
  }
  return {};
}

}  // namespace

std::string validateText(const std::string& field, const std::string& text, std::size_t max_bytes,
                         bool may_be_empty) {
  if (text.empty()) return may_be_empty ? std::string() : field + " must not be empty";
  if (text.size() > max_bytes) {
    return field + " must be at most " + std::to_string(max_bytes) + " bytes, got " + std::to_string(text.size());
  }
  const std::string problem = textProblem(text);
  return problem.empty() ? problem : field + " " + problem;
}

std::string validateLabel(const std::string& label) { return validateText("label", label, kMaxLabelBytes, false); }

std::string validateNewTrial(const Trial& trial) {
  std::string problem = validateLabel(trial.label);
  if (!problem.empty()) return problem;
  if (!std::isfinite(trial.stamp) || trial.stamp < 0.0) {
    return "stamp must be finite and >= 0 [s] (0 = now), got " + number(trial.stamp);
  }
  if (!inRange(trial.delta_force, kMinDeltaForce, kMaxDeltaForce)) {
    return outOfRange("delta_force", trial.delta_force, kMinDeltaForce, kMaxDeltaForce, "N");
  }
  if (!inRange(trial.delta_position, kMinDeltaPosition, kMaxDeltaPosition)) {
    return outOfRange("delta_position", trial.delta_position, kMinDeltaPosition, kMaxDeltaPosition, "m");
  }
  const double eq5 = trial.delta_force / trial.delta_position;  // finite: both are in range
  if (trial.stiffness != 0.0) {
    if (!inRange(trial.stiffness, kMinStiffness, kMaxStiffness)) {
      return outOfRange("stiffness", trial.stiffness, kMinStiffness, kMaxStiffness, "N/m") + " (0 = dF/dP)";
    }
    if (std::abs(trial.stiffness - eq5) > kStiffnessTolerance * eq5) {
      return "stiffness " + number(trial.stiffness) + " N/m differs from dF/dP = " + number(eq5) +
             " N/m by more than 2 %";
    }
  }
  if (!inRange(eq5, kMinStiffness, kMaxStiffness)) {
    return outOfRange("dF/dP (Eq. 5)", eq5, kMinStiffness, kMaxStiffness, "N/m");
  }
  problem = validateText("source", trial.source, kMaxSourceBytes, true);
  if (!problem.empty()) return problem;
  return validatePose(trial.foothold);
}

std::string validateStoredTrial(const Trial& trial) {
  if (!std::isfinite(trial.stamp) || trial.stamp <= 0.0) {
    return "stamp must be finite and > 0 [s since the Unix epoch], got " + number(trial.stamp);
  }
  if (!inRange(trial.stiffness, kMinStiffness, kMaxStiffness)) {
    return outOfRange("stiffness", trial.stiffness, kMinStiffness, kMaxStiffness, "N/m");
  }
  if (!std::isfinite(trial.safety_cost) || trial.safety_cost < 0.0) {
    return "safety_cost must be finite and >= 0, got " + number(trial.safety_cost);
  }
  if (trial.source.empty()) return "source must not be empty";
  return validateNewTrial(trial);
}

std::string validateManualCost(double safety_cost) {
  if (!inRange(safety_cost, 0.0, kMaxManualCost)) return outOfRange("safety cost", safety_cost, 0.0, kMaxManualCost, "");
  return {};
}

std::string validateManualStiffness(double stiffness) {
  if (!inRange(stiffness, kMinStiffness, kMaxStiffness)) {
    return outOfRange("manual stiffness", stiffness, kMinStiffness, kMaxStiffness, "N/m");
  }
  return {};
}

}  // namespace safe_locomotion::safety
