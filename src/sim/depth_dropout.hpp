// Where a structured-light RGBD camera (an Orbbec Astra, the paper's camera, or a Kinect v1) returns
// no depth although the ray hits something (private to src/sim): at grazing incidence, in the
// projector's shadow beside a nearer edge, and on the pixels of an outline. Pure geometry of one
// frame, so frames stay deterministic.
#pragma once

#include "safe_locomotion/sim/camera.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace safe_locomotion::sim::detail {

/// One frame's true hits: depth t per pixel (infinite: nothing), and the hit surface's world normal.
struct DepthHits {
  int width{0}, height{0};
  const std::vector<double>* t{nullptr};
  const std::vector<Eigen::Vector3f>* normal{nullptr};  ///< world normal of every hit, unit length
  const std::vector<double>* ray_x{nullptr};            ///< (u - cx) / fx per column
  const std::vector<double>* ray_y{nullptr};            ///< (v - cy) / fy per row
  Eigen::Matrix3d world_from_optical{Eigen::Matrix3d::Identity()};
};

/// Sets `missing[i]` to 1 where the camera returns no depth for a hit, by the config's
/// depth_max_incidence, depth_baseline and depth_edge_jump (each 0: that effect off), else 0.
void findMissingDepth(const CameraConfig& config, const DepthHits& hits, std::vector<std::uint8_t>& missing);

}  // namespace safe_locomotion::sim::detail
