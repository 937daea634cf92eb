// foothold_ascertainment: the 7-stage foothold ascertainment motion on the driver's topics (see
// README.md and docs/ascertainment.md).
#include "safe_locomotion/ros/foothold_ascertainment_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "foothold_ascertainment");
  safe_locomotion::FootholdAscertainmentRos node(ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  ros::AsyncSpinner spinner(4);  // the service waits for the motion while the timer and topics run
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
