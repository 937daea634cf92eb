// ROS side of the robot-side controller host (control::ControllerHost): action execute_footsteps,
// topic stance_command, tf odom -> base_link from the state estimate, the measured ZMP and support
// polygon for rviz. Depends only on the robot interface and tf, so the same wrapper runs beside a
// real CHIDORI's driver; chidori_sim hosts it in its own process (the 1 kHz tick stays in-process).
// Every call comes from the driver's thread: tick() inside the robot's control period, afterTick()
// once the period's outputs are out.
#pragma once

#include "safe_locomotion/control/controller_host.hpp"
#include "safe_locomotion/ros/balancer_ros.hpp"

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <safe_locomotion/ExecuteFootstepsAction.h>
#include <safe_locomotion/StanceCommand.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

namespace safe_locomotion {

class ControllerHostRos {
 public:
  /// Reads ~walking_config (YAML), ~footstep_model (the step envelope, config/chidori_footsteps.yaml)
  /// and the frame names from `private_nh`; `control_period` is the
  /// robot's [s]. configured() is false (and nothing is advertised) on an invalid configuration.
  ControllerHostRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const robot::RobotDescription& description,
                    robot::RobotInterface& robot, double control_period);

  bool configured() const { return configured_; }
  /// The core host (estimate, controller, goals).
  control::ControllerHost& host() { return *host_; }
  /// One control period of the host (call from the robot's cadence).
  void tick() { host_->tick(); }
  /// Goal outcomes, feedback, tf and balance topics of the last tick.
  void afterTick();

  const std::string& odomFrame() const { return odom_frame_; }
  const std::string& baseFrame() const { return base_frame_; }

 private:
  using Server = actionlib::SimpleActionServer<ExecuteFootstepsAction>;

  void onGoal();
  void onPreempt();
  void onStance(const StanceCommand::ConstPtr& message);
  /// `frame` to odom through tf ("" and odom: identity); false when tf cannot say.
  bool toOdom(const std::string& frame, Eigen::Isometry3d& odom_from_frame) const;
  void answer(StatusCode code, const std::string& message, std::size_t steps, const std::array<Eigen::Isometry3d, 2>& soles);
  void publishTransforms();
  void publishBalance();

  ros::NodeHandle nh_;
  bool configured_{false};
  std::string map_frame_{"map"}, odom_frame_{"odom"}, base_frame_{"base_link"};
  std::unique_ptr<control::ControllerHost> host_;
  std::unique_ptr<Server> server_;
  std::uint64_t goal_{0};           ///< the host's id of the action's current goal
  std::size_t feedback_sent_{0};
  std::uint64_t ticks_{0};
  std::uint64_t tf_every_{10}, balance_every_{20};  ///< in control periods (100 Hz, 50 Hz)
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber stance_sub_;
  ros::Publisher zmp_pub_, polygon_pub_;
  std::unique_ptr<BalancerRos> balancer_;  ///< the ascertainment balancer's topics
};

}  // namespace safe_locomotion
