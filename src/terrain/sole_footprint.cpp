#include "safe_locomotion/terrain/sole_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::terrain {

SoleFootprintTable::SoleFootprintTable(const SoleShape& sole, double resolution, int heading_count)
    : sole_(sole), resolution_(resolution) {
  if (!std::isfinite(sole.length) || !std::isfinite(sole.width) || sole.length <= 0.0 || sole.width <= 0.0) {
    throw std::invalid_argument("sole length and width must be finite and > 0 [m]");
  }
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    throw std::invalid_argument("footprint resolution must be finite and > 0 [m]");
  }
  if (heading_count < 1 || heading_count > 256) {
    throw std::invalid_argument("heading count must be in [1, 256]");
  }
  const double half_length = 0.5 * sole.length;
  const double half_width = 0.5 * sole.width;
  const int reach = static_cast<int>(std::ceil(std::hypot(half_length, half_width) / resolution)) + 1;
  cells_.resize(static_cast<std::size_t>(heading_count));
  for (int k = 0; k < heading_count; ++k) {
    const double yaw = headingAngle(k);
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    auto& list = cells_[static_cast<std::size_t>(k)];
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const double x = dx * resolution;
        const double y = dy * resolution;
        // Into the sole frame; a tiny slack keeps cells exactly on the border deterministic.
        const double along = c * x + s * y;
        const double across = -s * x + c * y;
        if (std::abs(along) <= half_length + 1e-9 && std::abs(across) <= half_width + 1e-9) {
          list.push_back({static_cast<std::int16_t>(dx), static_cast<std::int16_t>(dy), static_cast<float>(x),
                          static_cast<float>(y)});
          radius_cells_ = std::max({radius_cells_, std::abs(dx), std::abs(dy)});
        }
      }
    }
    if (list.empty()) {
      // A sole smaller than a cell still covers the cell it is centred in.
      list.push_back({0, 0, 0.0f, 0.0f});
    }
  }
}

double SoleFootprintTable::headingAngle(int heading) const {
  return 2.0 * M_PI * static_cast<double>(heading) / static_cast<double>(cells_.size());
}

}  // namespace safe_locomotion::terrain
