// Back-projection per pixel; PCL's UniformSampling for downsampling because it keeps real points
// (a VoxelGrid would average the labels into meaningless class numbers).
#include "safe_locomotion/perception/labelled_cloud.hpp"

#include "safe_locomotion/perception/perception_error.hpp"

#include <opencv2/imgproc.hpp>
#include <pcl/filters/uniform_sampling.h>

#include <array>
#include <cmath>

namespace safe_locomotion::perception {

pcl::PointCloud<pcl::PointXYZL>::Ptr labelledCloud(const cv::Mat& depth, const cv::Mat& labels,
                                                   const cv::Mat& confidence, const PinholeIntrinsics& k,
                                                   const CloudOptions& o, CloudReport* report) {
  if (depth.empty() || depth.type() != CV_32FC1) throw PerceptionError("labelledCloud: need a CV_32FC1 depth image");
  if (labels.type() != CV_8UC1 || labels.size() != depth.size()) {
    throw PerceptionError("labelledCloud: labels must be CV_8UC1 of the depth image's size");
  }
  if (!confidence.empty() && (confidence.type() != CV_32FC1 || confidence.size() != depth.size())) {
    throw PerceptionError("labelledCloud: confidence must be empty or CV_32FC1 of the depth image's size");
  }
  if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0 && k.fy > 0 && std::isfinite(k.cx) &&
        std::isfinite(k.cy))) {
    throw PerceptionError("labelledCloud: intrinsics must be finite with fx, fy > 0");
  }
  if (o.stride < 1 || o.margin_px < 0 || o.close_px < 0 || !(o.min_depth >= 0 && o.max_depth > o.min_depth) ||
      !std::isfinite(o.leaf_size) || o.leaf_size < 0) {
    throw PerceptionError("labelledCloud: need stride >= 1, margin_px >= 0, close_px >= 0, 0 <= min_depth < max_depth, leaf_size >= 0");
  }
  std::array<bool, 256> excluded{};
  for (int c : o.excluded_classes) {
    if (c >= 0 && c < 256) excluded[c] = true;
  }
  // Grown mask of the margin classes (the robot's outline is where a label is least certain).
  cv::Mat near_margin;
  if (!o.margin_classes.empty() && (o.margin_px > 0 || o.close_px > 0)) {
    cv::Mat mask = cv::Mat::zeros(labels.size(), CV_8UC1);
    for (int c : o.margin_classes) mask |= (labels == c);
    if (o.close_px > 0) {
      const int size = 2 * o.close_px + 1;
      cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
    }
    const int size = 2 * o.margin_px + 1;
    cv::dilate(mask, near_margin, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size)));
  }
  CloudReport r;
  auto cloud = pcl::PointCloud<pcl::PointXYZL>::Ptr(new pcl::PointCloud<pcl::PointXYZL>);
  cloud->reserve(static_cast<std::size_t>(depth.total() / (o.stride * o.stride)));
  for (int v = 0; v < depth.rows; v += o.stride) {
    const float* d = depth.ptr<float>(v);
    const std::uint8_t* l = labels.ptr<std::uint8_t>(v);
    const float* c = confidence.empty() ? nullptr : confidence.ptr<float>(v);
    const std::uint8_t* m = near_margin.empty() ? nullptr : near_margin.ptr<std::uint8_t>(v);
    const double y_over_z = (v - k.cy) / k.fy;
    for (int u = 0; u < depth.cols; u += o.stride) {
      ++r.pixels;
      if (excluded[l[u]] || (m && m[u])) {
        ++r.excluded;
        continue;
      }
      const float z = d[u];
      if (!(z >= o.min_depth && z <= o.max_depth)) {  // NaN fails too
        ++r.no_depth;
        continue;
      }
      if (c && !(c[u] >= o.min_confidence)) {
        ++r.uncertain;
        continue;
      }
      pcl::PointXYZL p;
      p.x = static_cast<float>((u - k.cx) / k.fx * z);
      p.y = static_cast<float>(y_over_z * z);
      p.z = z;
      p.label = l[u];
      cloud->push_back(p);
    }
  }
  if (o.leaf_size > 0.0 && !cloud->empty()) {
    pcl::UniformSampling<pcl::PointXYZL> sampling;
    sampling.setInputCloud(cloud);
    sampling.setRadiusSearch(o.leaf_size);
    auto sampled = pcl::PointCloud<pcl::PointXYZL>::Ptr(new pcl::PointCloud<pcl::PointXYZL>);
    sampling.filter(*sampled);
    cloud = sampled;
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  r.points = cloud->size();
  if (report) *report = r;
  return cloud;
}

}  // namespace safe_locomotion::perception
