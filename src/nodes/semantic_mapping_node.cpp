// semantic_mapping: fuses the labelled clouds into the semantic OctoMap and publishes its terrain.
#include "safe_locomotion/ros/semantic_mapping_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "semantic_mapping");
  safe_locomotion::SemanticMappingRos node(ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  ros::spin();
  return 0;
}
