// ROS wrapper of the material segmenter: synchronized rgb + depth in, label image, confidence,
// cost image, colourized overlay and labelled cloud (camera frame) out; lazy subscription (inputs
// only while an output has a subscriber); inference latency in diagnostics.
#pragma once

#include "safe_locomotion/perception/cost_image.hpp"
#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/material_segmenter.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"

#include <diagnostic_updater/diagnostic_updater.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace safe_locomotion {

class MaterialSegmentationRos {
 public:
  /// Reads parameters from `private_nh`, loads the model, advertises the outputs.
  explicit MaterialSegmentationRos(ros::NodeHandle private_nh);

  /// False when a parameter or the model was unusable: the node must exit (nothing was advertised).
  bool configured() const { return configured_; }

 private:
  using SyncPolicy = message_filters::sync_policies::ApproximateTime<sensor_msgs::Image, sensor_msgs::Image>;

  bool loadParams();
  void advertise();
  /// Subscribes to the inputs while any output has a subscriber, unsubscribes when none has.
  void updateSubscription();
  void onImages(const sensor_msgs::Image::ConstPtr& rgb, const sensor_msgs::Image::ConstPtr& depth);
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info);
  void onTable(const MaterialCostArray::ConstPtr& table);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  bool configured_{false};

  // Parameters.
  perception::SegmenterConfig segmenter_config_;
  perception::CloudOptions cloud_options_;
  perception::CostImageOptions cost_options_;
  std::string rgb_topic_, depth_topic_, camera_info_topic_, table_topic_;
  int sync_queue_{5};
  double overlay_alpha_{0.5};

  std::unique_ptr<perception::MaterialSegmenter> segmenter_;
  std::vector<cv::Vec3b> palette_;  ///< RGB colour per class for the overlay

  ros::Publisher label_pub_, confidence_pub_, cost_pub_, overlay_pub_, cloud_pub_;
  std::unique_ptr<message_filters::Subscriber<sensor_msgs::Image>> rgb_sub_, depth_sub_;
  std::unique_ptr<message_filters::Synchronizer<SyncPolicy>> sync_;
  ros::Subscriber info_sub_, table_sub_;
  std::mutex subscription_mutex_;

  std::mutex state_mutex_;  ///< guards the members below (callbacks and diagnostics)
  terrain::SafetyCostTable costs_;
  bool have_table_{false};
  sensor_msgs::CameraInfo::ConstPtr camera_info_;
  std::uint64_t frames_{0}, dropped_{0};
  double last_inference_ms_{0.0}, mean_inference_ms_{0.0}, last_total_ms_{0.0};
  std::string last_error_;

  diagnostic_updater::Updater diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace safe_locomotion
