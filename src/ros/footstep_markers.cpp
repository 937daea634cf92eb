// rviz markers of a footstep plan.
#include "safe_locomotion/ros/footstep_markers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace safe_locomotion {

std_msgs::ColorRGBA footstepColor(double safety_cost, bool known, double max_cost) {
  std_msgs::ColorRGBA color;
  color.a = 0.85f;
  if (!known) {
    color.r = 1.0f;
    color.g = 0.0f;
    color.b = 1.0f;
    return color;
  }
  const double t = max_cost > 0.0 && std::isfinite(safety_cost) ? std::clamp(safety_cost / max_cost, 0.0, 1.0) : 0.0;
  color.r = static_cast<float>(t);
  color.g = static_cast<float>(1.0 - t);
  color.b = 0.0f;
  return color;
}

visualization_msgs::MarkerArray footstepMarkers(const FootstepArray& full_plan, int first_unknown_index,
                                                double max_cost, double start_mid_x, double start_mid_y,
                                                double start_mid_z) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header = full_plan.header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);

  visualization_msgs::Marker base;
  base.header = full_plan.header;
  base.action = visualization_msgs::Marker::ADD;
  base.pose.orientation.w = 1.0;
  int id = 0;
  for (std::size_t i = 0; i < full_plan.footsteps.size(); ++i) {
    const Footstep& step = full_plan.footsteps[i];
    visualization_msgs::Marker sole = base;
    sole.ns = "soles";
    sole.id = id++;
    sole.type = visualization_msgs::Marker::CUBE;
    sole.pose = step.pose;
    sole.pose.position.z += 0.5 * step.dimensions.z;  // the pose is the sole's bottom face
    sole.scale = step.dimensions;
    sole.color = footstepColor(step.safety_cost, step.known, max_cost);
    out.markers.push_back(sole);

    visualization_msgs::Marker label = base;
    label.ns = "labels";
    label.id = sole.id;
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.pose.position = step.pose.position;
    label.pose.position.z += 0.05;
    label.scale.z = 0.04;
    label.color.r = label.color.g = label.color.b = label.color.a = 1.0f;
    char text[96];
    if (step.known) {
      std::snprintf(text, sizeof(text), "%zu %s %.2f", i, step.material.c_str(), step.safety_cost);
    } else {
      std::snprintf(text, sizeof(text), "%zu %s ?", i, step.material.c_str());
    }
    label.text = text;
    out.markers.push_back(label);
  }

  const int count = static_cast<int>(full_plan.footsteps.size());
  if (first_unknown_index >= 0 && first_unknown_index < count) {
    // Halfway point: the stance after the last step before the unknown foothold.
    double x = start_mid_x, y = start_mid_y, z = start_mid_z;
    if (first_unknown_index >= 1) {
      const Footstep& last = full_plan.footsteps[static_cast<std::size_t>(first_unknown_index - 1)];
      x = last.pose.position.x;
      y = last.pose.position.y;
      z = last.pose.position.z;
    }
    visualization_msgs::Marker sphere = base;
    sphere.ns = "halfway";
    sphere.id = 0;
    sphere.type = visualization_msgs::Marker::SPHERE;
    sphere.pose.position.x = x;
    sphere.pose.position.y = y;
    sphere.pose.position.z = z + 0.1;
    sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.08;
    sphere.color.r = 1.0f;
    sphere.color.g = 0.0f;
    sphere.color.b = 1.0f;
    sphere.color.a = 1.0f;
    out.markers.push_back(sphere);

    const Footstep& unknown = full_plan.footsteps[static_cast<std::size_t>(first_unknown_index)];
    visualization_msgs::Marker text = base;
    text.ns = "halfway";
    text.id = 1;
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.pose.position = sphere.pose.position;
    text.pose.position.z += 0.1;
    text.scale.z = 0.06;
    text.color = sphere.color;
    text.text = "halfway: ascertain " + (unknown.material.empty() ? std::string("unlabelled") : unknown.material);
    out.markers.push_back(text);
  }
  return out;
}

}  // namespace safe_locomotion
