#include "safe_locomotion/ros/safety_conversions.hpp"

#include "safe_locomotion/safety/text_check.hpp"

#include <ros/time.h>
#include <tf2_eigen/tf2_eigen.h>

namespace safe_locomotion::ros_conversions {
namespace {

ros::Time toTime(double seconds_since_epoch) {
  return seconds_since_epoch > 0.0 ? ros::Time(seconds_since_epoch) : ros::Time();
}

}  // namespace

safe_locomotion::Status toMsg(const safety::Outcome& outcome) {
  safe_locomotion::Status status;
  switch (outcome.code) {
    case safety::OutcomeCode::kOk: status.code = Status::OK; break;
    case safety::OutcomeCode::kInvalidArgument: status.code = Status::INVALID_ARGUMENT; break;
    case safety::OutcomeCode::kNotFound: status.code = Status::NOT_FOUND; break;
    case safety::OutcomeCode::kStorageError: status.code = Status::STORAGE_ERROR; break;
    case safety::OutcomeCode::kConfirmationRequired: status.code = Status::CONFIRMATION_REQUIRED; break;
  }
  status.message = safety::printableText(outcome.message);  // a request may have held any bytes
  return status;
}

safe_locomotion::MaterialCost toMsg(const safety_storage::MaterialEntry& entry) {
  safe_locomotion::MaterialCost message;
  message.label = entry.label;
  message.known = entry.known;
  message.safety_cost = entry.safety_cost;
  message.stiffness = entry.stiffness;
  message.stiffness_spread = entry.stiffness_spread;
  message.trial_count = entry.trial_count;
  message.manual = entry.manual;
  message.first_update = toTime(entry.first_update);
  message.last_update = toTime(entry.last_update);
  return message;
}

safe_locomotion::AscertainmentTrial toMsg(const safety::Trial& trial) {
  safe_locomotion::AscertainmentTrial message;
  message.id = static_cast<std::uint64_t>(trial.id);
  message.stamp = toTime(trial.stamp);
  message.label = trial.label;
  message.foothold.header.frame_id = trial.foothold.frame_id;
  message.foothold.header.stamp = message.stamp;
  message.foothold.pose.position = tf2::toMsg(trial.foothold.position);
  message.foothold.pose.orientation = tf2::toMsg(trial.foothold.orientation);
  message.delta_force = trial.delta_force;
  message.delta_position = trial.delta_position;
  message.stiffness = trial.stiffness;
  message.safety_cost = trial.safety_cost;
  message.source = trial.source;
  return message;
}

safe_locomotion::MaterialCostArray toMsg(const std::vector<safety_storage::MaterialEntry>& entries,
                                         const safety::SafetyCostParameters& parameters) {
  safe_locomotion::MaterialCostArray message;
  message.header.stamp = ros::Time::now();
  message.weight = parameters.weight;
  message.stiffness_offset = parameters.stiffness_offset;
  message.materials.reserve(entries.size());
  for (const auto& entry : entries) message.materials.push_back(toMsg(entry));
  return message;
}

safety::Trial trialFromMsg(const safe_locomotion::AscertainmentTrial& message) {
  safety::Trial trial;
  trial.label = message.label;
  trial.foothold.frame_id = message.foothold.header.frame_id;
  const auto& q = message.foothold.pose.orientation;
  tf2::fromMsg(message.foothold.pose.position, trial.foothold.position);
  // Passed on as given, an all-zero (unset) quaternion included: the core refuses what is not unit.
  trial.foothold.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
  trial.delta_force = message.delta_force;
  trial.delta_position = message.delta_position;
  trial.stiffness = message.stiffness;
  trial.source = message.source;
  return trial;
}

}  // namespace safe_locomotion::ros_conversions
