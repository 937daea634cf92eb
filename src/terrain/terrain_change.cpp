#include "safe_locomotion/terrain/terrain_change.hpp"

#include <cmath>
#include <cstring>

namespace safe_locomotion::terrain {
namespace {

/// Bitwise equality, so that two NaN heights (unobserved) compare equal.
bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

}  // namespace

void TerrainSnapshot::take(const TerrainMap& map) {
  geometry_ = map.geometry();
  height_ = map.height();
  roughness_ = map.roughness();
  label_ = map.label();
  confidence_ = map.confidence();
  flags_ = map.flags();
  label_names_.resize(map.labelCount());
  for (std::size_t id = 0; id < map.labelCount(); ++id) label_names_[id] = map.labelName(static_cast<LabelId>(id));
}

void TerrainSnapshot::clear() {
  height_.clear();
  roughness_.clear();
  label_.clear();
  confidence_.clear();
  flags_.clear();
  label_names_.clear();
}

bool TerrainSnapshot::changedCells(const TerrainMap& map, std::vector<std::size_t>* cells) const {
  cells->clear();
  const GridGeometry& g = map.geometry();
  if (empty() || g.size_x != geometry_.size_x || g.size_y != geometry_.size_y ||
      g.resolution != geometry_.resolution || g.origin != geometry_.origin || map.cellCount() != height_.size()) {
    return false;
  }
  // Label ids are per map: the ids both dictionaries hold must name the same materials.
  const std::size_t shared_labels = std::min(label_names_.size(), map.labelCount());
  for (std::size_t id = 0; id < shared_labels; ++id) {
    if (label_names_[id] != map.labelName(static_cast<LabelId>(id))) return false;
  }
  const float* height = map.height().data();
  const float* roughness = map.roughness().data();
  const LabelId* label = map.label().data();
  const float* confidence = map.confidence().data();
  const std::uint8_t* flags = map.flags().data();
  for (std::size_t i = 0; i < height_.size(); ++i) {
    if (!sameBits(height[i], height_[i]) || !sameBits(roughness[i], roughness_[i]) || label[i] != label_[i] ||
        !sameBits(confidence[i], confidence_[i]) || flags[i] != flags_[i]) {
      cells->push_back(i);
    }
  }
  return true;
}

bool costsOnlyRose(const std::map<std::string, double>& before, const std::map<std::string, double>& now,
                   double unknown_cost) {
  for (const auto& [label, cost] : before) {
    const auto current = now.find(label);
    if (current == now.end() || current->second < cost) return false;
  }
  for (const auto& [label, cost] : now) {
    if (before.count(label) == 0 && cost < unknown_cost) return false;
  }
  return true;
}

}  // namespace safe_locomotion::terrain
