// What changed between two versions of a terrain map, and whether a cost table change only raised
// costs. A planner keeps its lower bounds where nothing can have become cheaper. ROS-free.
#pragma once

#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace safe_locomotion::terrain {

/// A copy of the layers a sole query reads (height, roughness, label, confidence, flags).
class TerrainSnapshot {
 public:
  /// Copies `map`'s layers and its label dictionary.
  void take(const TerrainMap& map);
  /// Forgets the copy (changedCells() is false afterwards).
  void clear();
  bool empty() const { return height_.empty(); }
  /// The copied heights (NaN where unobserved), indexed as the map's cells.
  const std::vector<float>& height() const { return height_; }

  /// The indices of the cells whose content differs in `map`, in increasing order. False when the
  /// maps cannot be compared cell by cell (nothing taken, another grid, or a label id that names
  /// another material): then everything counts as changed.
  bool changedCells(const TerrainMap& map, std::vector<std::size_t>* cells) const;

 private:
  GridGeometry geometry_;
  std::vector<float> height_;
  std::vector<float> roughness_;
  std::vector<LabelId> label_;
  std::vector<float> confidence_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::string> label_names_;
};

/// True when no sole can cost less under `now` than under `before` (label -> cost, as
/// SafetyCostTable::entries()): every label known before is still known at no lower cost, and every
/// newly known label costs at least `unknown_cost` (what an unknown foothold was planned with). A
/// sole costs its worst known supporting cell, or at least unknown_cost when unknown, so each of
/// those only raises it. Forgetting a label can lower a sole's cost (its cells then count as noise).
bool costsOnlyRose(const std::map<std::string, double>& before, const std::map<std::string, double>& now,
                   double unknown_cost);

}  // namespace safe_locomotion::terrain
