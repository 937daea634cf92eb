// The only place that knows both the planner/terrain core types and their ROS messages.
#pragma once

#include "safe_locomotion/planner/footstep_types.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/sole_footprint.hpp"
#include "safe_locomotion/terrain/terrain_fusion.hpp"

#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <safe_locomotion/Footstep.h>
#include <safe_locomotion/FootstepArray.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <safe_locomotion/PlanStatistics.h>
#include <safe_locomotion/Status.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>
#include <vector>

namespace safe_locomotion::ros_conversions {

/// Thickness given to a sole's box in Footstep.dimensions [m] (the planner knows only the contact rectangle).
constexpr double kSoleThickness = 0.01;

/// Status with the core's code (the values are equal by construction) and message.
safe_locomotion::Status toMsg(planner::PlanStatus status, const std::string& message);
/// One planned foothold; pose in the map frame [m], dimensions from the sole [m].
safe_locomotion::Footstep toMsg(const planner::PlannedFootstep& step, const terrain::SoleShape& sole);
/// A step sequence stamped in `frame_id`.
safe_locomotion::FootstepArray toMsg(const std::vector<planner::PlannedFootstep>& steps,
                                     const terrain::SoleShape& sole, const std::string& frame_id);
safe_locomotion::PlanStatistics toMsg(const planner::PlanStatistics& statistics);

/// Sole centre and heading of a pose (yaw of its x axis projected on the floor) [m, rad]. False when
/// a field is not finite or the quaternion is (near) zero.
bool footPoseFromMsg(const geometry_msgs::Pose& pose, planner::FootPose2D* foot);

/// Known costs of a database table: entries with known = false, an empty label or a cost that is
/// not finite or < 0 are left out (unknown). `skipped`, when given, counts the invalid ones.
terrain::SafetyCostTable tableFromMsg(const safe_locomotion::MaterialCostArray& message, int* skipped = nullptr);

/// Points of a cloud with float32 x, y, z and a `label` field (uint8/16/32, int8/16/32 or float32),
/// transformed by `cloud_to_map`. Non-finite points are dropped. False (and `error` says why) when a
/// field is missing or has an unsupported type, or the data is shorter than its header claims.
bool labelledPointsFromMsg(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& cloud_to_map,
                           std::vector<terrain::LabelledPoint>* points, std::string* error);

/// Fills a PlanFootsteps service response or action result (same fields) from a core result.
template <typename Out>
void fillResult(const planner::PlanResult& result, const terrain::SoleShape& sole, const std::string& frame_id,
                Out* out) {
  out->status = toMsg(result.status, result.message);
  out->footsteps = toMsg(result.steps, sole, frame_id);
  out->full_plan = toMsg(result.full_plan, sole, frame_id);
  out->partial = result.partial;
  out->reaches_goal = result.reaches_goal;
  out->first_unknown_index = result.first_unknown_index;
  if (result.first_unknown_index >= 0 &&
      static_cast<std::size_t>(result.first_unknown_index) < result.full_plan.size()) {
    out->first_unknown = toMsg(result.full_plan[static_cast<std::size_t>(result.first_unknown_index)], sole);
  } else {
    out->first_unknown = safe_locomotion::Footstep();
  }
  out->statistics = toMsg(result.statistics);
}

}  // namespace safe_locomotion::ros_conversions
