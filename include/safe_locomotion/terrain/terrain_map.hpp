// A 2.5D labelled terrain map: a fixed-size grid with per-cell height, roughness, material label,
// label confidence and observation count. ROS-free.
//
// Memory is bounded by construction: the grid size is fixed when the map is made (about 17 bytes
// per cell: 8 m x 8 m at 0.02 m is 160 000 cells, 2.7 MB). Cells are stored layer by layer
// (structure of arrays) so that sole queries read one contiguous layer at a time.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace safe_locomotion::terrain {

/// Index of a material label in a map's label dictionary; 0 means "no label".
using LabelId = std::uint16_t;
constexpr LabelId kNoLabel = 0;

/// Per-cell flag bits.
enum CellFlags : std::uint8_t {
  kFlagNone = 0,
  kFlagFreeObject = 1,  ///< the top surface belongs to a free (movable) object
};

/// Where a map lies and how fine it is.
struct GridGeometry {
  Eigen::Vector2d origin{0.0, 0.0};  ///< corner of cell (0, 0) with the smallest x, y [m]
  double resolution{0.02};           ///< cell edge length [m]
  int size_x{0};                     ///< number of cells along x
  int size_y{0};                     ///< number of cells along y
};

/// Empty string when valid (resolution in (0, 0.02], sizes > 0, at most `max_cells` cells), else why not.
std::string validate(const GridGeometry& geometry, std::size_t max_cells = 16u * 1024u * 1024u);

class TerrainMap {
 public:
  /// An empty 0 x 0 map (isEmpty() is true).
  TerrainMap() = default;

  /// A map with every cell unobserved. Throws std::invalid_argument when `geometry` is invalid.
  explicit TerrainMap(const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }
  int sizeX() const { return geometry_.size_x; }
  int sizeY() const { return geometry_.size_y; }
  /// Cell edge length [m].
  double resolution() const { return geometry_.resolution; }
  std::size_t cellCount() const { return height_.size(); }

  /// True when no cell has a height (nothing observed or rasterised yet).
  bool isEmpty() const;

  /// Cell holding the point (x, y) [m]; false when outside the map (cell unchanged).
  bool cellAt(double x, double y, int* ix, int* iy) const;
  /// True when cell (ix, iy) is inside the map.
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < sizeX() && iy < sizeY(); }
  /// Linear index of cell (ix, iy); the cell must be inside the map.
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(sizeX()) + static_cast<std::size_t>(ix);
  }
  /// Centre of cell (ix, iy) [m].
  Eigen::Vector2d cellCenter(int ix, int iy) const;

  // Layers, indexed by index(ix, iy). Height is NaN where unobserved.
  std::vector<float>& height() { return height_; }                 ///< top surface z [m]
  const std::vector<float>& height() const { return height_; }
  std::vector<float>& roughness() { return roughness_; }           ///< height spread within the cell [m]
  const std::vector<float>& roughness() const { return roughness_; }
  std::vector<LabelId>& label() { return label_; }                 ///< material label id
  const std::vector<LabelId>& label() const { return label_; }
  std::vector<float>& confidence() { return confidence_; }         ///< label confidence [0, 1]
  const std::vector<float>& confidence() const { return confidence_; }
  std::vector<std::uint16_t>& observations() { return observations_; }  ///< number of fused observations (saturates)
  const std::vector<std::uint16_t>& observations() const { return observations_; }
  std::vector<std::uint8_t>& flags() { return flags_; }            ///< CellFlags bits
  const std::vector<std::uint8_t>& flags() const { return flags_; }

  /// Id of a material label, adding it to the dictionary when new. "" gives kNoLabel.
  /// Throws std::length_error beyond 65535 labels.
  LabelId labelId(const std::string& name);
  /// Id of a known label, or kNoLabel when the dictionary does not hold it.
  LabelId findLabel(const std::string& name) const;
  /// Name of a label id ("" for kNoLabel or an id out of range).
  const std::string& labelName(LabelId id) const;
  /// Number of dictionary entries including kNoLabel.
  std::size_t labelCount() const { return label_names_.size(); }

  /// Marks the map as changed; caches keyed on version() become stale. Call after editing layers.
  void touch();
  /// Changes whenever the content changes (every touch()); unique across all maps of the process,
  /// so equal versions mean equal content (a copy keeps its original's version until touched).
  std::uint64_t version() const { return version_; }

  /// Unobserves every cell (the label dictionary is kept).
  void clear();

 private:
  GridGeometry geometry_;
  std::vector<float> height_;
  std::vector<float> roughness_;
  std::vector<LabelId> label_;
  std::vector<float> confidence_;
  std::vector<std::uint16_t> observations_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::string> label_names_{std::string()};
  std::unordered_map<std::string, LabelId> label_ids_;
  std::uint64_t version_{nextVersion()};
  static std::uint64_t nextVersion();
};

}  // namespace safe_locomotion::terrain
