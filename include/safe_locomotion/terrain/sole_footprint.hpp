// The cells under a rectangular sole, precomputed for every discrete heading so that a sole query
// at (cell, heading) is one tight loop over a fixed offset list. ROS-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::terrain {

/// Size of the sole's contact rectangle.
struct SoleShape {
  double length{0.22};  ///< along the sole's x (forward) [m]
  double width{0.13};   ///< along the sole's y [m]
};

/// One cell under the sole, relative to the cell holding the sole centre.
struct FootprintCell {
  std::int16_t dx;  ///< cell offset along the map's x
  std::int16_t dy;  ///< cell offset along the map's y
  float ox;         ///< x of the cell centre minus the sole centre, map frame [m]
  float oy;         ///< y of the same [m]
};

class SoleFootprintTable {
 public:
  /// Footprints for `heading_count` headings k * 2 pi / heading_count on a grid of `resolution` [m].
  /// The sole centre is the centre of a cell. Throws std::invalid_argument on non-positive sizes,
  /// a resolution not finite or > 0, or heading_count not in [1, 256].
  SoleFootprintTable(const SoleShape& sole, double resolution, int heading_count);

  /// Cells whose centres lie inside the sole rectangle at heading index `heading` (0 <= heading < headingCount()).
  const std::vector<FootprintCell>& cells(int heading) const { return cells_[static_cast<std::size_t>(heading)]; }
  int headingCount() const { return static_cast<int>(cells_.size()); }
  /// Heading of index k [rad], in [0, 2 pi).
  double headingAngle(int heading) const;
  /// Largest |dx| or |dy| of any cell: a square of this half-size in cells holds every footprint.
  int radiusCells() const { return radius_cells_; }
  const SoleShape& sole() const { return sole_; }
  /// Grid resolution the offsets are for [m].
  double resolution() const { return resolution_; }

 private:
  SoleShape sole_;
  double resolution_;
  std::vector<std::vector<FootprintCell>> cells_;
  int radius_cells_{0};
};

}  // namespace safe_locomotion::terrain
