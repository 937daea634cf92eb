#include "safe_locomotion/ros/semantic_mapping_ros.hpp"

#include "safe_locomotion/mapping/terrain_gap_fill.hpp"

#include <pcl/common/transforms.h>
#include <pcl_conversions/pcl_conversions.h>
#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace safe_locomotion {
namespace {
constexpr const char* kName = "semantic_mapping";
// The most points one cloud may hold: a 320 x 256 camera gives 82 k; a bigger cloud is dropped.
constexpr std::size_t kMaxCloudPoints = 4u << 20;

// Bytes of one PointField datatype; 0 for a number that is none.
std::size_t fieldBytes(std::uint8_t datatype) {
  switch (datatype) {
    case sensor_msgs::PointField::INT8: case sensor_msgs::PointField::UINT8: return 1;
    case sensor_msgs::PointField::INT16: case sensor_msgs::PointField::UINT16: return 2;
    case sensor_msgs::PointField::INT32: case sensor_msgs::PointField::UINT32:
    case sensor_msgs::PointField::FLOAT32: return 4;
    case sensor_msgs::PointField::FLOAT64: return 8;
    default: return 0;
  }
}

// "" when the cloud's layout fits its data and it has float32 x, y, z, else why not: pcl::fromROSMsg
// trusts width, height and the steps (it reads past data that is shorter, and copies the whole data
// into a cloud of width x height points when the layout is PointXYZL's: a longer one overflowed it).
std::string cloudProblem(const sensor_msgs::PointCloud2& cloud) {
  const std::size_t points = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (points > kMaxCloudPoints) return "more than " + std::to_string(kMaxCloudPoints) + " points";
  for (const char* name : {"x", "y", "z"}) {
    bool found = false;
    for (const sensor_msgs::PointField& f : cloud.fields) {
      if (f.name != name) continue;
      found = f.datatype == sensor_msgs::PointField::FLOAT32 && f.count == 1 &&
              static_cast<std::size_t>(f.offset) + 4 <= cloud.point_step;
    }
    if (!found) return std::string("no float32 field '") + name + "' inside the point";
  }
  for (const sensor_msgs::PointField& f : cloud.fields) {
    if (fieldBytes(f.datatype) == 0) return "field '" + f.name + "' has an unknown datatype";
    if (static_cast<std::size_t>(f.offset) + fieldBytes(f.datatype) * std::max<std::uint32_t>(f.count, 1) >
        cloud.point_step)
      return "field '" + f.name + "' lies outside the point";
  }
  if (static_cast<std::size_t>(cloud.row_step) < static_cast<std::size_t>(cloud.width) * cloud.point_step)
    return "row_step is shorter than width x point_step";
  if (cloud.data.size() != static_cast<std::size_t>(cloud.row_step) * cloud.height)
    return "the data is not row_step x height bytes";
  return "";
}
}  // namespace

SemanticMappingRos::SemanticMappingRos(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  if (!loadParams()) return;
  try {
    map_ = std::make_unique<mapping::SemanticOctoMap>(map_parameters_, class_names_);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR_NAMED(kName, "%s", e.what());
    return;
  }
  configured_ = true;
  terrain_pub_ = private_nh_.advertise<sensor_msgs::PointCloud2>("terrain_cloud", 1, /*latch=*/true);
  for (const std::string& topic : cloud_topics_) {
    cloud_subs_.push_back(nh_.subscribe(topic, 2, &SemanticMappingRos::onCloud, this));
  }
  sole_force_.assign(sole_frames_.size(), std::nan(""));
  for (std::size_t i = 0; i < wrench_topics_.size(); ++i) {
    wrench_subs_.push_back(nh_.subscribe<geometry_msgs::WrenchStamped>(
        wrench_topics_[i], 10, [this, i](const geometry_msgs::WrenchStamped::ConstPtr& w) { onWrench(i, w); }));
  }
  publish_timer_ = private_nh_.createTimer(ros::Duration(1.0 / publish_rate_), [this](const ros::TimerEvent&) {
    publishTerrain();
  });
  diagnostics_.setHardwareID(kName);
  diagnostics_.add("map", this, &SemanticMappingRos::diagnose);
  diagnostics_timer_ = private_nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
    diagnostics_.update();
  });
}

