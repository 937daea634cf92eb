// Semantic 3D map on OctoMap: labelled clouds fused with their sensor origin (a surface voxel that
// a later scan sees through is cleared, so a foothold that collapses or moves disappears), a label
// distribution per occupied voxel, and the planner's 2.5D terrain (height, label, confidence)
// extracted for a region. ROS-free.
#pragma once

#include "safe_locomotion/mapping/direction_range_image.hpp"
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
  /// Direction bin of the scan's range image that clears seen-through voxels (tangent units on a
  /// cube face, ~[rad]), in [0.001, 0.1]: about 2-3 camera pixels, so every bin holds returns.
  double clearing_angle{0.01};
  /// A voxel is seen through when its centre is nearer than every return in its direction bin by
  /// this [m] (>= resolution, for depth noise) plus what a level surface spans along the ray within
  /// half a voxel and one bin ((resolution / 2 + range * clearing_angle) / sine of the ray's
  /// inclination): the floor voxels that a grazing ray passes on its way down stay, however sparse
  /// the returns, and a 6 cm foothold seen from 1 m away at 45 deg is cleared.
  double clearing_margin{0.02};
  double hit_probability{0.7}; ///< OctoMap sensor model, in (0.5, 1)
  double miss_probability{0.4};///< OctoMap sensor model, in (0, 0.5)
};

/// Empty string when valid, else which parameter is wrong.
std::string validate(const SemanticMapParameters& parameters);

/// What one insertion did.
struct InsertReport {
  std::size_t points{0};     ///< finite points inserted
  std::size_t dropped{0};    ///< non-finite points, points outside the octree or labels out of range
  std::size_t hit_voxels{0}; ///< voxels that points fell in (within max_range)
  std::size_t cleared_voxels{0};  ///< labelled voxels the scan saw through (one miss each)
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

  /// Fuses `cloud` (map frame [m]; label = index into classNames()) seen from `sensor_origin` [m].
  /// The points are binned into voxels first: each hit voxel gets one OctoMap hit and the label
  /// votes and heights of its points. Free space is carved where it matters, on the voxels that
  /// hold a surface: a labelled voxel whose centre lies clearly in front of every return of its
  /// direction (clearing_margin, within max_range; a longer return counts as one at max_range) gets one
  /// OctoMap miss, and loses its votes once free, unless the scan also hit it. Unknown space stays
  /// unknown (nothing reads free space). Cost: O(points + labelled voxels), no ray traversal.
  /// Throws std::invalid_argument on a non-finite origin (nothing changes).
  InsertReport insert(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3d& sensor_origin);

  /// Marks the ground under a sole the robot stands on (`sole`: the sole frame in the map frame, its
  /// z axis out of the sole; footprint `length` x `width` [m], both in (0, 1]): the robot's own body
  /// hides it from its cameras, yet it carries the robot, and a plan starts there. The voxels just
  /// below the sole plane get one hit each; those without votes of their own get one vote shared
  /// as the labelled voxels within 0.1 m around the footprint vote (none around: no label). A
  /// later scan of the spot adds its own votes. Throws std::invalid_argument on a non-finite pose or a
  /// footprint out of range (nothing changes). Returns the number of voxels marked.
  std::size_t addStanceSole(const Eigen::Isometry3d& sole, double length, double width);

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
  /// One voxel of the scan being inserted: its points' summed z and count; votes in scan_votes_.
  struct ScanVoxel {
    octomap::OcTreeKey key;
    double z_sum{0.0};
    std::uint32_t count{0};
  };

  /// Bins the cloud's valid points into scan_voxels_ and their returns into ranges_.
  void binScan(const pcl::PointCloud<pcl::PointXYZL>& cloud, const Eigen::Vector3f& origin, InsertReport& report);
  /// One miss on each labelled voxel the scan saw through; votes dropped once it is free.
  void clearSeenThrough(const Eigen::Vector3f& origin, InsertReport& report);
  /// One hit and the scan's votes on each scan voxel.
  void addHits(InsertReport& report);

  SemanticMapParameters parameters_;
  std::vector<std::string> class_names_;
  octomap::OcTree tree_;
  std::unordered_map<octomap::OcTreeKey, VoxelLabels, octomap::OcTreeKey::KeyHash> labels_;
  // Scratch of one insertion, kept so that an insertion allocates only for new voxels.
  DirectionRangeImage ranges_;
  std::unordered_map<octomap::OcTreeKey, std::uint32_t, octomap::OcTreeKey::KeyHash> scan_index_;
  std::vector<ScanVoxel> scan_voxels_;
  std::vector<float> scan_votes_;  ///< class_names_.size() per scan voxel
};

}  // namespace safe_locomotion::mapping
