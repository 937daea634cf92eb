// footstep_planner: plans safe footsteps on a scenario or fused terrain map (see README.md).
#include "safe_locomotion/ros/footstep_planner_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "footstep_planner");
  safe_locomotion::FootstepPlannerRos node(ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  ros::spin();
  return 0;
}