bool SemanticMappingRos::loadParams() {
  std::vector<double> origin{-1.0, -2.0}, size{6.0, 4.0};
  private_nh_.param<std::string>("map_frame", map_frame_, "map");
  private_nh_.param("cloud_topics", cloud_topics_, std::vector<std::string>{});
  private_nh_.param("class_names", class_names_, std::vector<std::string>{});
  private_nh_.param("resolution", map_parameters_.resolution, 0.02);
  private_nh_.param("max_range", map_parameters_.max_range, 6.0);
  private_nh_.param("clearing_angle", map_parameters_.clearing_angle, 0.01);
  private_nh_.param("clearing_margin", map_parameters_.clearing_margin, 0.02);
  private_nh_.param("label_memory", map_parameters_.label_memory, 50.0);
  private_nh_.param("region_origin", origin, origin);
  private_nh_.param("region_size", size, size);
  private_nh_.param("min_z", min_z_, -0.2);
  private_nh_.param("max_z", max_z_, 1.0);
  private_nh_.param("publish_rate", publish_rate_, 2.0);
  private_nh_.param("tf_timeout", tf_timeout_, 0.2);
  private_nh_.param("min_label_confidence", min_label_confidence_, 0.5);
  private_nh_.param("max_gap", max_gap_, 0.2);
  private_nh_.param("max_gap_step", max_gap_step_, 0.1);
  private_nh_.param("stance_sole_frames", sole_frames_, std::vector<std::string>{"l_sole", "r_sole"});
  private_nh_.param("stance_wrench_topics", wrench_topics_, std::vector<std::string>{"lfsensor", "rfsensor"});
  private_nh_.param("stance_force", stance_force_, 50.0);
  private_nh_.param("sole_size", sole_size_, sole_size_);
  std::string error = mapping::validate(map_parameters_);
  if (cloud_topics_.empty()) error = "~cloud_topics must name at least one labelled cloud";
  if (class_names_.empty()) error = "~class_names must list the segmentation classes (the cloud's label indices)";
  if (origin.size() != 2 || size.size() != 2 || !(size[0] > 0 && size[1] > 0)) {
    error = "~region_origin and ~region_size need 2 values each, sizes > 0 [m]";
  }
  if (!(publish_rate_ > 0.0) || !(tf_timeout_ >= 0.0) || !(max_z_ > min_z_)) {
    error = "need publish_rate > 0, tf_timeout >= 0, max_z > min_z";
  }
  if (!(max_gap_ >= 0.0 && max_gap_ <= 1.0) || !(max_gap_step_ >= 0.0 && std::isfinite(max_gap_step_))) {
    error = "~max_gap must be in [0, 1] m and ~max_gap_step finite and >= 0 m";
  }
  if (!(min_label_confidence_ >= 0.0 && min_label_confidence_ <= 1.0)) error = "~min_label_confidence must be in [0, 1]";
  if (sole_frames_.size() != wrench_topics_.size()) {
    error = "~stance_sole_frames and ~stance_wrench_topics need one entry per sole each";
  }
  if (sole_size_.size() != 2 || !(sole_size_[0] > 0.0 && sole_size_[0] <= 1.0 && sole_size_[1] > 0.0 &&
                                  sole_size_[1] <= 1.0)) {
    error = "~sole_size must be [length, width], each in (0, 1] m";
  }
  if (!(stance_force_ > 0.0 && std::isfinite(stance_force_))) error = "~stance_force must be finite and > 0 N";
  if (error.empty()) {
    region_.origin = {origin[0], origin[1]};
    region_.resolution = map_parameters_.resolution;
    region_.size_x = static_cast<int>(std::ceil(size[0] / region_.resolution));
    region_.size_y = static_cast<int>(std::ceil(size[1] / region_.resolution));
    error = terrain::validate(region_);
  }
  if (!error.empty()) {
    ROS_ERROR_NAMED(kName, "invalid parameters: %s", error.c_str());
    return false;
  }
  return true;
}

void SemanticMappingRos::onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  if (const std::string problem = cloudProblem(*msg); !problem.empty()) {
    std::lock_guard<std::mutex> lock(map_mutex_);
    ++dropped_;
    last_error_ = problem;
    ROS_WARN_THROTTLE_NAMED(5.0, kName, "cloud dropped: %s", problem.c_str());
    return;
  }
  Eigen::Isometry3d map_from_sensor;
  try {
    map_from_sensor = tf2::transformToEigen(
        tf_buffer_.lookupTransform(map_frame_, msg->header.frame_id, msg->header.stamp, ros::Duration(tf_timeout_)));
  } catch (const tf2::TransformException& e) {
    std::lock_guard<std::mutex> lock(map_mutex_);
    ++dropped_;
    last_error_ = e.what();
    ROS_WARN_THROTTLE_NAMED(5.0, kName, "cloud dropped: %s", e.what());
    return;
  }
  pcl::PointCloud<pcl::PointXYZL> in_sensor, in_map;
  pcl::fromROSMsg(*msg, in_sensor);
  pcl::transformPointCloud(in_sensor, in_map, map_from_sensor.matrix().cast<float>());
  std::lock_guard<std::mutex> lock(map_mutex_);
  const mapping::InsertReport report = map_->insert(in_map, map_from_sensor.translation());
  ++clouds_;
  last_insert_ms_ = report.milliseconds;
  max_insert_ms_ = std::max(max_insert_ms_, report.milliseconds);
}

