// Sole query: how well a sole rectangle at (cell, heading) is supported by the terrain, and the
// safety cost under it. ROS-free.
//
// Geometry (SoleGeometry):
//   1. Read the heights of the footprint's cells (precomputed offsets, SoleFootprintTable).
//   2. Fit a plane z = a + b x + c y to every observed cell. If every cell lies within
//      support_tolerance of it, the sole rests on that plane (a flat or uniformly sloped patch).
//   3. Otherwise the sole rests on the highest surface: the supporting cells are those within
//      support_tolerance below the highest cell, and the plane is fitted to them.
//   height = plane at the sole centre, tilt = angle of the plane normal to z, supported fraction =
//   supporting cells / footprint cells (unobserved and off-map cells never support),
//   roughness = max over supporting cells of (cell roughness, |plane residual|).
// Safety (SoleSafety), over the supporting cells only:
//   A cell is unknown when its label is absent from the cost table, or its label confidence is
//   below min_label_confidence. When at least unknown_fraction of the supporting cells are unknown,
//   the foothold is unknown and costs max(unknown_cost, worst known cell); otherwise it costs the
//   WORST known cell (worst case: a sole half on sponge is as dangerous as sponge; an area-weighted
//   mean would let a little of a bad material hide under a good one), and the few unknown cells
//   are taken as classifier noise at material borders.
// Fast path: a per-cell index, rebuilt when the map's version changes, marks cells whose whole
// sole-sized window is exactly flat (and of one confidently labelled material); their queries
// skip the loops. Results are identical to the slow path (tested).
#pragma once

#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/sole_footprint.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace safe_locomotion::terrain {

struct SupportParameters {
  double support_tolerance{0.015};   ///< a cell supports the sole when within this of the sole plane [m]
  double min_label_confidence{0.5};  ///< below it a cell's label counts as unknown [0, 1]
  double unknown_fraction{0.2};      ///< foothold unknown when this share of supporting cells is unknown [0, 1]
  double unknown_cost{0.0};          ///< safety cost assumed for an unknown foothold [-] (paper: default 0)
  bool use_flat_index{true};         ///< false: always take the general path (tests compare both)
};

/// Empty string when valid, else which parameter is wrong.
std::string validate(const SupportParameters& parameters);

/// Geometric support of a sole.
struct SoleGeometry {
  bool observed{false};         ///< false: no footprint cell has a height (everything below is unset)
  float height{0.0f};           ///< plane height at the sole centre [m]
  float normal_x{0.0f};         ///< plane normal, x component (unit normal, z >= 0) [-]
  float normal_y{0.0f};         ///< plane normal, y component [-]
  float tilt{0.0f};             ///< angle between the plane normal and z [rad]
  float supported_fraction{0};  ///< supporting cells / footprint cells [0, 1]
  float roughness{0.0f};        ///< [m]
  bool on_free_object{false};   ///< a supporting cell belongs to a free (movable) object
};

/// Safety of a sole, from the supporting cells of the last geometry query.
struct SoleSafety {
  bool known{false};            ///< false: unknown foothold (see unknown_fraction)
  float safety_cost{0.0f};      ///< c_s used for planning [-]
  LabelId label{kNoLabel};      ///< the label that set the cost (worst known, or the commonest unknown)
  float unknown_fraction{0.0f}; ///< share of supporting cells that are unknown [0, 1]
};

class SoleEvaluator {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  SoleEvaluator(const SoleFootprintTable& footprints, const SupportParameters& parameters);

  /// Uses `map` (kept by pointer; it must outlive the evaluator or the next setMap). Rebuilds the
  /// fast-path index when the map or its version changed. Throws std::invalid_argument when the
  /// map's resolution differs from the footprint table's.
  void setMap(const TerrainMap* map);
  /// Resolves `costs` against the map's label dictionary (call after setMap, and again whenever
  /// the table or the dictionary changes).
  void setCosts(const SafetyCostTable& costs);

  /// Geometry of the sole centred on cell (ix, iy) at heading index `heading`; remembers the
  /// supporting cells for safety(). Cells outside the map count as unobserved.
  SoleGeometry geometry(int ix, int iy, int heading);
  /// Safety over the supporting cells of the last geometry() call.
  SoleSafety safety() const;

  /// Safety cost of one cell [-]: its known cost, the unknown cost when unknown, NaN when unobserved.
  float cellCost(std::size_t index) const;
  /// True when the cell's label has a known cost and enough confidence.
  bool cellKnown(std::size_t index) const;
  /// Lower bound of the safety cost of any sole centred on cell `index`, at any heading, that has at
  /// least `min_supported_fraction` support [-]. Two bounds, the larger wins; both use the cells
  /// every heading covers (within half the sole width of the centre): (1) the highest known cost
  /// among those that surely support the sole (within support_tolerance of the highest cell it
  /// could touch); (2) at most (1 - min_supported_fraction) of the sole's cells do not support it,
  /// so at least k of those cells do, and the worst of them costs at least the k-th smallest cost.
  /// Unknown and unobserved cells count as 0.
  float costLowerBound(std::size_t index, double min_supported_fraction) const;

  /// True when so many cells under the sole at (ix, iy, heading) are unobserved or off the map that
  /// it cannot have `min_supported_fraction` support: geometry() would find it unsupported. A read
  /// of the heights only (no plane fit), for scans over many poses near the map's border.
  bool tooFewObserved(int ix, int iy, int heading, double min_supported_fraction) const;

  /// True when every sole centred on cell `index` gives the same answer at every heading (its whole
  /// window is exactly flat, fixed and of one confidently labelled material).
  bool headingInvariant(std::size_t index) const {
    return parameters_.use_flat_index && index < flat_.size() && flat_[index] == 3;
  }

  /// Highest observed cell of the window centred on cell `index` [m]; NaN when none is observed.
  float windowTop(std::size_t index) const { return window_top_[index]; }

  const TerrainMap* map() const { return map_; }
  const SoleFootprintTable& footprints() const { return footprints_; }
  const SupportParameters& parameters() const { return parameters_; }

 private:
  void rebuildFlatIndex();
  float labelCost(LabelId label, float confidence) const;

  const SoleFootprintTable& footprints_;
  SupportParameters parameters_;
  const TerrainMap* map_{nullptr};
  std::uint64_t indexed_version_{0};
  std::vector<float> cost_by_label_;          ///< NaN: unknown
  std::vector<std::uint8_t> flat_;            ///< 1: geometry flat over the window; 2: one known-confident label
  std::vector<float> window_top_;             ///< highest cell over the window [m]
  std::vector<FootprintCell> inscribed_;      ///< the cells within half the sole width (every heading covers them)
  std::size_t largest_footprint_{0};          ///< most cells of any heading's footprint
  mutable std::vector<float> scratch_costs_;
  // Scratch of the last geometry() query.
  std::vector<std::uint32_t> supporting_;
  std::vector<float> heights_;
  bool last_fast_{false};
  std::size_t last_center_{0};
};

}  // namespace safe_locomotion::terrain
