#include "safe_locomotion/ros/material_segmentation_ros.hpp"

#include "safe_locomotion/perception/perception_error.hpp"
#include "safe_locomotion/ros/planner_conversions.hpp"

#include <cv_bridge/cv_bridge.h>
#include <opencv2/imgproc.hpp>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>

#include <chrono>
#include <cmath>

namespace safe_locomotion {
namespace {

constexpr const char* kName = "material_segmentation";
namespace enc = sensor_msgs::image_encodings;

// Overlay colours (RGB) of the shipped classes; other classes get a hashed colour.
cv::Vec3b colourOf(const std::string& name, std::size_t index) {
  if (name == "floor") return {170, 170, 170};
  if (name == "metal_frame") return {60, 110, 255};
  if (name == "board") return {170, 110, 40};
  if (name == "sponge") return {255, 230, 0};
  if (name == "debris") return {150, 40, 40};
  if (name == "robot") return {0, 200, 0};
  if (name == "unknown") return {0, 0, 0};
  const auto h = static_cast<unsigned>(index * 2654435761u);
  return {static_cast<std::uint8_t>(h >> 24), static_cast<std::uint8_t>(h >> 16), static_cast<std::uint8_t>(h >> 8)};
}

// The largest image taken [px]: the cameras give 320 x 256; a bigger frame is refused, not segmented.
constexpr std::uint32_t kMaxImageSide = 4096;

// "" when the image's layout fits its data and its size is bounded, else why not (cv_bridge checks the
// layout too, with an exception; this names the problem and bounds the size before any conversion).
std::string imageProblem(const sensor_msgs::Image& image, const char* which) {
  const std::string name(which);
  if (image.width == 0 || image.height == 0) return name + " image is empty";
  if (image.width > kMaxImageSide || image.height > kMaxImageSide)
    return name + " image is larger than " + std::to_string(kMaxImageSide) + " px on a side";
  std::size_t pixel = 0;
  try {
    pixel = static_cast<std::size_t>(enc::bitDepth(image.encoding) / 8 * enc::numChannels(image.encoding));
  } catch (const std::exception&) {
    return name + " image has an unknown encoding";
  }
  if (pixel == 0 || image.step < image.width * pixel) return name + " image step is shorter than a row";
  if (image.data.size() < static_cast<std::size_t>(image.step) * image.height)
    return name + " image data is shorter than step x height";
  return "";
}

}  // namespace

MaterialSegmentationRos::MaterialSegmentationRos(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  if (!loadParams()) return;
  try {
    segmenter_ = std::make_unique<perception::MaterialSegmenter>(segmenter_config_);
  } catch (const perception::PerceptionError& e) {
    ROS_ERROR_NAMED(kName, "%s", e.what());
    return;
  }
  configured_ = true;
  for (std::size_t k = 0; k < segmenter_->classNames().size(); ++k) {
    palette_.push_back(colourOf(segmenter_->classNames()[k], k));
  }
  // Class names on parameters: ours, and jsk_perception's names for the same list.
  private_nh_.setParam("class_names", segmenter_->classNames());
  private_nh_.setParam("label_names", segmenter_->classNames());
  private_nh_.setParam("target_names", segmenter_->classNames());
  cloud_options_.excluded_classes.clear();
  cloud_options_.margin_classes.clear();
  for (const char* not_terrain : {"robot", "unknown"}) {
    const int k = segmenter_->classIndex(not_terrain);
    if (k >= 0) cloud_options_.excluded_classes.push_back(k);
  }
  const int robot = segmenter_->classIndex("robot");
  if (robot >= 0) cloud_options_.margin_classes.push_back(robot);

  table_sub_ = nh_.subscribe(table_topic_, 1, &MaterialSegmentationRos::onTable, this);
  advertise();
  diagnostics_.setHardwareID(kName);
  diagnostics_.add("inference", this, &MaterialSegmentationRos::diagnose);
  diagnostics_timer_ = private_nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
    diagnostics_.update();
  });
  ROS_INFO_NAMED(kName, "model %s: %zu classes, %dx%d input, %d thread(s)", segmenter_config_.model_path.c_str(),
                 segmenter_->classNames().size(), segmenter_config_.input_width, segmenter_config_.input_height,
                 segmenter_config_.threads);
}

