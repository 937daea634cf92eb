// A lookup table per class, then one pass over the pixels.
#include "safe_locomotion/perception/cost_image.hpp"

#include "safe_locomotion/perception/perception_error.hpp"

#include <array>
#include <cmath>

namespace safe_locomotion::perception {

cv::Mat costImage(const cv::Mat& labels, const std::vector<std::string>& class_names,
                  const terrain::SafetyCostTable& table, const CostImageOptions& options) {
  if (labels.empty() || labels.type() != CV_8UC1) throw PerceptionError("costImage: need a CV_8UC1 label image");
  if (std::isfinite(options.unknown_cost) && options.unknown_cost >= 0.0f) {
    throw PerceptionError("costImage: unknown_cost must be negative or NaN, a value >= 0 reads as a known cost");
  }
  constexpr float kNotTerrain = std::numeric_limits<float>::quiet_NaN();
  std::array<float, 256> cost_of;
  cost_of.fill(kNotTerrain);
  for (std::size_t k = 0; k < class_names.size() && k < cost_of.size(); ++k) {
    if (options.not_terrain.count(class_names[k])) continue;
    const auto known = table.find(class_names[k]);
    cost_of[k] = known ? static_cast<float>(*known) : options.unknown_cost;
  }
  cv::Mat cost(labels.size(), CV_32FC1);
  for (int v = 0; v < labels.rows; ++v) {
    const auto* l = labels.ptr<std::uint8_t>(v);
    auto* c = cost.ptr<float>(v);
    for (int u = 0; u < labels.cols; ++u) c[u] = cost_of[l[u]];
  }
  return cost;
}

}  // namespace safe_locomotion::perception
