#include "safe_locomotion/terrain/terrain_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::terrain {
namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::size_t kOff = std::numeric_limits<std::size_t>::max();
}  // namespace

std::string validate(const FusionParameters& p) {
  if (!std::isfinite(p.min_z) || !std::isfinite(p.max_z) || p.min_z >= p.max_z) return "need finite min_z < max_z [m]";
  if (!std::isfinite(p.top_band) || p.top_band <= 0.0) return "top_band must be finite and > 0 [m]";
  if (!std::isfinite(p.change_threshold) || p.change_threshold <= 0.0) return "change_threshold must be > 0 [m]";
  if (p.max_weight < 1 || p.max_weight > 65535) return "max_weight must be in [1, 65535]";
  if (!(p.label_rate > 0.0 && p.label_rate <= 1.0)) return "label_rate must be in (0, 1]";
  if (!(p.first_confidence > 0.0 && p.first_confidence <= 1.0)) return "first_confidence must be in (0, 1]";
  if (!(p.switch_confidence >= 0.0 && p.switch_confidence < 1.0)) return "switch_confidence must be in [0, 1)";
  return {};
}

TerrainFusion::TerrainFusion(TerrainMap* map, const FusionParameters& parameters)
    : map_(map), parameters_(parameters) {
  if (map_ == nullptr) throw std::invalid_argument("terrain fusion needs a map");
  const std::string error = validate(parameters);
  if (!error.empty()) throw std::invalid_argument(error);
  const std::size_t cells = map_->cellCount();
  scan_top_.assign(cells, kNaN);
  scan_low_.assign(cells, kNaN);
  scan_count_.assign(cells, 0);
  vote_count_.assign(cells, 0);
  vote_label_.assign(cells, kNoLabel);
}

FusionReport TerrainFusion::integrate(const std::vector<LabelledPoint>& points,
                                      const std::vector<std::string>& class_names) {
  FusionReport report;
  std::vector<LabelId> class_label(class_names.size());
  for (std::size_t i = 0; i < class_names.size(); ++i) class_label[i] = map_->labelId(class_names[i]);

  // Pass 1: each cell's top in this cloud.
  point_cell_.resize(points.size());
  touched_.clear();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const LabelledPoint& p = points[k];
    int ix, iy;
    if (!std::isfinite(p.z) || p.z < parameters_.min_z || p.z > parameters_.max_z || !map_->cellAt(p.x, p.y, &ix, &iy)) {
      point_cell_[k] = kOff;
      ++report.points_dropped;
      continue;
    }
    const std::size_t i = map_->index(ix, iy);
    point_cell_[k] = i;
    ++report.points_used;
    if (std::isnan(scan_top_[i])) {
      touched_.push_back(static_cast<std::uint32_t>(i));
      scan_top_[i] = p.z;
    } else {
      scan_top_[i] = std::max(scan_top_[i], p.z);
    }
  }
  // Pass 2: the surface band of each cell, its spread and its majority label (Boyer-Moore vote).
  const float band = static_cast<float>(parameters_.top_band);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t i = point_cell_[k];
    if (i == kOff || points[k].z < scan_top_[i] - band) continue;
    scan_low_[i] = std::isnan(scan_low_[i]) ? points[k].z : std::min(scan_low_[i], points[k].z);
    if (scan_count_[i] < 65535) ++scan_count_[i];
    const LabelId label = points[k].label < class_label.size() ? class_label[points[k].label] : kNoLabel;
    if (vote_count_[i] == 0) {
      vote_label_[i] = label;
      vote_count_[i] = 1;
    } else if (vote_label_[i] == label) {
      if (vote_count_[i] < 65535) ++vote_count_[i];
    } else {
      --vote_count_[i];
    }
  }
  // Fuse the touched cells, then reset their scratch.
  const float change = static_cast<float>(parameters_.change_threshold);
  const float rate = static_cast<float>(parameters_.label_rate);
  for (const std::uint32_t i : touched_) {
    const float top = scan_top_[i];
    const float spread = scan_low_[i] >= top ? 0.0f : top - scan_low_[i];
    // The vote's share; Boyer-Moore's counter is a lower bound of (majority - others).
    const float share = vote_count_[i] == 0 ? 0.0f
                                            : std::min(1.0f, 0.5f + 0.5f * vote_count_[i] / static_cast<float>(scan_count_[i]));
    const LabelId vote = vote_count_[i] == 0 ? kNoLabel : vote_label_[i];
    float& height = map_->height()[i];
    float& roughness = map_->roughness()[i];
    std::uint16_t& observations = map_->observations()[i];
    LabelId& label = map_->label()[i];
    float& confidence = map_->confidence()[i];
    if (std::isnan(height) || std::abs(top - height) > change) {
      height = top;
      roughness = spread;
      observations = 1;
      label = vote;
      confidence = static_cast<float>(parameters_.first_confidence) * share;
    } else {
      const float weight = static_cast<float>(std::min<int>(observations, parameters_.max_weight));
      height = (height * weight + top) / (weight + 1.0f);
      roughness = (roughness * weight + spread) / (weight + 1.0f);
      if (observations < 65535) ++observations;
      if (vote == label) {
        confidence += rate * share * (1.0f - confidence);
      } else {
        confidence -= rate * share * confidence;
        if (confidence < parameters_.switch_confidence) {
          label = vote;
          confidence = static_cast<float>(parameters_.first_confidence) * share;
        }
      }
    }
    scan_top_[i] = kNaN;
    scan_low_[i] = kNaN;
    scan_count_[i] = 0;
    vote_count_[i] = 0;
    ++report.cells_updated;
  }
  if (report.cells_updated > 0) map_->touch();
  return report;
}

}  // namespace safe_locomotion::terrain
