#include "safe_locomotion/terrain/terrain_map.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::terrain {

std::string validate(const GridGeometry& geometry, std::size_t max_cells) {
  if (!std::isfinite(geometry.origin.x()) || !std::isfinite(geometry.origin.y())) {
    return "map origin must be finite [m]";
  }
  if (!std::isfinite(geometry.resolution) || geometry.resolution <= 0.0 || geometry.resolution > 0.02 + 1e-12) {
    return "map resolution must be in (0, 0.02] [m], got " + std::to_string(geometry.resolution);
  }
  if (geometry.size_x <= 0 || geometry.size_y <= 0) return "map size must be > 0 cells in x and y";
  const std::size_t cells = static_cast<std::size_t>(geometry.size_x) * static_cast<std::size_t>(geometry.size_y);
  if (cells > max_cells) {
    return "map of " + std::to_string(cells) + " cells exceeds the limit of " + std::to_string(max_cells);
  }
  return {};
}

TerrainMap::TerrainMap(const GridGeometry& geometry) : geometry_(geometry) {
  const std::string error = validate(geometry);
  if (!error.empty()) throw std::invalid_argument(error);
  const std::size_t cells = static_cast<std::size_t>(geometry.size_x) * static_cast<std::size_t>(geometry.size_y);
  height_.assign(cells, std::numeric_limits<float>::quiet_NaN());
  roughness_.assign(cells, 0.0f);
  label_.assign(cells, kNoLabel);
  confidence_.assign(cells, 0.0f);
  observations_.assign(cells, 0);
  flags_.assign(cells, kFlagNone);
}

bool TerrainMap::isEmpty() const {
  for (float h : height_) {
    if (!std::isnan(h)) return false;
  }
  return true;
}

bool TerrainMap::cellAt(double x, double y, int* ix, int* iy) const {
  if (!std::isfinite(x) || !std::isfinite(y) || height_.empty()) return false;
  const double fx = std::floor((x - geometry_.origin.x()) / geometry_.resolution);
  const double fy = std::floor((y - geometry_.origin.y()) / geometry_.resolution);
  if (fx < 0.0 || fy < 0.0 || fx >= geometry_.size_x || fy >= geometry_.size_y) return false;
  *ix = static_cast<int>(fx);
  *iy = static_cast<int>(fy);
  return true;
}

Eigen::Vector2d TerrainMap::cellCenter(int ix, int iy) const {
  return geometry_.origin + geometry_.resolution * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

std::uint64_t TerrainMap::nextVersion() {
  static std::atomic<std::uint64_t> counter{1};
  return counter.fetch_add(1);
}

void TerrainMap::touch() { version_ = nextVersion(); }

LabelId TerrainMap::labelId(const std::string& name) {
  if (name.empty()) return kNoLabel;
  const auto found = label_ids_.find(name);
  if (found != label_ids_.end()) return found->second;
  if (label_names_.size() >= 65535u) throw std::length_error("terrain map label dictionary is full");
  const auto id = static_cast<LabelId>(label_names_.size());
  label_names_.push_back(name);
  label_ids_.emplace(name, id);
  return id;
}

LabelId TerrainMap::findLabel(const std::string& name) const {
  const auto found = label_ids_.find(name);
  return found == label_ids_.end() ? kNoLabel : found->second;
}

const std::string& TerrainMap::labelName(LabelId id) const {
  return id < label_names_.size() ? label_names_[id] : label_names_[0];
}

void TerrainMap::clear() {
  std::fill(height_.begin(), height_.end(), std::numeric_limits<float>::quiet_NaN());
  std::fill(roughness_.begin(), roughness_.end(), 0.0f);
  std::fill(label_.begin(), label_.end(), kNoLabel);
  std::fill(confidence_.begin(), confidence_.end(), 0.0f);
  std::fill(observations_.begin(), observations_.end(), 0);
  std::fill(flags_.begin(), flags_.end(), kFlagNone);
  touch();
}

}  // namespace safe_locomotion::terrain