void SemanticMappingRos::onWrench(std::size_t sole, const geometry_msgs::WrenchStamped::ConstPtr& wrench) {
  std::lock_guard<std::mutex> lock(map_mutex_);
  sole_force_[sole] = wrench->wrench.force.z;  // NaN never counts as loaded
}

void SemanticMappingRos::markStanceSoles() {
  for (std::size_t i = 0; i < sole_frames_.size(); ++i) {
    double force;
    {
      std::lock_guard<std::mutex> lock(map_mutex_);
      force = sole_force_[i];
    }
    if (!(force >= stance_force_)) continue;  // a swinging (or unheard) sole marks nothing
    Eigen::Isometry3d map_from_sole;
    try {
      map_from_sole = tf2::transformToEigen(tf_buffer_.lookupTransform(map_frame_, sole_frames_[i], ros::Time(0)));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE_NAMED(5.0, kName, "stance sole not marked: %s", e.what());
      continue;
    }
    std::lock_guard<std::mutex> lock(map_mutex_);
    try {
      map_->addStanceSole(map_from_sole, sole_size_[0], sole_size_[1]);
      ++stance_marks_;
    } catch (const std::invalid_argument& e) {
      ROS_WARN_THROTTLE_NAMED(5.0, kName, "stance sole not marked: %s", e.what());
    }
  }
}

void SemanticMappingRos::publishTerrain() {
  markStanceSoles();
  terrain::TerrainMap terrain(region_);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (clouds_ == 0) return;
    last_cells_ = map_->extractTerrain(terrain, min_z_, max_z_);
  }
  mapping::fillShortGaps(terrain, static_cast<int>(std::lround(max_gap_ / region_.resolution)), max_gap_step_);
  // Map label ids back to the class indices the planner's class_names use; "not known well enough"
  // (no votes, as under a stance sole, or too few for its label) is the index past the classes.
  const auto no_class = static_cast<std::uint32_t>(class_names_.size());
  std::vector<std::uint32_t> class_of(terrain.labelCount(), no_class);
  for (std::size_t id = 1; id < terrain.labelCount(); ++id) {
    const std::string& name = terrain.labelName(static_cast<terrain::LabelId>(id));
    for (std::size_t k = 0; k < class_names_.size(); ++k) {
      if (class_names_[k] == name) class_of[id] = static_cast<std::uint32_t>(k);
    }
  }
  cloud.reserve(last_cells_);
  for (int iy = 0; iy < terrain.sizeY(); ++iy) {
    for (int ix = 0; ix < terrain.sizeX(); ++ix) {
      const std::size_t i = terrain.index(ix, iy);
      if (std::isnan(terrain.height()[i])) continue;
      const Eigen::Vector2d c = terrain.cellCenter(ix, iy);
      pcl::PointXYZL p;
      p.x = static_cast<float>(c.x()), p.y = static_cast<float>(c.y()), p.z = terrain.height()[i];
      const bool sure = terrain.label()[i] != terrain::kNoLabel && terrain.confidence()[i] >= min_label_confidence_;
      p.label = sure ? class_of[terrain.label()[i]] : no_class;
      cloud.push_back(p);
    }
  }
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(cloud, msg);
  msg.header.frame_id = map_frame_;
  msg.header.stamp = ros::Time::now();
  terrain_pub_.publish(msg);
}

void SemanticMappingRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(map_mutex_);
  if (dropped_ > 0 && !last_error_.empty()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "last dropped cloud: " + last_error_);
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, clouds_ ? "mapping" : "waiting for clouds");
  }
  status.add("clouds fused", clouds_);
  status.add("clouds dropped", dropped_);
  status.add("insertion last [ms]", last_insert_ms_);
  status.add("insertion max [ms]", max_insert_ms_);
  status.add("terrain cells", last_cells_);
  status.add("stance soles marked", stance_marks_);
  status.add("labelled voxels", map_->labelledVoxels());
}

}  // namespace safe_locomotion
