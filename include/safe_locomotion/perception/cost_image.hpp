// Safety-cost image from a label image and the database's table (Eq. 6 costs per material).
// ROS-free. Unknown materials (never ascertained) get an explicit value, never 0: a known cost of
// 0 means "perfectly safe", which an unmeasured material is not.
#pragma once

#include "safe_locomotion/terrain/safety_cost_table.hpp"

#include <opencv2/core.hpp>

#include <limits>
#include <set>
#include <string>
#include <vector>

namespace safe_locomotion::perception {

struct CostImageOptions {
  float unknown_cost{-1.0f};  ///< value of a material the table does not know (negative: unmistakable) [-]
  /// Classes that are not terrain at all (the robot itself, no surface); their pixels get NaN.
  std::set<std::string> not_terrain{"robot", "unknown"};
};

/// CV_32FC1 image of the labels' safety costs. A label index outside `class_names` is not terrain
/// (NaN). Throws PerceptionError for an empty or non-CV_8UC1 label image or a finite, non-negative
/// unknown_cost (it would read as a known cost).
cv::Mat costImage(const cv::Mat& labels, const std::vector<std::string>& class_names,
                  const terrain::SafetyCostTable& table, const CostImageOptions& options = {});

}  // namespace safe_locomotion::perception
