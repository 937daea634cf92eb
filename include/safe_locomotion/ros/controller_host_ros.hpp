// ROS side of the robot-side controller host (control::ControllerHost): action execute_footsteps,
// topic stance_command, tf odom -> base_link from the state estimate, the measured ZMP and support
// polygon for rviz. Depends only on the robot interface and tf, so the same wrapper runs beside a
// real CHIDORI's driver; chidori_sim hosts it in its own process (the 1 kHz tick stays in-process).
// Every call comes from the driver's thread: tick() inside the robot's control period, afterTick()
// once the period's outputs are out, spinOnce() whenever the driver has nothing else to do. The
// action and the stance topic have their own callback queue, served by afterTick() and spinOnce(), so
// a goal or a cancel is taken within one control period even while the driver itself is busy (a
// StepSimulation call) or paused.
//
// execute_footsteps is a plain actionlib::ActionServer: every goal keeps its own handle until the host
// reports its outcome, so a goal replaced by a newer one ends with its real result (PREEMPTED, the
// steps it walked) once it stands, and the newer one is walked and reported; a refused goal changes
// nothing (the walk in progress goes on). No goal is refused for its time stamp (SimpleActionServer
// recalls a goal older than the last one, which after a simulator reset, when the clock restarts, was
// every goal until the clock passed the old stamp).
#pragma once

#include "safe_locomotion/control/controller_host.hpp"
#include "safe_locomotion/ros/balancer_ros.hpp"
#include "safe_locomotion/ros/publish_queue.hpp"

#include <actionlib/server/action_server.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <safe_locomotion/ExecuteFootstepsAction.h>
#include <safe_locomotion/StanceCommand.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <map>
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
  /// Goal outcomes, feedback, tf and balance topics of the last tick; the action's callbacks.
  void afterTick();
  /// The action's and stance topic's callbacks and the goal outcomes (call it while the robot is not
  /// ticking, e.g. while the simulation is paused).
  void spinOnce();

  /// The driver's publishing thread for the 100 Hz tf (none: published from the caller's thread);
  /// it is flushed before a goal's feedback or result, which then follow the tf they were based on.
  void publishThrough(PublishQueue* queue) { publish_queue_ = queue; }

  const std::string& odomFrame() const { return odom_frame_; }
  const std::string& baseFrame() const { return base_frame_; }

 private:
  /// actionlib's server, which can forget the stamp of the last cancel when the clock restarts.
  class Server : public actionlib::ActionServer<ExecuteFootstepsAction> {
   public:
    using actionlib::ActionServer<ExecuteFootstepsAction>::ActionServer;
    /// A cancel "of everything before time t" must not recall the goals of a restarted clock, and the
    /// finished goals of the old clock leave the status list as if they had finished now.
    void clockRestarted();
  };
  using GoalHandle = Server::GoalHandle;

  void onGoal(GoalHandle handle);
  void onCancel(GoalHandle handle);
  /// Validates and converts a goal, then hands it to the host; `status` says why not (id 0).
  std::uint64_t startGoal(const ExecuteFootstepsGoal& goal, Outcome& status);
  /// Answers every outcome the host has reported to its goal's handle.
  void answerOutcomes();
  void onStance(const StanceCommand::ConstPtr& message);
  /// `frame` to odom through tf ("" and odom: identity); false when tf cannot say.
  bool toOdom(const std::string& frame, Eigen::Isometry3d& odom_from_frame) const;
  /// The result of one goal (its status message made printable UTF-8).
  void answer(GoalHandle& handle, StatusCode code, const std::string& message, std::size_t steps,
              const std::array<Eigen::Isometry3d, 2>& soles);
  void publishTransforms();
  void publishBalance();

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;  ///< the action's and stance_command's callbacks
  bool configured_{false};
  std::string map_frame_{"map"}, odom_frame_{"odom"}, base_frame_{"base_link"};
  std::unique_ptr<control::ControllerHost> host_;
  std::unique_ptr<Server> server_;
  std::map<std::uint64_t, GoalHandle> goals_;  ///< host goal id -> its handle, until its outcome
  std::uint64_t feedback_goal_{0};  ///< the goal the feedback so far was for
  std::size_t feedback_sent_{0};
  double last_time_{-1.0};  ///< the robot's time at the last tick [s]
  std::uint64_t ticks_{0};
  std::uint64_t tf_every_{10}, balance_every_{20};  ///< in control periods (100 Hz, 50 Hz)
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber stance_sub_;
  ros::Publisher zmp_pub_, polygon_pub_;
  std::unique_ptr<BalancerRos> balancer_;  ///< the ascertainment balancer's topics
  PublishQueue* publish_queue_{nullptr};
};

}  // namespace safe_locomotion
