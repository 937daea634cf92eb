// The one status code of every core library: the same numbers as msg/Status.msg (a gtest checks
// them against the file), so a ROS wrapper copies a core result into a response without a table.
// ROS-free.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

namespace safe_locomotion {

enum class StatusCode : std::uint8_t {
  // general
  kOk = 0,
  kInvalidArgument = 1,
  kUnknownFrame = 2,
  kNotFound = 3,
  kStorageError = 4,
  kConfirmationRequired = 5,
  kBusy = 6,
  kPreempted = 7,
  kInternalError = 8,
  kTimeout = 9,
  // footstep planning
  kEmptyMap = 20,
  kStartOffMap = 21,
  kStartUnsupported = 22,
  kGoalOffMap = 23,
  kGoalInObstacle = 24,
  kNoPath = 25,
  kPartialPlan = 26,
  // foothold ascertainment and stiffness (Eq. 5)
  kNoContact = 40,
  kNotConverged = 41,
  kNonpositiveDisplacement = 42,
  kSteppingLimit = 43,
  kBalanceLimit = 44,
  kFootholdCollapsed = 45,
  kSensorTimeout = 46,
  // walking / simulation
  kFallDetected = 60,
  kUnreachableStep = 61,
  kRobotNotReady = 62,
};

/// The constant's name in msg/Status.msg ("OK", "INVALID_ARGUMENT", ...); "" for a number it lacks.
const char* statusName(StatusCode code);

/// A code with its human-readable message.
struct Outcome {
  StatusCode code{StatusCode::kOk};
  std::string message;

  static Outcome ok(std::string message = "") { return {StatusCode::kOk, std::move(message)}; }
  bool isOk() const { return code == StatusCode::kOk; }
};

}  // namespace safe_locomotion
