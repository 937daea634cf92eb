// Fuses labelled point clouds (already in the map's fixed frame) into a TerrainMap. ROS-free.
//
// Per cloud: each cell's top surface is its highest point; the points within top_band below it are
// the surface sample (their spread is the cell's roughness, their majority label its label vote).
// Per cell, over clouds: the height is a running mean (weight capped at max_weight so the map stays
// responsive); a top that differs by more than change_threshold replaces the cell (the scene
// changed: an object was put down or moved). The label confidence c rises towards 1 with agreeing
// votes, c += rate * p * (1 - c), falls with disagreeing ones, c -= rate * p * c, and the label
// switches when c drops below switch_confidence; p is the vote's share of the band's points.
// Bounded: memory is the map plus four scratch layers of the map's size, allocated once; time per
// cloud is O(points + touched cells), independent of the map's history.
#pragma once

#include "safe_locomotion/terrain/terrain_map.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::terrain {

/// One point of a labelled cloud (the fields of pcl::PointXYZL; label indexes the class names).
struct LabelledPoint {
  float x;             ///< [m], map frame
  float y;             ///< [m]
  float z;             ///< [m]
  std::uint32_t label; ///< classifier class index
};

struct FusionParameters {
  double min_z{-1.0};              ///< points below are dropped [m]
  double max_z{2.0};               ///< points above are dropped (ceiling, robot body) [m]
  double top_band{0.02};           ///< points this far below a cell's top belong to its surface [m]
  double change_threshold{0.04};   ///< a new top this far from the stored height replaces it [m]
  int max_weight{20};              ///< cap on the running-mean weight [-], >= 1
  double label_rate{0.3};          ///< confidence update rate (0, 1]
  double first_confidence{0.7};    ///< confidence of a cell's first label vote (times its share) (0, 1]
  double switch_confidence{0.2};   ///< the label switches when confidence falls below this [0, 1)
};

/// Empty string when valid, else which parameter is wrong.
std::string validate(const FusionParameters& parameters);

/// What one integrate() call did.
struct FusionReport {
  std::size_t points_used{0};     ///< points that fell on the map within [min_z, max_z]
  std::size_t points_dropped{0};  ///< NaN, off the map or out of the z range
  std::size_t cells_updated{0};
};

class TerrainFusion {
 public:
  /// Fuses into `map` (kept by pointer; it must outlive this). Throws std::invalid_argument on
  /// invalid parameters or a null map.
  TerrainFusion(TerrainMap* map, const FusionParameters& parameters);

  /// Adds one cloud. `class_names[label]` names each point's material ("" or out of range = no label).
  FusionReport integrate(const std::vector<LabelledPoint>& points, const std::vector<std::string>& class_names);

 private:
  TerrainMap* map_;
  FusionParameters parameters_;
  std::vector<float> scan_top_;
  std::vector<float> scan_low_;
  std::vector<std::uint16_t> scan_count_;
  std::vector<std::uint16_t> vote_count_;
  std::vector<LabelId> vote_label_;
  std::vector<std::uint32_t> touched_;
  std::vector<std::size_t> point_cell_;
};

}  // namespace safe_locomotion::terrain
