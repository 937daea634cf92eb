// Labelled point cloud (pcl::PointXYZL, camera optical frame) from a depth image, a label image,
// a confidence image and pinhole intrinsics. ROS-free. Pixels of excluded classes (the robot's
// own body, unknown) never become points, nor do the pixels within a margin around the robot:
// a robot point must never become a foothold or an obstacle.
#pragma once

#include <opencv2/core.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace safe_locomotion::perception {

/// Pinhole camera (REP 103 optical frame: z forward, x right, y down).
struct PinholeIntrinsics {
  double fx{0.0};  ///< [px]
  double fy{0.0};  ///< [px]
  double cx{0.0};  ///< [px]
  double cy{0.0};  ///< [px]
};

struct CloudOptions {
  double min_depth{0.2};              ///< nearer returns are dropped [m]
  double max_depth{6.0};              ///< farther returns are dropped [m]
  float min_confidence{0.5f};         ///< pixels whose label is less certain are dropped [0, 1]
  std::vector<int> excluded_classes;  ///< class indices that never become points (robot, unknown)
  std::vector<int> margin_classes;    ///< classes whose pixels are grown by margin_px before exclusion (robot)
  int margin_px{2};                   ///< [px] >= 0
  /// [px] >= 0: gaps up to twice this wide inside the margin classes' mask are closed first (the
  /// robot is one solid body: pixels the classifier gets wrong inside its outline are still robot).
  int close_px{0};
  int stride{1};                      ///< use every stride-th row and column, >= 1
  double leaf_size{0.0};              ///< > 0: PCL UniformSampling keeps one point per leaf [m]
};

/// What one conversion used and dropped.
struct CloudReport {
  std::size_t pixels{0};        ///< pixels looked at (after the stride)
  std::size_t no_depth{0};      ///< NaN or out of [min_depth, max_depth]
  std::size_t excluded{0};      ///< excluded class or within the margin around one
  std::size_t uncertain{0};     ///< below min_confidence
  std::size_t points{0};        ///< points in the cloud (after downsampling)
};

/// The cloud of the valid, confident, non-excluded pixels; `depth` CV_32FC1 [m] (z in the optical
/// frame, NaN = no return), `labels` CV_8UC1, `confidence` CV_32FC1 or empty (all certain), all of
/// one size. Throws PerceptionError on mismatched sizes or types, non-finite intrinsics or bad options.
pcl::PointCloud<pcl::PointXYZL>::Ptr labelledCloud(const cv::Mat& depth, const cv::Mat& labels,
                                                   const cv::Mat& confidence, const PinholeIntrinsics& intrinsics,
                                                   const CloudOptions& options, CloudReport* report = nullptr);

}  // namespace safe_locomotion::perception
