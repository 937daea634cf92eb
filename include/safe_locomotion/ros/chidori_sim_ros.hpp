// ROS driver of the ODE-simulated CHIDORI: runs sim::Simulator in simulated time and publishes
// /clock, joint_states (robot_state_publisher turns them into the links' tf), lfsensor/rfsensor, imu
// and both RGBD cameras (rgb, depth, labels, camera_info); takes joint position references; reset
// and pause/step services. With ~walking_config it hosts the robot-side controller host
// (ControllerHostRos) on the simulated robot interface, ticking in-process once per physics step;
// map -> odom is then the simulator's perfect localisation (truth times the estimate's inverse).
#pragma once

#include "safe_locomotion/robot/robot_description.hpp"
#include "safe_locomotion/ros/controller_host_ros.hpp"
#include "safe_locomotion/ros/publish_queue.hpp"
#include "safe_locomotion/sim/simulated_robot.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <safe_locomotion/ResetSimulation.h>
#include <safe_locomotion/StepSimulation.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion {

class ChidoriSimRos {
 public:
  /// Reads parameters from `private_nh`, loads URDF, configs and world, advertises everything.
  ChidoriSimRos(ros::NodeHandle nh, ros::NodeHandle private_nh);

  /// False when a parameter or input file was invalid: the node must exit (nothing advertised).
  bool configured() const { return configured_; }

  /// Steps and publishes until ROS shuts down, paced by ~real_time_factor.
  void run();


 private:
  bool loadParams();
  bool loadWorld(const std::string& path, scenario::Scenario& scenario, std::string& error) const;
  void advertise();
  void stepOnce();
  void publishClock();
  void publishState();
  void publishSensors();
  void publishCameras();
  void publishBodyContacts();
  void publishStaticTransforms();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  void onJointReferences(const sensor_msgs::JointState::ConstPtr& message);
  bool onReset(ResetSimulation::Request& request, ResetSimulation::Response& response);
  bool onStep(StepSimulation::Request& request, StepSimulation::Response& response);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  bool configured_{false};

  // Parameters.
  std::string urdf_path_, robot_config_path_, sim_config_path_, world_path_;
  double real_time_factor_{1.0};  ///< 0: as fast as possible
  double state_rate_{100.0};      ///< joint_states and /tf [Hz, simulated]
  double sensor_rate_{1000.0};    ///< F/T and IMU [Hz, simulated]
  double clock_rate_{200.0};      ///< /clock [Hz, simulated]: ROS time in 5 ms steps, enough for every node
  bool paused_{false};
  std::string map_frame_{"map"}, odom_frame_{"odom"};

  robot::RobotDescription description_;
  std::unique_ptr<sim::Simulator> sim_;
  std::uint64_t state_every_{10}, sensor_every_{1}, clock_every_{1};  ///< in physics steps
  std::vector<std::uint64_t> published_frames_;
  bool fallen_published_{false};

  ros::Publisher clock_pub_, joint_state_pub_, imu_pub_, fallen_pub_, body_contact_pub_;
  std::vector<double> published_wrench_time_;  ///< stamp of each F/T sensor's last message [s]
  std::vector<bool> wrench_listened_;          ///< per F/T topic: it had subscribers at the last state tick
  bool imu_listened_{false};
  bool listeners_changed_{true};  ///< a sensor topic gained or lost a subscriber: ask the counts again
  bool contacts_published_{false};             ///< the last body_contacts message had contacts
  std::uint64_t published_onsets_{0};          ///< Simulator::bodyContactOnsets() at the last message
  std::vector<ros::Publisher> wrench_pubs_;
  struct CameraPublishers {
    ros::Publisher rgb, depth, label, rgb_info, depth_info;
  };
  std::vector<CameraPublishers> camera_pubs_;
  ros::Subscriber joint_reference_sub_;
  ros::ServiceServer reset_srv_, step_srv_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  std::unique_ptr<sim::SimulatedRobot> robot_;     ///< the robot interface the hosted controller sees
  std::unique_ptr<ControllerHostRos> host_;        ///< hosted controller (~walking_controller, ~walking_config)

  diagnostic_updater::Updater diagnostics_;
  ros::WallTime rate_wall_;   ///< start of the current real-time-factor window
  double rate_sim_{0.0};
  double measured_rtf_{0.0};  ///< simulated seconds per wall second, last window

  // Pacing: wall time and simulated time when pacing (re)started.
  ros::WallTime pace_wall_start_;
  double pace_sim_start_{0.0};

  // The periodic messages (/clock, joint_states, tf, F/T, IMU) leave from here; last, so that it has
  // published what it holds before the publishers and the host go.
  PublishQueue publish_queue_;
};

}  // namespace safe_locomotion
