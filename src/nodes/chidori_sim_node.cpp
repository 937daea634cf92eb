// chidori_sim: the ODE-simulated CHIDORI in a scenario world (see docs/simulation.md).
#include "safe_locomotion/ros/chidori_sim_ros.hpp"

#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "chidori_sim");
  safe_locomotion::ChidoriSimRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.configured()) return 1;
  node.run();
  return 0;
}
