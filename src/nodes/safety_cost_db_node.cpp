// safety_cost_db: owns the SQLite safety-cost database and serves it (see README.md).
#include "safe_locomotion/ros/safety_cost_db_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "safety_cost_db");
  safe_locomotion::SafetyCostDbRos node(ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  ros::spin();
  return 0;
}
