// ROS wrapper of the semantic OctoMap: labelled clouds of the segmentation nodes (camera frames) are
// fused with their sensor origin from tf; the ground under each loaded sole (F/T sensor above the
// contact force) is marked as support, since the robot's body hides it from its cameras; the
// extracted 2.5D terrain of a region is published as a labelled PointCloud2 in the map frame (one
// point per observed cell; label = class index, or the number of classes where the material is not
// known well enough), the input footstep_planner takes on its cloud_topic.
#pragma once

#include "safe_locomotion/mapping/semantic_octomap.hpp"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace safe_locomotion {

class SemanticMappingRos {
 public:
  /// Reads parameters from `private_nh`, subscribes to the clouds, advertises the terrain.
  explicit SemanticMappingRos(ros::NodeHandle private_nh);

  /// False when a parameter was invalid: the node must exit (nothing was advertised).
  bool configured() const { return configured_; }

 private:
  bool loadParams();
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud);
  void onWrench(std::size_t sole, const geometry_msgs::WrenchStamped::ConstPtr& wrench);
  /// Marks the ground under every sole whose last F/T reading carries at least stance_force_.
  void markStanceSoles();
  void publishTerrain();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  bool configured_{false};

  std::string map_frame_;
  std::vector<std::string> cloud_topics_;
  std::vector<std::string> class_names_;
  mapping::SemanticMapParameters map_parameters_;
  terrain::GridGeometry region_;
  double min_z_{-0.2}, max_z_{1.0}, publish_rate_{2.0}, tf_timeout_{0.2};
  double min_label_confidence_{0.5};
  double max_gap_{0.2}, max_gap_step_{0.1};
  std::vector<std::string> sole_frames_, wrench_topics_;
  std::vector<double> sole_size_{0.22, 0.13};
  double stance_force_{50.0};
  std::vector<double> sole_force_;  ///< last F_z per sole [N], NaN before the first reading

  std::unique_ptr<mapping::SemanticOctoMap> map_;
  std::mutex map_mutex_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  std::vector<ros::Subscriber> cloud_subs_, wrench_subs_;
  ros::Publisher terrain_pub_;
  ros::Timer publish_timer_;

  std::uint64_t clouds_{0}, dropped_{0}, stance_marks_{0};
  double last_insert_ms_{0.0}, max_insert_ms_{0.0};
  std::size_t last_cells_{0};
  std::string last_error_;

  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace safe_locomotion
