#include "safe_locomotion/common/status.hpp"

namespace safe_locomotion {

const char* statusName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "OK";
    case StatusCode::kInvalidArgument: return "INVALID_ARGUMENT";
    case StatusCode::kUnknownFrame: return "UNKNOWN_FRAME";
    case StatusCode::kNotFound: return "NOT_FOUND";
    case StatusCode::kStorageError: return "STORAGE_ERROR";
    case StatusCode::kConfirmationRequired: return "CONFIRMATION_REQUIRED";
    case StatusCode::kBusy: return "BUSY";
    case StatusCode::kPreempted: return "PREEMPTED";
    case StatusCode::kInternalError: return "INTERNAL_ERROR";
    case StatusCode::kTimeout: return "TIMEOUT";
    case StatusCode::kEmptyMap: return "EMPTY_MAP";
    case StatusCode::kStartOffMap: return "START_OFF_MAP";
    case StatusCode::kStartUnsupported: return "START_UNSUPPORTED";
    case StatusCode::kGoalOffMap: return "GOAL_OFF_MAP";
    case StatusCode::kGoalInObstacle: return "GOAL_IN_OBSTACLE";
    case StatusCode::kNoPath: return "NO_PATH";
    case StatusCode::kPartialPlan: return "PARTIAL_PLAN";
    case StatusCode::kNoContact: return "NO_CONTACT";
    case StatusCode::kNotConverged: return "NOT_CONVERGED";
    case StatusCode::kNonpositiveDisplacement: return "NONPOSITIVE_DISPLACEMENT";
    case StatusCode::kSteppingLimit: return "STEPPING_LIMIT";
    case StatusCode::kBalanceLimit: return "BALANCE_LIMIT";
    case StatusCode::kFootholdCollapsed: return "FOOTHOLD_COLLAPSED";
    case StatusCode::kSensorTimeout: return "SENSOR_TIMEOUT";
    case StatusCode::kFallDetected: return "FALL_DETECTED";
    case StatusCode::kUnreachableStep: return "UNREACHABLE_STEP";
    case StatusCode::kRobotNotReady: return "ROBOT_NOT_READY";
  }
  return "";
}

}  // namespace safe_locomotion
