// The walking controller hosted in the chidori_sim driver: action execute_footsteps, topic
// stance_command, and the measured ZMP / support polygon for rviz. Runs in the driver's thread
// (the controller ticks in the simulator's per-step hook, the ROS side in its step callback).
#pragma once

#include "safe_locomotion/control/walking_controller.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <safe_locomotion/ExecuteFootstepsAction.h>
#include <safe_locomotion/StanceCommand.h>

#include <memory>
#include <optional>
#include <vector>
#include <string>

namespace safe_locomotion {

class ChidoriSimRos;

class WalkingActionServer {
 public:
  /// Reads ~walking_config (YAML, config/walking_controller.yaml) and the URDF path from the driver's
  /// private node handle, installs the controller in the simulator and advertises. configured() is
  /// false (and nothing is installed) when the configuration is invalid.
  WalkingActionServer(ros::NodeHandle nh, ros::NodeHandle private_nh, ChidoriSimRos& driver,
                      const std::string& urdf_path, const std::string& map_frame, const std::string& odom_frame);

  /// False when the configuration could not be loaded.
  bool configured() const { return configured_; }

 private:
  using Server = actionlib::SimpleActionServer<ExecuteFootstepsAction>;

  void tick(const sim::RobotState& state, Eigen::VectorXd& q_ref);
  void afterStep(const sim::Simulator& simulator);
  control::MeasuredState measure(const sim::RobotState& state) const;
  void onGoal();
  void onPreempt();
  void onStance(const StanceCommand::ConstPtr& message);
  void finish(std::uint8_t code, const std::string& message);
  void publishBalance(const sim::Simulator& simulator);

  ros::NodeHandle nh_;
  ChidoriSimRos& driver_;
  std::string urdf_path_, map_frame_, odom_frame_;
  bool configured_{false};
  std::unique_ptr<control::WalkingController> controller_;
  std::array<std::array<int, control::kLegJoints>, 2> dof_{};
  double last_time_{-1.0};
  std::unique_ptr<Server> server_;
  bool goal_pending_{false};   ///< accepted, waiting for the robot to be at rest
  bool goal_walking_{false};   ///< the controller is walking the goal
  double pending_since_{0.0};  ///< [s, simulated]
  std::vector<control::Footstep> goal_steps_;
  std::optional<control::GaitParameters> goal_gait_;
  std::size_t feedback_sent_{0};
  ros::Subscriber stance_sub_;
  ros::Publisher zmp_pub_, polygon_pub_;
  std::uint64_t publish_every_{20};  ///< ZMP / polygon every this many physics steps
};

}  // namespace safe_locomotion