bool MaterialSegmentationRos::loadParams() {
  std::string model_description;
  private_nh_.param<std::string>("model_path", segmenter_config_.model_path, "");
  private_nh_.param<std::string>("model_description", model_description, "");
  private_nh_.param("threads", segmenter_config_.threads, 1);
  if (segmenter_config_.model_path.empty() || model_description.empty()) {
    ROS_ERROR_NAMED(kName, "parameters ~model_path and ~model_description must name the ONNX model and its YAML");
    return false;
  }
  try {
    perception::loadModelDescription(model_description, segmenter_config_);
  } catch (const perception::PerceptionError& e) {
    ROS_ERROR_NAMED(kName, "%s", e.what());
    return false;
  }
  // Explicit class names override the description's, e.g. to check a model against a list.
  if (private_nh_.hasParam("expected_class_names")) {
    std::vector<std::string> names;
    private_nh_.getParam("expected_class_names", names);
    segmenter_config_.class_names = names;
  }
  private_nh_.param<std::string>("rgb_topic", rgb_topic_, "rgb/image_raw");
  private_nh_.param<std::string>("depth_topic", depth_topic_, "depth/image_raw");
  private_nh_.param<std::string>("camera_info_topic", camera_info_topic_, "rgb/camera_info");
  private_nh_.param<std::string>("safety_cost_table_topic", table_topic_, "/safety_cost_db/table");
  private_nh_.param("sync_queue_size", sync_queue_, 5);
  private_nh_.param("overlay_alpha", overlay_alpha_, 0.5);
  double unknown_cost = -1.0, min_confidence = 0.5;
  private_nh_.param("unknown_cost", unknown_cost, -1.0);
  private_nh_.param("min_confidence", min_confidence, 0.5);
  private_nh_.param("min_depth", cloud_options_.min_depth, 0.2);
  private_nh_.param("max_depth", cloud_options_.max_depth, 4.0);
  private_nh_.param("robot_margin_px", cloud_options_.margin_px, 3);
  private_nh_.param("robot_close_px", cloud_options_.close_px, 8);
  private_nh_.param("cloud_stride", cloud_options_.stride, 1);
  private_nh_.param("cloud_leaf_size", cloud_options_.leaf_size, 0.0);
  cost_options_.unknown_cost = static_cast<float>(unknown_cost);
  cloud_options_.min_confidence = static_cast<float>(min_confidence);
  if (std::isfinite(unknown_cost) && unknown_cost >= 0.0) {
    ROS_ERROR_NAMED(kName, "~unknown_cost must be negative (or NaN): a value >= 0 reads as a known cost");
    return false;
  }
  if (sync_queue_ < 1 || !(overlay_alpha_ >= 0.0 && overlay_alpha_ <= 1.0) || cloud_options_.stride < 1 ||
      cloud_options_.margin_px < 0 || cloud_options_.close_px < 0 || !(cloud_options_.min_depth >= 0.0 && cloud_options_.max_depth > cloud_options_.min_depth) ||
      !(cloud_options_.leaf_size >= 0.0) || !(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    ROS_ERROR_NAMED(kName, "invalid parameters: need sync_queue_size >= 1, overlay_alpha and min_confidence in [0, 1], "
                           "cloud_stride >= 1, robot_margin_px >= 0, robot_close_px >= 0, 0 <= min_depth < max_depth, cloud_leaf_size >= 0");
    return false;
  }
  return true;
}

void MaterialSegmentationRos::advertise() {
  const ros::SubscriberStatusCallback status = [this](const ros::SingleSubscriberPublisher&) { updateSubscription(); };
  label_pub_ = private_nh_.advertise<sensor_msgs::Image>("label", 2, status, status);
  confidence_pub_ = private_nh_.advertise<sensor_msgs::Image>("confidence", 2, status, status);
  cost_pub_ = private_nh_.advertise<sensor_msgs::Image>("cost", 2, status, status);
  overlay_pub_ = private_nh_.advertise<sensor_msgs::Image>("overlay", 2, status, status);
  cloud_pub_ = private_nh_.advertise<sensor_msgs::PointCloud2>("cloud", 2, status, status);
}

void MaterialSegmentationRos::updateSubscription() {
  std::lock_guard<std::mutex> lock(subscription_mutex_);
  const bool wanted = label_pub_.getNumSubscribers() + confidence_pub_.getNumSubscribers() +
                          cost_pub_.getNumSubscribers() + overlay_pub_.getNumSubscribers() +
                          cloud_pub_.getNumSubscribers() > 0;
  if (wanted && !sync_) {
    rgb_sub_ = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(nh_, rgb_topic_, 2);
    depth_sub_ = std::make_unique<message_filters::Subscriber<sensor_msgs::Image>>(nh_, depth_topic_, 2);
    sync_ = std::make_unique<message_filters::Synchronizer<SyncPolicy>>(SyncPolicy(sync_queue_), *rgb_sub_, *depth_sub_);
    sync_->registerCallback(&MaterialSegmentationRos::onImages, this);
    info_sub_ = nh_.subscribe(camera_info_topic_, 1, &MaterialSegmentationRos::onCameraInfo, this);
    ROS_DEBUG_NAMED(kName, "subscribed to %s and %s", rgb_topic_.c_str(), depth_topic_.c_str());
  } else if (!wanted && sync_) {
    sync_.reset();
    rgb_sub_.reset();
    depth_sub_.reset();
    info_sub_.shutdown();
    ROS_DEBUG_NAMED(kName, "no subscriber left: inputs released");
  }
}

void MaterialSegmentationRos::onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& info) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  camera_info_ = info;
}

