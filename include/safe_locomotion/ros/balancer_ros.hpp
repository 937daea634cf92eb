// ROS side of the controller host's foothold ascertainment balancer (control::ForceBalancer in
// control::ControllerHost): topic balancer_command (BalancerCommand.msg: a stance target and a
// balancer command, scheduled on the robot's clock) in, balancer_state (BalancerState.msg) out.
// Runs on the driver's thread beside ControllerHostRos.
#pragma once

#include "safe_locomotion/control/controller_host.hpp"

#include <ros/ros.h>
#include <safe_locomotion/BalancerCommand.h>

#include <cstdint>
#include <string>

namespace safe_locomotion {

class BalancerRos {
 public:
  /// Subscribes to `balancer_command` and advertises `balancer_state` in `nh`'s namespace; targets
  /// must be in `odom_frame` (or "").
  BalancerRos(ros::NodeHandle nh, control::ControllerHost& host, std::string odom_frame, double control_period);

  /// Publishes the balancer's state of the last tick: every tick while a press or release is in
  /// force (the node's record of f_ref and the aborts), every 0.1 s otherwise.
  void afterTick();

 private:
  void onCommand(const BalancerCommand::ConstPtr& message);

  ros::NodeHandle nh_;
  control::ControllerHost& host_;
  std::string odom_frame_;
  std::string last_error_;
  std::uint64_t ticks_{0}, idle_every_{100};
  ros::Subscriber command_sub_;
  ros::Publisher state_pub_;
};

}  // namespace safe_locomotion
