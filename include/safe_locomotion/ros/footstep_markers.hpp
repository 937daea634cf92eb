// rviz markers of a footstep plan: soles as cubes coloured by safety cost (green = 0 to red = c_max),
// unknown footholds magenta, the halfway point (where the plan is cut before the first unknown
// foothold) as a sphere with a text. The array starts with DELETEALL so a new plan clears the old one.
#pragma once

#include <safe_locomotion/FootstepArray.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/MarkerArray.h>

namespace safe_locomotion {

/// Colour of a foothold: magenta when unknown, else green (cost 0) to red (cost >= max_cost [-]).
std_msgs::ColorRGBA footstepColor(double safety_cost, bool known, double max_cost);

/// Markers of `full_plan` (in its header's frame). `first_unknown_index` < 0: no halfway point;
/// else the halfway point is the last step before it (the start feet' mid-point when it is 0, given
/// by `start_mid_x`, `start_mid_y`, `start_mid_z` [m]).
visualization_msgs::MarkerArray footstepMarkers(const FootstepArray& full_plan, int first_unknown_index,
                                                double max_cost, double start_mid_x, double start_mid_y,
                                                double start_mid_z);

}  // namespace safe_locomotion
