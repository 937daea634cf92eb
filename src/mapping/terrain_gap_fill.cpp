#include "safe_locomotion/mapping/terrain_gap_fill.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace safe_locomotion::mapping {
namespace {
constexpr float kLevel = 0.01f;  // two ends this close in height are one surface [m]
}  // namespace

std::size_t fillShortGaps(terrain::TerrainMap& map, int max_cells, double max_step) {
  if (max_cells < 0) throw std::invalid_argument("gap fill: max_cells must be >= 0");
  if (!(max_step >= 0.0 && std::isfinite(max_step))) throw std::invalid_argument("gap fill: max_step must be >= 0 m");
  if (max_cells == 0 || map.cellCount() == 0) return 0;
  const std::vector<float> before = map.height();  // fills read only what was observed
  std::vector<float>& height = map.height();
  std::size_t filled = 0;
  // One line of cells: first index and stride between neighbours, n cells.
  const auto line = [&](std::size_t first, std::size_t stride, int n) {
    int last_seen = -1;
    for (int k = 0; k < n; ++k) {
      const std::size_t i = first + static_cast<std::size_t>(k) * stride;
      if (std::isnan(before[i])) continue;
      const int gap = k - last_seen - 1;
      if (last_seen >= 0 && gap > 0 && gap <= max_cells) {
        const std::size_t a = first + static_cast<std::size_t>(last_seen) * stride;
        if (std::abs(before[a] - before[i]) <= max_step) {
          // The lower end (a shadow lies behind a step down); of two ends on one level, the surer
          // label (under a stance sole the map has no material).
          const bool level = std::abs(before[a] - before[i]) <= kLevel;
          const float* confidence = map.confidence().data();
          const std::size_t low = level ? (confidence[a] >= confidence[i] ? a : i) : (before[a] < before[i] ? a : i);
          for (int g = last_seen + 1; g < k; ++g) {
            const std::size_t j = first + static_cast<std::size_t>(g) * stride;
            if (!std::isnan(height[j]) && height[j] <= before[low]) continue;  // the other pass was lower
            if (std::isnan(height[j])) ++filled;
            height[j] = before[low];
            map.roughness()[j] = 0.0f;
            map.label()[j] = map.label()[low];
            map.confidence()[j] = map.confidence()[low];
            map.observations()[j] = 0;
          }
        }
      }
      last_seen = k;
    }
  };
  const int nx = map.sizeX(), ny = map.sizeY();
  for (int iy = 0; iy < ny; ++iy) line(map.index(0, iy), 1, nx);
  for (int ix = 0; ix < nx; ++ix) line(map.index(ix, 0), static_cast<std::size_t>(nx), ny);
  if (filled > 0) map.touch();
  return filled;
}

}  // namespace safe_locomotion::mapping
