// material_segmentation: per-pixel materials from the RGBD camera, their costs and labelled cloud.
#include "safe_locomotion/ros/material_segmentation_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "material_segmentation");
  safe_locomotion::MaterialSegmentationRos node(ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  ros::spin();
  return 0;
}
