// When the heuristic survives a terrain change. Costs only rise (an ascertainment raising a
// material, a known cost where the unknown one was planned with) or the map changes only where
// every bound is already the least landing cost there is (1: a step on a free foothold): then no
// real cost-to-go can have dropped below a stored bound, and the search stays optimal on the new
// terrain with the old values (admissible; the forward A* reopens nodes where they are no longer
// exact). Anything else (a label forgotten, a cheaper cost, a change near a costly or unusable cell
// or near the goal feet) rebuilds.
#include "safe_locomotion/planner/heuristics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safe_locomotion::planner {

bool DijkstraHeuristic::levelAround(const FootstepGraph& graph, const std::vector<std::size_t>& changed,
                                     int window) const {
  // Every foothold a step from or onto the changed soles can reach: the changed cells' box grown by
  // the sole window and the longest step. Level within half the height-change threshold there,
  // no stride near the change was dropped for its height.
  int x0 = fine_x_, y0 = fine_y_, x1 = -1, y1 = -1;
  for (const std::size_t i : changed) {
    const int ix = static_cast<int>(i % static_cast<std::size_t>(fine_x_));
    const int iy = static_cast<int>(i / static_cast<std::size_t>(fine_x_));
    x0 = std::min(x0, ix);
    y0 = std::min(y0, iy);
    x1 = std::max(x1, ix);
    y1 = std::max(y1, iy);
  }
  const int reach = 2 * window + static_cast<int>(std::ceil(one_step_reach_ / fine_resolution_)) + 1;
  const std::vector<float>& height = snapshot_.height();
  float low = std::numeric_limits<float>::infinity(), high = -std::numeric_limits<float>::infinity();
  for (int y = std::max(0, y0 - reach); y <= std::min(fine_y_ - 1, y1 + reach); ++y) {
    for (int x = std::max(0, x0 - reach); x <= std::min(fine_x_ - 1, x1 + reach); ++x) {
      const float h = height[static_cast<std::size_t>(y) * static_cast<std::size_t>(fine_x_) + static_cast<std::size_t>(x)];
      if (std::isnan(h)) continue;
      low = std::min(low, h);
      high = std::max(high, h);
    }
  }
  return !(high - low > 0.5 * graph.model().limits.height_change_threshold);
}

bool DijkstraHeuristic::boundsStillHold(const FootstepGraph& graph, bool* altered) const {
  *altered = true;
  // Another graph (new parameters) never keeps anything: the bounds depend on its parameters.
  if (levels_graph_ != &graph || levels_graph_id_ != graph.id() || graph.map() == nullptr) return false;
  const terrain::TerrainMap& map = *graph.map();
  const PlannerParameters& p = graph.parameters();
  if (!terrain::costsOnlyRose(levels_costs_, graph.costEntries(), p.support.unknown_cost)) return false;
  std::vector<std::size_t> changed;
  if (!snapshot_.changedCells(map, &changed)) return false;
  *altered = !changed.empty() || levels_costs_ != graph.costEntries();
  if (changed.empty()) return true;
  if (map.sizeX() != fine_x_ || map.sizeY() != fine_y_) return false;
  // Every cell whose sole window (grown by the obstacle margin) covers a changed cell: the changed
  // cells dilated by that radius, along the rows and then along the columns.
  const int r = static_cast<int>(std::ceil((graph.soleCircumradius() + p.obstacle_margin) / fine_resolution_)) + 1;
  std::vector<std::uint8_t> rows(map.cellCount(), 0), seen(map.cellCount(), 0);
  std::vector<std::size_t> row_cells;
  for (const std::size_t i : changed) {
    const int ix = static_cast<int>(i % static_cast<std::size_t>(fine_x_));
    const int iy = static_cast<int>(i / static_cast<std::size_t>(fine_x_));
    for (int x = std::max(0, ix - r); x <= std::min(fine_x_ - 1, ix + r); ++x) {
      const std::size_t j = map.index(x, iy);
      if (!rows[j]) row_cells.push_back(j);
      rows[j] = 1;
    }
  }
  const bool lattice = !lattice_to_go_.empty() || !cell_landing_.empty();
  const auto holds = [&](int ix, int iy) {
    const std::size_t fine = map.index(ix, iy);
    const std::uint8_t level = fine_level_[fine];
    if (level == 255) return false;  // no landing before: one may be possible now
    const std::size_t coarse = static_cast<std::size_t>(iy / m_) * static_cast<std::size_t>(size_x_) +
                               static_cast<std::size_t>(ix / m_);
    if (level_cost_[coarse * kLevels + level] != 0.0f) return false;
    if (!lattice) return true;
    const std::size_t cell = static_cast<std::size_t>(iy / lm_) * static_cast<std::size_t>(lsize_x_) +
                             static_cast<std::size_t>(ix / lm_);
    if (cell_landing_[cell] != 1.0f) return false;
    if (group_block_[cell] == kNoBlock) return true;
    // Headings evaluated on the old terrain (not yet evaluated ones will be on the new one).
    const float* groups = &group_landing_[group_block_[cell] * static_cast<std::size_t>(group_count_)];
    for (int g = 0; g < group_count_; ++g) {
      if (!std::isnan(groups[g]) && groups[g] != 1.0f) return false;
    }
    return true;
  };
  for (const std::size_t i : row_cells) {
    const int ix = static_cast<int>(i % static_cast<std::size_t>(fine_x_));
    const int iy = static_cast<int>(i / static_cast<std::size_t>(fine_x_));
    for (int y = std::max(0, iy - r); y <= std::min(fine_y_ - 1, iy + r); ++y) {
      const std::size_t j = map.index(ix, y);
      if (seen[j]) continue;
      seen[j] = 1;
      if (!holds(ix, y)) return false;
    }
  }
  // The exact lattice steps drop long strides between footholds of different heights: where the
  // old terrain around the change was not level, a stride dropped there may be a step now.
  if (lm_ == 1 && heading_group_ == 1 && !levelAround(graph, changed, r)) return false;
  // The closing step's cost (the seeds of the lattice search) is that of the goal feet's footholds.
  if (have_goal_) {
    for (const LatticeState& target : last_goal_.snapped) {
      if (map.contains(target.ix, target.iy) && seen[map.index(target.ix, target.iy)]) return false;
    }
  }
  return true;
}

double planCostRise(const std::vector<std::string>& materials, const std::map<std::string, double>& before,
                    const std::map<std::string, double>& now, double unknown_cost, double safety_weight) {
  const auto cost = [&](const std::map<std::string, double>& table, const std::string& label) {
    const auto it = table.find(label);
    return it == table.end() ? unknown_cost : it->second;
  };
  double rise = 0.0;
  for (const std::string& label : materials) {
    if (!label.empty()) rise += cost(now, label) - cost(before, label);
  }
  return safety_weight * rise;
}

}  // namespace safe_locomotion::planner
