// Semantic 3D map on OctoMap: labelled clouds fused with their sensor origin (free space cleared
// by ray casting, so a foothold that collapses or moves disappears), a label distribution per
// occupied voxel, and the planner's 2.5D terrain (height, label, confidence) extracted for a region.
// ROS-free.
#pragma once

#include "safe_locomotion/terrain/terrain_map.hpp"

#include <Eigen/Geometry>
#include <octomap/OcTree.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <unordered_map>
#include <vector>

namespace safe_locomotion::mapping {

struct SemanticMapParameters {
  double resolution{0.02};     ///< voxel edge [m], in [0.005, 0.2]
  double max_range{6.0};       ///< rays longer than this are cut (no endpoint) [m], > 0
  double label_memory{50.0};   ///< a voxel's label votes are scaled down once their sum passes this [-], >= 1
  /// Free space is cleared by one ray per block of ray_decimation^3 endpoint voxels (1, 2, 4 or 8):
  /// the rays are what an insertion costs, and neighbouring rays clear nearly the same voxels.
  int ray_decimation{4};
  double hit_probability{0.7}; ///< OctoMap sensor model, in (0.5, 1)
  double miss_probability{0.4};///< OctoMap sensor model, in (0, 0.5)
};

/// Empty string when valid, else which parameter is wrong.
std::string validate(const SemanticMapParameters& parameters);

/// What one insertion did.
struct InsertReport {
  std::size_t points{0};     ///< finite points inserted
  std::size_t dropped{0};    ///< non-finite points or labels out of range
  double milliseconds{0.0};  ///< wall time of the insertion [ms]
};

/// What the map knows about one voxel's material.
struct VoxelLabels {
  std::vector<float> votes;  ///< per class, decayed counts [-]
  double z_sum{0.0};         ///< sum of the z of the points that fell in it [m]
  double z_weight{0.0};      ///< their (decayed) number
};

class SemanticOctoMap {
 public:
  /// Throws std::invalid_argument on invalid parameters or no class names.
  SemanticOctoMap(const SemanticMapParameters& parameters, std::vector<std::string> class_names);

  const std::vector<std::string>& classNames() const { return class_names_; }
  const octomap::OcTree& tree() const { return tree_; }

  /// Fuses `cloud` (map frame [m]; label = index into classNames()) seen from `sensor_origin` [m]:
  /// rays from the origin clear free space, endpoints become occupied and vote for their label.
  /// Throws std::invalid_argument on a non-finite origin (nothing changes).
  InsertReport insert(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3d& sensor_origin);

  /// Label distribution of the occupied voxel holding `point`, or nullptr when that voxel is free
  /// or unknown.
  const VoxelLabels* labelsAt(const Eigen::Vector3d& point) const;

  /// Fills `map` (its geometry chooses the region) with the top occupied voxel of each cell's column
  /// between min_z and max_z: height = mean z of its points, label = most voted class, confidence =
  /// that class's share of the votes. Cells without an occupied voxel are unobserved. Classes named in
  /// `not_terrain` are skipped (the voxel below is taken). Returns the number of cells filled.
  std::size_t extractTerrain(terrain::TerrainMap& map, double min_z, double max_z,
                             const std::vector<std::string>& not_terrain = {"robot", "unknown"}) const;

  /// Number of occupied voxels holding label votes.
  std::size_t labelledVoxels() const;

 private:
  SemanticMapParameters parameters_;
  std::vector<std::string> class_names_;
  octomap::OcTree tree_;
  std::unordered_map<octomap::OcTreeKey, VoxelLabels, octomap::OcTreeKey::KeyHash> labels_;
};

}  // namespace safe_locomotion::mapping
