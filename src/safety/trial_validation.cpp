#include "safe_locomotion/safety/trial_validation.hpp"

#include <cmath>
#include <cstdint>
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

// Length of the UTF-8 sequence starting with `lead` (0: not a valid lead byte).
int sequenceLength(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

// Decodes one sequence of `length` bytes at `bytes` (continuation bytes already checked).
std::uint32_t codePoint(const unsigned char* bytes, int length) {
  if (length == 1) return bytes[0];
  std::uint32_t value = bytes[0] & (0x7F >> length);
  for (int i = 1; i < length; ++i) value = (value << 6) | (bytes[i] & 0x3F);
  return value;
}

// Empty when `text` is well-formed UTF-8 (shortest forms, no surrogates) without control characters.
std::string textProblem(const std::string& text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    const int length = sequenceLength(bytes[i]);
    if (length == 0 || i + static_cast<std::size_t>(length) > size) {
      return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    }
    for (int k = 1; k < length; ++k) {
      if ((bytes[i + k] & 0xC0) != 0x80) return "is not valid UTF-8 (byte " + std::to_string(i + k) + ")";
    }
    const std::uint32_t point = codePoint(bytes + i, length);
    const bool overlong = (length == 3 && point < 0x800) || (length == 4 && point < 0x10000);
    if (overlong || (point >= 0xD800 && point <= 0xDFFF) || point > 0x10FFFF) {
      return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    }
    if (point < 0x20 || point == 0x7F) {
      return "must not contain control characters (character " + std::to_string(point) + " at byte " +
             std::to_string(i) + ")";
    }
    i += static_cast<std::size_t>(length);
  }
  return {};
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
