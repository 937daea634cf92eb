// Conversions between the planner/terrain core types and the ROS messages.
#include "safe_locomotion/ros/planner_conversions.hpp"

#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <cstring>

namespace safe_locomotion::ros_conversions {

safe_locomotion::Status toMsg(planner::PlanStatus status, const std::string& message) {
  safe_locomotion::Status out;
  out.code = static_cast<std::uint8_t>(status);
  out.message = message;
  return out;
}

safe_locomotion::Footstep toMsg(const planner::PlannedFootstep& step, const terrain::SoleShape& sole) {
  safe_locomotion::Footstep out;
  out.leg = step.leg == planner::Leg::kLeft ? safe_locomotion::Footstep::LEFT : safe_locomotion::Footstep::RIGHT;
  out.pose.position.x = step.pose.x;
  out.pose.position.y = step.pose.y;
  out.pose.position.z = step.z;
  out.pose.orientation = tf2::toMsg(step.orientation.normalized());
  out.dimensions.x = sole.length;
  out.dimensions.y = sole.width;
  out.dimensions.z = kSoleThickness;
  out.material = step.material;
  out.safety_cost = step.safety_cost;
  out.known = step.known;
  out.swing_height = step.swing_height;
  return out;
}

safe_locomotion::FootstepArray toMsg(const std::vector<planner::PlannedFootstep>& steps,
                                     const terrain::SoleShape& sole, const std::string& frame_id) {
  safe_locomotion::FootstepArray out;
  out.header.frame_id = frame_id;
  out.header.stamp = ros::Time::now();
  out.footsteps.reserve(steps.size());
  for (const planner::PlannedFootstep& step : steps) out.footsteps.push_back(toMsg(step, sole));
  return out;
}

safe_locomotion::PlanStatistics toMsg(const planner::PlanStatistics& statistics) {
  safe_locomotion::PlanStatistics out;
  out.expansions = statistics.expansions;
  out.generated = statistics.generated;
  out.path_cost = statistics.path_cost;
  out.suboptimality_bound = statistics.suboptimality_bound;
  out.heuristic = statistics.heuristic;
  out.time_total = statistics.time_total;
  out.time_terrain = statistics.time_terrain;
  out.time_safety = statistics.time_safety;
  // The message has no heuristic field: its precomputation counts as search.
  out.time_search = statistics.time_search + statistics.time_heuristic;
  return out;
}

bool footPoseFromMsg(const geometry_msgs::Pose& pose, planner::FootPose2D* foot) {
  const double values[] = {pose.position.x,    pose.position.y,    pose.position.z,    pose.orientation.w,
                           pose.orientation.x, pose.orientation.y, pose.orientation.z};
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  const Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  if (q.norm() < 1e-6) return false;
  const Eigen::Vector3d x_axis = q.normalized() * Eigen::Vector3d::UnitX();
  if (std::hypot(x_axis.x(), x_axis.y()) < 1e-6) return false;  // x axis vertical: no heading
  foot->x = pose.position.x;
  foot->y = pose.position.y;
  foot->yaw = std::atan2(x_axis.y(), x_axis.x());
  return true;
}

terrain::SafetyCostTable tableFromMsg(const safe_locomotion::MaterialCostArray& message, int* skipped) {
  terrain::SafetyCostTable table;
  int bad = 0;
  for (const safe_locomotion::MaterialCost& material : message.materials) {
    if (!material.known) continue;
    if (!table.set(material.label, material.safety_cost)) ++bad;
  }
  if (skipped) *skipped = bad;
  return table;
}

namespace {

const sensor_msgs::PointField* findField(const sensor_msgs::PointCloud2& cloud, const std::string& name) {
  for (const sensor_msgs::PointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

template <typename T>
T readAs(const std::uint8_t* data) {
  T value;
  std::memcpy(&value, data, sizeof(T));
  return value;
}

/// Label of a point as an index; false when negative or not finite.
bool readLabel(const std::uint8_t* data, std::uint8_t datatype, std::uint32_t* label) {
  double value = 0.0;
  switch (datatype) {
    case sensor_msgs::PointField::UINT8: value = readAs<std::uint8_t>(data); break;
    case sensor_msgs::PointField::INT8: value = readAs<std::int8_t>(data); break;
    case sensor_msgs::PointField::UINT16: value = readAs<std::uint16_t>(data); break;
    case sensor_msgs::PointField::INT16: value = readAs<std::int16_t>(data); break;
    case sensor_msgs::PointField::UINT32: value = readAs<std::uint32_t>(data); break;
    case sensor_msgs::PointField::INT32: value = readAs<std::int32_t>(data); break;
    case sensor_msgs::PointField::FLOAT32: value = std::round(readAs<float>(data)); break;
    case sensor_msgs::PointField::FLOAT64: value = std::round(readAs<double>(data)); break;
    default: return false;
  }
  if (!std::isfinite(value) || value < 0.0 || value > 4294967295.0) return false;
  *label = static_cast<std::uint32_t>(value);
  return true;
}

std::size_t fieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case sensor_msgs::PointField::INT8:
    case sensor_msgs::PointField::UINT8: return 1;
    case sensor_msgs::PointField::INT16:
    case sensor_msgs::PointField::UINT16: return 2;
    case sensor_msgs::PointField::FLOAT64: return 8;
    default: return 4;
  }
}

}  // namespace

bool labelledPointsFromMsg(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& cloud_to_map,
                           std::vector<terrain::LabelledPoint>* points, std::string* error) {
  points->clear();
  if (cloud.is_bigendian) {
    *error = "big-endian clouds are not supported";
    return false;
  }
  const sensor_msgs::PointField* xyz[3] = {findField(cloud, "x"), findField(cloud, "y"), findField(cloud, "z")};
  const sensor_msgs::PointField* label = findField(cloud, "label");
  for (const sensor_msgs::PointField* field : xyz) {
    if (!field || field->datatype != sensor_msgs::PointField::FLOAT32) {
      *error = "the cloud needs float32 fields x, y and z";
      return false;
    }
  }
  if (!label || label->datatype < sensor_msgs::PointField::INT8 || label->datatype > sensor_msgs::PointField::FLOAT64) {
    *error = "the cloud needs a numeric field 'label'";
    return false;
  }
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  const std::size_t needed_row = static_cast<std::size_t>(cloud.width) * cloud.point_step;
  std::size_t largest_offset = 0;
  for (const sensor_msgs::PointField* field : {xyz[0], xyz[1], xyz[2], label}) {
    largest_offset = std::max(largest_offset, field->offset + fieldSize(field->datatype));
  }
  if (largest_offset > cloud.point_step || cloud.row_step < needed_row ||
      cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height) {
    *error = "the cloud's data is shorter than its fields, width and height claim";
    return false;
  }
  points->reserve(count);
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* row_data = cloud.data.data() + static_cast<std::size_t>(row) * cloud.row_step;
    for (std::uint32_t column = 0; column < cloud.width; ++column) {
      const std::uint8_t* p = row_data + static_cast<std::size_t>(column) * cloud.point_step;
      const Eigen::Vector3d local(readAs<float>(p + xyz[0]->offset), readAs<float>(p + xyz[1]->offset),
                                  readAs<float>(p + xyz[2]->offset));
      std::uint32_t index = 0;
      if (!local.allFinite() || !readLabel(p + label->offset, label->datatype, &index)) continue;
      const Eigen::Vector3d m = cloud_to_map * local;
      points->push_back(terrain::LabelledPoint{static_cast<float>(m.x()), static_cast<float>(m.y()),
                                               static_cast<float>(m.z()), index});
    }
  }
  error->clear();
  return true;
}

}  // namespace safe_locomotion::ros_conversions
