// Node foothold_ascertainment: the 7-stage motion generator (control::AscertainmentMotion) on a
// robot driver's topics only: the pressing foot's F/T (geometry_msgs/WrenchStamped), the sole frames
// in tf, the driver's fallen flag, and the controller host's balancer (balancer_command out,
// balancer_state in). Service and action ascertain_foothold (feedback at ~feedback_rate), the time
// series on ~time_series, the trial stored through safety_cost_db's record_trial when asked (an
// aborted trial never is), diagnostics. The motion runs on ROS time (/use_sim_time in simulation).
#pragma once

#include "safe_locomotion/control/ascertainment_config.hpp"
#include "safe_locomotion/control/ascertainment_motion.hpp"

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <safe_locomotion/AscertainFoothold.h>
#include <safe_locomotion/AscertainFootholdAction.h>
#include <safe_locomotion/BalancerState.h>
#include <safe_locomotion/FootholdAscertainmentConfig.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace safe_locomotion {

class FootholdAscertainmentRos {
 public:
  /// Reads every parameter (config/foothold_ascertainment.yaml via ~config, the frames, topics and
  /// rates); configured() is false, with an error logged, when one is invalid.
  explicit FootholdAscertainmentRos(ros::NodeHandle private_nh);
  bool configured() const { return configured_; }

 private:
  using Server = actionlib::SimpleActionServer<AscertainFootholdAction>;
  struct Job {
    AscertainFootholdGoal goal;
    bool done{false};
    AscertainFootholdResult result;
  };

  bool onService(AscertainFoothold::Request& request, AscertainFoothold::Response& response);
  void onGoal();
  void onPreempt();
  void onWrench(std::size_t leg, const geometry_msgs::WrenchStamped::ConstPtr& message);
  void onBalancer(const BalancerState::ConstPtr& message);
  void onFallen(const std_msgs::Bool::ConstPtr& message);
  void onTimer(const ros::TimerEvent& event);
  /// Starts a job (lock held); false with the result filled when it is refused.
  bool start(const AscertainFootholdGoal& goal, AscertainFootholdResult& result);
  void finish();
  void send(double time, bool has_stance, const control::StanceTarget& stance, bool has_balancer,
            const control::BalancerCommand& balancer);
  bool soleInOdom(std::size_t leg, const ros::Time& stamp, Eigen::Isometry3d& pose) const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  /// dynamic_reconfigure: applied to the next ascertainment when valid, else refused as a whole.
  void onReconfigure(FootholdAscertainmentConfig& config, std::uint32_t level);
  static void copyTunables(const control::AscertainmentConfig& from, FootholdAscertainmentConfig* to);

  ros::NodeHandle nh_, private_nh_;
  bool configured_{false};
  control::AscertainmentConfig config_;
  robot::StepEnvelope envelope_;
  std::string odom_frame_{"odom"};
  std::array<std::string, 2> sole_frames_{"l_sole", "r_sole"};
  double update_rate_{100.0}, feedback_rate_{10.0}, wrench_timeout_{1.0}, record_timeout_{5.0};
  double loaded_force_{50.0};
  double record_rate_{200.0};
  ros::Time last_recorded_;
  std::string record_service_;

  mutable std::mutex mutex_;
  // The action server calls onGoal / onPreempt with its own lock held: they only leave a note here,
  // which the timer takes (never holding it while it calls the server), so the two locks never cross.
  std::mutex goal_mutex_;
  std::optional<AscertainFootholdGoal> pending_goal_;
  bool preempt_requested_{false};
  std::condition_variable finished_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  std::unique_ptr<control::AscertainmentMotion> motion_;
  std::shared_ptr<Job> job_;
  bool from_action_{false};
  std::array<std::deque<geometry_msgs::WrenchStamped>, 2> wrenches_;  ///< not yet recorded
  std::array<double, 2> last_force_{0.0, 0.0};
  std::array<ros::Time, 2> last_wrench_;
  std::array<ros::Time, 2> unloaded_since_;  ///< last time each foot carried less than loaded_force_
  BalancerState balancer_;
  bool have_balancer_{false};
  bool fallen_{false};
  double support_ground_{0.0};   ///< the support sole's odom z when the motion began [m]
  Leg swing_{Leg::kRight};
  ros::Time last_feedback_;
  std::uint64_t wrench_count_{0};

  std::array<ros::Subscriber, 2> wrench_subs_;
  ros::Subscriber balancer_sub_, fallen_sub_;
  ros::Publisher command_pub_, series_pub_;
  ros::ServiceServer service_;
  std::unique_ptr<Server> server_;
  ros::Timer timer_;
  diagnostic_updater::Updater diagnostics_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<FootholdAscertainmentConfig>> reconfigure_;
};

}  // namespace safe_locomotion
