// The terrain a swing sole passes over: the highest surface along the straight path of a sole from
// one pose to another, for the planner's swing clearance. ROS-free.
//
// The swept sole is covered by squares of half the sole width around points on the sole's long
// axis, sampled at most a cell apart along the path and along the axis: the sole's whole width and
// length, its corners rounded by at most (sqrt(2) - 1) x half the width. The squares come from a
// per-map max filter of the heights (rebuilt when the map's version changes, built when a search
// first asks for a rough bound or its owner asks for it: on a map whose highest cell leaves every
// swing room no search does, and the few corridors of the plan's swing apexes read the squares
// off the map itself), so one query is a few dozen look-ups. Unobserved cells count as nothing to clear.
#pragma once

#include "safe_locomotion/terrain/sole_footprint.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace safe_locomotion::terrain {

class SwingCorridor {
 public:
  explicit SwingCorridor(const SoleShape& sole) : sole_(sole) {}

  /// Uses `map` (kept by pointer; it must outlive the corridor or the next setMap); the max filter
  /// is rebuilt when the map or its version changed, at the first roughTop() or buildFilter()
  /// after that (until then highest() reads its squares off the map: the same values, for a few
  /// queries).
  void setMap(const TerrainMap* map);
  /// Builds the max filter and its blocks for the current map if not built yet: for a corridor
  /// that will answer many highest() queries.
  void buildFilter() const;

  /// Highest terrain [m] under a sole moving in a straight line from (x0, y0, yaw0) to (x1, y1,
  /// yaw1) [m, rad], both ends included; -infinity where nothing under it is observed.
  float highest(double x0, double y0, double yaw0, double x1, double y1, double yaw1) const;

  /// Highest observed cell of the whole map [m] (-infinity when none): a bound for every corridor.
  float mapTop() const { return map_top_; }

  /// A quick upper bound of highest() for the same two poses [m]: the highest cell of the blocks
  /// (kBlock x kBlock cells of the max filter) that the corridor's bounding box touches.
  float roughTop(double x0, double y0, double x1, double y1) const;

 private:
  /// Highest observed cell within radius_ cells of (ix, iy) (-infinity: none): top_ once built,
  /// else read off the map (the same cells, so the same value).
  float squareTop(int ix, int iy) const;

  SoleShape sole_;
  const TerrainMap* map_{nullptr};
  std::uint64_t version_{0};
  int radius_{0};                      ///< half-size of the squares [cells]
  // Built lazily (buildFilter) by const queries: a corridor serves one planner's thread.
  mutable bool filter_built_{false};
  mutable std::vector<float> top_;     ///< per cell: highest observed cell within radius_ cells (-inf: none)
  static constexpr int kBlock = 8;
  mutable int blocks_x_{0};
  mutable int blocks_y_{0};
  mutable std::vector<float> block_top_;  ///< per block of kBlock x kBlock cells: the highest top_
  float map_top_{-std::numeric_limits<float>::infinity()};
};

}  // namespace safe_locomotion::terrain