void MaterialSegmentationRos::onTable(const MaterialCostArray::ConstPtr& table) {
  int skipped = 0;
  terrain::SafetyCostTable costs = ros_conversions::tableFromMsg(*table, &skipped);
  if (skipped > 0) ROS_WARN_NAMED(kName, "safety-cost table: %d invalid entries ignored", skipped);
  std::lock_guard<std::mutex> lock(state_mutex_);
  costs_ = std::move(costs);
  have_table_ = true;
}

void MaterialSegmentationRos::onImages(const sensor_msgs::Image::ConstPtr& rgb_msg,
                                       const sensor_msgs::Image::ConstPtr& depth_msg) {
  const auto start = std::chrono::steady_clock::now();
  auto drop = [&](const std::string& why) {
    std::lock_guard<std::mutex> lock(state_mutex_);
    ++dropped_;
    last_error_ = why;
    ROS_WARN_THROTTLE_NAMED(5.0, kName, "frame dropped: %s", why.c_str());
  };
  for (const std::string& problem : {imageProblem(*rgb_msg, "rgb"), imageProblem(*depth_msg, "depth")}) {
    if (!problem.empty()) return drop(problem);
  }
  cv_bridge::CvImageConstPtr rgb, depth;
  try {
    rgb = cv_bridge::toCvShare(rgb_msg);
    depth = cv_bridge::toCvShare(depth_msg);
  } catch (const cv_bridge::Exception& e) {
    return drop(std::string("image conversion: ") + e.what());
  }
  const bool bgr = rgb_msg->encoding == enc::BGR8;
  if (!bgr && rgb_msg->encoding != enc::RGB8) return drop("rgb encoding '" + rgb_msg->encoding + "' (need rgb8 or bgr8)");
  cv::Mat depth_m;
  if (depth_msg->encoding == enc::TYPE_32FC1) {
    depth_m = depth->image;
  } else if (depth_msg->encoding == enc::TYPE_16UC1) {  // [mm], 0 = no return
    depth->image.convertTo(depth_m, CV_32FC1, 0.001);
    depth_m.setTo(std::numeric_limits<float>::quiet_NaN(), depth->image == 0);
  } else {
    return drop("depth encoding '" + depth_msg->encoding + "' (need 32FC1 [m] or 16UC1 [mm])");
  }
  if (depth_m.size() != rgb->image.size()) return drop("rgb and depth sizes differ");

  perception::Segmentation s;
  try {
    segmenter_->segment(rgb->image, bgr, s);
  } catch (const perception::PerceptionError& e) {
    return drop(e.what());
  }
  const std_msgs::Header& header = rgb_msg->header;
  if (label_pub_.getNumSubscribers() > 0) {
    label_pub_.publish(cv_bridge::CvImage(header, enc::MONO8, s.labels).toImageMsg());
  }
  if (confidence_pub_.getNumSubscribers() > 0) {
    confidence_pub_.publish(cv_bridge::CvImage(header, enc::TYPE_32FC1, s.confidence).toImageMsg());
  }
  terrain::SafetyCostTable costs;
  sensor_msgs::CameraInfo::ConstPtr info;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    costs = costs_;
    info = camera_info_;
  }
  if (cost_pub_.getNumSubscribers() > 0) {
    const cv::Mat cost = perception::costImage(s.labels, segmenter_->classNames(), costs, cost_options_);
    cost_pub_.publish(cv_bridge::CvImage(header, enc::TYPE_32FC1, cost).toImageMsg());
  }
  if (overlay_pub_.getNumSubscribers() > 0) {
    cv::Mat colour(s.labels.size(), CV_8UC3);
    for (int v = 0; v < s.labels.rows; ++v) {
      const auto* l = s.labels.ptr<std::uint8_t>(v);
      auto* c = colour.ptr<cv::Vec3b>(v);
      for (int u = 0; u < s.labels.cols; ++u) {
        const cv::Vec3b p = palette_[l[u]];
        c[u] = bgr ? cv::Vec3b(p[2], p[1], p[0]) : p;
      }
    }
    cv::Mat overlay;
    cv::addWeighted(rgb->image, 1.0 - overlay_alpha_, colour, overlay_alpha_, 0.0, overlay);
    overlay_pub_.publish(cv_bridge::CvImage(header, bgr ? enc::BGR8 : enc::RGB8, overlay).toImageMsg());
  }
  if (cloud_pub_.getNumSubscribers() > 0) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!info || !positive(info->K[0]) || !positive(info->K[4]) || !std::isfinite(info->K[2]) ||
        !std::isfinite(info->K[5]) || info->width != static_cast<std::uint32_t>(rgb->image.cols) ||
        info->height != static_cast<std::uint32_t>(rgb->image.rows)) {
      drop("no valid camera_info (finite K, fx and fy > 0) of the image's size on " + camera_info_topic_ + ": no cloud");
    } else {
      try {
        const perception::PinholeIntrinsics k{info->K[0], info->K[4], info->K[2], info->K[5]};
        const auto cloud = perception::labelledCloud(depth_m, s.labels, s.confidence, k, cloud_options_);
        sensor_msgs::PointCloud2 msg;
        pcl::toROSMsg(*cloud, msg);
        msg.header = header;  // camera optical frame, the image's stamp
        cloud_pub_.publish(msg);
      } catch (const perception::PerceptionError& e) {
        drop(e.what());
      }
    }
  }
  const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard<std::mutex> lock(state_mutex_);
  ++frames_;
  last_inference_ms_ = s.inference_ms;
  last_total_ms_ = total;
  mean_inference_ms_ = frames_ == 1 ? s.inference_ms : 0.9 * mean_inference_ms_ + 0.1 * s.inference_ms;
}

void MaterialSegmentationRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (frames_ == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, sync_ ? "waiting for images" : "idle (no subscriber)");
  } else if (!last_error_.empty() && dropped_ > 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "last dropped frame: " + last_error_);
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "segmenting");
  }
  status.add("frames", frames_);
  status.add("dropped frames", dropped_);
  status.add("inference latency last [ms]", last_inference_ms_);
  status.add("inference latency mean [ms]", mean_inference_ms_);
  status.add("image to cloud latency last [ms]", last_total_ms_);
  status.add("safety-cost table received", have_table_);
  status.add("known materials", costs_.size());
}

}  // namespace safe_locomotion
