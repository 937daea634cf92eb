// ROS wrapper of the footstep planner: terrain from a scenario file and/or fused labelled clouds,
// the safety-cost table from the database's topic, the plan_footsteps service and action, the
// footstep and marker topics, and dynamic_reconfigure of w_s, epsilon, c_max, unknown cost and time limit.
#pragma once

#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/terrain_fusion.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <actionlib/server/simple_action_server.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <safe_locomotion/FootstepPlannerConfig.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <safe_locomotion/PlanFootsteps.h>
#include <safe_locomotion/PlanFootstepsAction.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace safe_locomotion {

class FootstepPlannerRos {
 public:
  /// Reads parameters from `private_nh`, builds the map, advertises everything.
  explicit FootstepPlannerRos(ros::NodeHandle private_nh);
  /// Stops the action server before the planner and the map it uses go away.
  ~FootstepPlannerRos();

  /// False when a parameter was invalid: the node must exit (nothing was advertised).
  bool configured() const { return configured_; }

 private:
  using ActionServer = actionlib::SimpleActionServer<PlanFootstepsAction>;

  /// Reads ~name into value (fallback when absent); a value of the wrong type sets param_error_.
  template <typename T>
  void param(const std::string& name, T& value, const T& fallback);
  bool loadParams();
  bool loadPlannerParams(planner::PlannerParameters* parameters);
  bool buildMap();

  /// Sole centre and heading of `frame` in the map frame; false with a message when tf cannot tell.
  bool lookupFoot(const std::string& frame, planner::FootPose2D* foot, double* z, std::string* error);
  /// Plans one request (service or action: the fields are the same) and publishes the plan.
  template <typename In, typename Out>
  void handle(const In& in, Out* out, const planner::FootstepPlanner::ProgressCallback& progress);
  /// Fills `request` (and the start feet's mean height [m]) from the message fields, in the map
  /// frame; false with a Status code and message when invalid.
  template <typename In>
  bool toRequest(const In& in, planner::PlanRequest* request, double* start_mid_z, std::uint8_t* code,
                 std::string* message);
  /// Publishes ~footsteps (the steps to walk now) and ~markers (the full plan; the halfway point is
  /// the start feet' mid-point, at height start_mid_z [m], when the first step is unknown).
  void publishPlan(const planner::PlanResult& result, const planner::PlanRequest& request, double start_mid_z);

  bool planService(PlanFootsteps::Request& request, PlanFootsteps::Response& response);
  void executeAction(const PlanFootstepsGoalConstPtr& goal);
  void onTable(const MaterialCostArray::ConstPtr& message);
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud);
  void onReconfigure(FootstepPlannerConfig& config, std::uint32_t level);
  /// The reconfigurable fields of `p` into `config` (start-up values, and a refused request undone).
  static void copyTunables(const planner::PlannerParameters& p, FootstepPlannerConfig* config);

  ros::NodeHandle private_nh_;
  bool configured_{false};
  std::string param_error_;  // the first parameter of the wrong type; empty when none

  // --- parameters ---
  std::string world_;
  std::string map_frame_;
  std::string left_sole_frame_;
  std::string right_sole_frame_;
  std::string footstep_model_path_;
  std::string table_topic_;
  std::string cloud_topic_;
  bool cloud_replaces_map_{false};  ///< each cloud is the whole terrain: the map is cleared first
  double map_resolution_{0.02};   // [m]
  double map_margin_{0.0};        // [m]
  std::vector<double> map_origin_{-1.0, -4.0};  // [m], cloud-only maps
  std::vector<double> map_size_{8.0, 8.0};      // [m], cloud-only maps
  double tf_timeout_{0.2};        // [s]
  double table_wait_{3.0};        // how long the start waits for the first safety-cost table [s]
  std::vector<std::string> class_names_;
  terrain::FusionParameters fusion_parameters_;
  planner::FootstepModel model_;

  // --- state, guarded by mutex_ (the service thread, the action thread and the subscribers share it) ---
  std::mutex mutex_;
  terrain::TerrainMap map_;
  std::unique_ptr<terrain::TerrainFusion> fusion_;
  terrain::SafetyCostTable costs_;
  std::unique_ptr<planner::FootstepPlanner> planner_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher footsteps_publisher_;
  ros::Publisher markers_publisher_;
  ros::Subscriber table_subscriber_;
  ros::Subscriber cloud_subscriber_;
  ros::ServiceServer service_;
  std::unique_ptr<ActionServer> action_server_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<FootstepPlannerConfig>> reconfigure_server_;
};

}  // namespace safe_locomotion
