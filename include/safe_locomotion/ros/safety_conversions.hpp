// The only place that knows both the safety core types and their ROS messages.
#pragma once

#include "safe_locomotion/safety/outcome.hpp"
#include "safe_locomotion/safety_storage/safety_cost_database.hpp"

#include <safe_locomotion/AscertainmentTrial.h>
#include <safe_locomotion/MaterialCost.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <safe_locomotion/Status.h>

#include <vector>

namespace safe_locomotion::ros_conversions {

safe_locomotion::Status toMsg(const safety::Outcome& outcome);
safe_locomotion::MaterialCost toMsg(const safety_storage::MaterialEntry& entry);
safe_locomotion::AscertainmentTrial toMsg(const safety::Trial& trial);
safe_locomotion::MaterialCostArray toMsg(const std::vector<safety_storage::MaterialEntry>& entries,
                                         const safety::SafetyCostParameters& parameters);

/// The request fields of a trial (label, pose, dF, dP, k, source); id, stamp and cost stay 0.
safety::Trial trialFromMsg(const safe_locomotion::AscertainmentTrial& message);

}  // namespace safe_locomotion::ros_conversions
