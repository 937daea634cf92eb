#include "safe_locomotion/terrain/sole_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::terrain {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint8_t kFlatGeometry = 1;
constexpr std::uint8_t kUniformLabel = 2;

/// Least-squares plane z = a + b x + c y from accumulated sums; horizontal through the mean when
/// the cells do not span a plane.
struct PlaneSums {
  double n{0}, x{0}, y{0}, xx{0}, xy{0}, yy{0}, z{0}, xz{0}, yz{0};
  void add(double px, double py, double pz) {
    n += 1.0; x += px; y += py; xx += px * px; xy += px * py; yy += py * py;
    z += pz; xz += px * pz; yz += py * pz;
  }
  void solve(double* a, double* b, double* c) const {
    *a = z / n;
    *b = 0.0;
    *c = 0.0;
    if (n < 3.0) return;
    // Centred normal equations for the slopes, then the offset.
    const double mx = x / n, my = y / n, mz = z / n;
    const double sxx = xx - n * mx * mx, sxy = xy - n * mx * my, syy = yy - n * my * my;
    const double sxz = xz - n * mx * mz, syz = yz - n * my * mz;
    const double det = sxx * syy - sxy * sxy;
    if (std::abs(det) < 1e-14) return;
    *b = (sxz * syy - syz * sxy) / det;
    *c = (syz * sxx - sxz * sxy) / det;
    *a = mz - *b * mx - *c * my;
  }
};

/// dst[i] = reduce of src over a window of +-k cells along one axis; `outside` for cells off the map.
/// Cells at least k from the border take a loop without bounds checks (most of a map).
template <typename T, typename Reduce>
void slidingReduce(const std::vector<T>& src, std::vector<T>* dst, int nx, int ny, int k, bool along_x, T outside,
                   Reduce reduce) {
  dst->resize(src.size());
  if (!along_x) {
    // Along y row by row: each output row is its own source row reduced with the 2k others, in
    // contiguous sweeps (the column order read a new cache line per tap). The same operands as
    // along x; these reductions (min, max, NaN operands skipped) do not depend on their order.
    for (int iy = 0; iy < ny; ++iy) {
      T* out = dst->data() + static_cast<std::size_t>(iy) * nx;
      std::copy(src.begin() + static_cast<std::ptrdiff_t>(iy) * nx, src.begin() + static_cast<std::ptrdiff_t>(iy + 1) * nx, out);
      for (int d = -k; d <= k; ++d) {
        const int j = iy + d;
        if (d == 0) continue;
        if (j < 0 || j >= ny) {
          for (int ix = 0; ix < nx; ++ix) out[ix] = reduce(out[ix], outside);
        } else {
          const T* row = src.data() + static_cast<std::size_t>(j) * nx;
          for (int ix = 0; ix < nx; ++ix) out[ix] = reduce(out[ix], row[ix]);
        }
      }
    }
    return;
  }
  const std::ptrdiff_t stride = 1;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * nx + ix;
      const int along = along_x ? ix : iy;
      const int extent = along_x ? nx : ny;
      T acc = src[i];
      if (along >= k && along + k < extent) {
        const T* p = src.data() + static_cast<std::ptrdiff_t>(i) - k * stride;
        for (int d = 0; d <= 2 * k; ++d, p += stride) acc = reduce(acc, *p);
      } else {
        for (int d = -k; d <= k; ++d) {
          const int j = along + d;
          acc = reduce(acc, j >= 0 && j < extent ? src[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + d * stride)]
                                                 : outside);
        }
      }
      (*dst)[i] = acc;
    }
  }
}

template <typename T, typename Reduce>
std::vector<T> windowReduce(const std::vector<T>& src, int nx, int ny, int k, T outside, Reduce reduce) {
  std::vector<T> along_x, both;
  slidingReduce(src, &along_x, nx, ny, k, true, outside, reduce);
  slidingReduce(along_x, &both, nx, ny, k, false, outside, reduce);
  return both;
}

}  // namespace

std::string validate(const SupportParameters& p) {
  if (!std::isfinite(p.support_tolerance) || p.support_tolerance <= 0.0) {
    return "support_tolerance must be finite and > 0 [m]";
  }
  if (!(p.min_label_confidence >= 0.0 && p.min_label_confidence <= 1.0)) return "min_label_confidence must be in [0, 1]";
  if (!(p.unknown_fraction > 0.0 && p.unknown_fraction <= 1.0)) return "unknown_fraction must be in (0, 1]";
  if (!std::isfinite(p.unknown_cost) || p.unknown_cost < 0.0) return "unknown_cost must be finite and >= 0";
  return {};
}

SoleEvaluator::SoleEvaluator(const SoleFootprintTable& footprints, const SupportParameters& parameters)
    : footprints_(footprints), parameters_(parameters) {
  const std::string error = validate(parameters);
  if (!error.empty()) throw std::invalid_argument(error);
}

void SoleEvaluator::setMap(const TerrainMap* map) {
  if (map != nullptr && map->cellCount() > 0 &&
      std::abs(map->resolution() - footprints_.resolution()) > 1e-9 * footprints_.resolution()) {
    throw std::invalid_argument("terrain map resolution differs from the sole footprint resolution");
  }
  map_ = map;
  // Versions are unique per content, so a copy of an indexed map reuses its index.
  if (map_ != nullptr && map_->version() != indexed_version_) rebuildFlatIndex();
}

void SoleEvaluator::rebuildFlatIndex() {
  indexed_version_ = map_->version();
  const int nx = map_->sizeX();
  const int ny = map_->sizeY();
  const int k = footprints_.radiusCells();
  const std::size_t cells = map_->cellCount();
  const auto& height = map_->height();
  // A cell is "plain" when observed, smooth and not on a free object; the window must be all plain.
  std::vector<std::uint8_t> plain(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    plain[i] = !std::isnan(height[i]) && map_->roughness()[i] <= 0.0f && map_->flags()[i] == kFlagNone;
  }
  const auto min_u8 = [](std::uint8_t a, std::uint8_t b) { return std::min(a, b); };
  const auto min_f = [](float a, float b) { return std::isnan(b) ? a : std::min(a, b); };
  const auto max_f = [](float a, float b) { return std::isnan(b) ? a : std::max(a, b); };
  const auto min_l = [](LabelId a, LabelId b) { return std::min(a, b); };
  const auto max_l = [](LabelId a, LabelId b) { return std::max(a, b); };
  const std::vector<std::uint8_t> all_plain = windowReduce<std::uint8_t>(plain, nx, ny, k, 0, min_u8);
  const std::vector<float> h_min = windowReduce<float>(height, nx, ny, k, kNaN, min_f);
  const std::vector<float> h_max = windowReduce<float>(height, nx, ny, k, kNaN, max_f);
  const std::vector<LabelId> l_min = windowReduce<LabelId>(map_->label(), nx, ny, k, kNoLabel, min_l);
  const std::vector<LabelId> l_max = windowReduce<LabelId>(map_->label(), nx, ny, k, kNoLabel, max_l);
  const std::vector<float> c_min = windowReduce<float>(map_->confidence(), nx, ny, k, 0.0f, min_f);
  window_top_ = h_max;
  largest_footprint_ = 0;
  for (int h = 0; h < footprints_.headingCount(); ++h) largest_footprint_ = std::max(largest_footprint_, footprints_.cells(h).size());
  inscribed_.clear();
  const double radius = 0.5 * std::min(footprints_.sole().length, footprints_.sole().width);
  const int r = static_cast<int>(std::floor(radius / map_->resolution()));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (std::hypot(dx, dy) * map_->resolution() <= radius + 1e-9) {
        inscribed_.push_back({static_cast<std::int16_t>(dx), static_cast<std::int16_t>(dy), 0.0f, 0.0f});
      }
    }
  }
  flat_.assign(cells, 0);
  for (std::size_t i = 0; i < cells; ++i) {
    if (all_plain[i] && h_max[i] == h_min[i]) flat_[i] |= kFlatGeometry;
    if (l_min[i] == l_max[i] && l_min[i] != kNoLabel && c_min[i] >= parameters_.min_label_confidence) {
      flat_[i] |= kUniformLabel;
    }
  }
  // Off-map window cells: a window touching the border is not flat (all_plain used 0 outside).
}

void SoleEvaluator::setCosts(const SafetyCostTable& costs) {
  cost_by_label_.assign(map_ == nullptr ? 1 : map_->labelCount(), kNaN);
  if (map_ == nullptr) return;
  for (std::size_t id = 1; id < cost_by_label_.size(); ++id) {
    const auto cost = costs.find(map_->labelName(static_cast<LabelId>(id)));
    if (cost) cost_by_label_[id] = static_cast<float>(*cost);
  }
}

float SoleEvaluator::labelCost(LabelId label, float confidence) const {
  if (label == kNoLabel || label >= cost_by_label_.size() || confidence < parameters_.min_label_confidence) {
    return kNaN;
  }
  return cost_by_label_[label];
}

float SoleEvaluator::cellCost(std::size_t index) const {
  if (map_ == nullptr || index >= map_->cellCount() || std::isnan(map_->height()[index])) return kNaN;
  const float cost = labelCost(map_->label()[index], map_->confidence()[index]);
  return std::isnan(cost) ? static_cast<float>(parameters_.unknown_cost) : cost;
}

bool SoleEvaluator::cellKnown(std::size_t index) const {
  if (map_ == nullptr || index >= map_->cellCount()) return false;
  return !std::isnan(labelCost(map_->label()[index], map_->confidence()[index]));
}

bool SoleEvaluator::tooFewObserved(int ix, int iy, int heading, double min_supported_fraction) const {
  if (map_ == nullptr || !map_->contains(ix, iy) || heading < 0 || heading >= footprints_.headingCount()) return true;
  const auto& cells = footprints_.cells(heading);
  // More gaps than this leave a supported fraction below the minimum (a margin for float rounding).
  const double allowed = (1.0 - min_supported_fraction) * static_cast<double>(cells.size()) + 1e-6;
  const auto& height = map_->height();
  const std::size_t center = map_->index(ix, iy);
  const int nx = map_->sizeX();
  const int k = footprints_.radiusCells();
  const bool interior = ix - k >= 0 && iy - k >= 0 && ix + k < nx && iy + k < map_->sizeY();
  double gaps = 0.0;
  for (const FootprintCell& cell : cells) {
    const bool observed =
        (interior || map_->contains(ix + cell.dx, iy + cell.dy)) &&
        !std::isnan(height[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(center) + cell.dy * nx + cell.dx)]);
    if (!observed && ++gaps > allowed) return true;
  }
  return false;
}

float SoleEvaluator::costLowerBound(std::size_t index, double min_supported_fraction) const {
  if (map_ == nullptr || index >= map_->cellCount()) return 0.0f;
  if ((flat_[index] & kFlatGeometry) && (flat_[index] & kUniformLabel)) {
    const float cost = labelCost(map_->label()[index], map_->confidence()[index]);
    return std::isnan(cost) ? 0.0f : cost;
  }
  const int nx = map_->sizeX();
  const int ix = static_cast<int>(index % static_cast<std::size_t>(nx));
  const int iy = static_cast<int>(index / static_cast<std::size_t>(nx));
  const int r = footprints_.radiusCells();
  const bool interior = ix - r >= 0 && iy - r >= 0 && ix + r < nx && iy + r < map_->sizeY();
  const float top = interior ? window_top_[index] : std::numeric_limits<float>::infinity();
  const float floor = top - static_cast<float>(parameters_.support_tolerance);
  const auto& height = map_->height();
  const auto unsupported = static_cast<std::size_t>(
      std::floor((1.0 - min_supported_fraction) * static_cast<double>(largest_footprint_) + 1e-9));
  float bound = 0.0f;
  std::size_t unobserved = 0;
  scratch_costs_.clear();
  for (const FootprintCell& cell : inscribed_) {
    // Cells off the map (near the border) are unobserved.
    if (!map_->contains(ix + cell.dx, iy + cell.dy)) {
      ++unobserved;
      scratch_costs_.push_back(0.0f);
      continue;
    }
    const std::size_t j = map_->index(ix + cell.dx, iy + cell.dy);
    if (std::isnan(height[j])) {
      ++unobserved;
      scratch_costs_.push_back(0.0f);
      continue;
    }
    const float cost = labelCost(map_->label()[j], map_->confidence()[j]);
    scratch_costs_.push_back(std::isnan(cost) ? 0.0f : cost);
    if (height[j] >= floor && !std::isnan(cost)) bound = std::max(bound, cost);
  }
  // Unobserved cells never support: too many of them and no sole centred here is usable.
  if (unobserved > unsupported) return std::numeric_limits<float>::infinity();
  if (unsupported < scratch_costs_.size()) {
    const std::size_t k = scratch_costs_.size() - unsupported;  // at least k of these cells support
    std::nth_element(scratch_costs_.begin(), scratch_costs_.begin() + static_cast<std::ptrdiff_t>(k - 1),
                     scratch_costs_.end());
    bound = std::max(bound, scratch_costs_[k - 1]);
  }
  return bound;
}

SoleGeometry SoleEvaluator::geometry(int ix, int iy, int heading) {
  SoleGeometry result;
  supporting_.clear();
  last_fast_ = false;
  if (map_ == nullptr || !map_->contains(ix, iy) || heading < 0 || heading >= footprints_.headingCount()) {
    return result;
  }
  const std::size_t center = map_->index(ix, iy);
  last_center_ = center;
  const auto& cells = footprints_.cells(heading);
  const auto& height = map_->height();
  const int nx = map_->sizeX();
  const int k = footprints_.radiusCells();
  const bool interior = ix - k >= 0 && iy - k >= 0 && ix + k < nx && iy + k < map_->sizeY();

  if (parameters_.use_flat_index && (flat_[center] & kFlatGeometry)) {
    // The whole window is one exactly flat, smooth, fixed surface.
    result.observed = true;
    result.height = height[center];
    result.normal_x = result.normal_y = 0.0f;
    result.tilt = 0.0f;
    result.supported_fraction = 1.0f;
    result.roughness = 0.0f;
    last_fast_ = true;
    if (!(flat_[center] & kUniformLabel)) {
      for (const FootprintCell& cell : cells) {
        supporting_.push_back(static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(center) + cell.dy * nx + cell.dx));
      }
    }
    return result;
  }

  heights_.resize(cells.size());
  PlaneSums all;
  float top = -std::numeric_limits<float>::infinity();
  for (std::size_t j = 0; j < cells.size(); ++j) {
    const FootprintCell& cell = cells[j];
    float h = kNaN;
    if (interior || map_->contains(ix + cell.dx, iy + cell.dy)) {
      h = height[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(center) + cell.dy * nx + cell.dx)];
    }
    heights_[j] = h;
    if (!std::isnan(h)) {
      all.add(cell.ox, cell.oy, h);
      top = std::max(top, h);
    }
  }
  if (all.n == 0.0) return result;
  result.observed = true;

  const float tolerance = static_cast<float>(parameters_.support_tolerance);
  double a, b, c;
  all.solve(&a, &b, &c);
  bool on_plane = true;
  for (std::size_t j = 0; j < cells.size() && on_plane; ++j) {
    if (std::isnan(heights_[j])) continue;
    on_plane = std::abs(heights_[j] - (a + b * cells[j].ox + c * cells[j].oy)) <= tolerance;
  }
  if (!on_plane) {
    // Rest on the highest surface: the top band.
    PlaneSums band;
    for (std::size_t j = 0; j < cells.size(); ++j) {
      if (heights_[j] >= top - tolerance) band.add(cells[j].ox, cells[j].oy, heights_[j]);
    }
    band.solve(&a, &b, &c);
  }
  float roughness = 0.0f;
  bool free_object = false;
  for (std::size_t j = 0; j < cells.size(); ++j) {
    const float h = heights_[j];
    if (std::isnan(h) || (!on_plane && h < top - tolerance)) continue;
    const auto index = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(center) + cells[j].dy * nx + cells[j].dx);
    supporting_.push_back(index);
    const float residual = std::abs(h - static_cast<float>(a + b * cells[j].ox + c * cells[j].oy));
    roughness = std::max({roughness, residual, map_->roughness()[index]});
    free_object = free_object || (map_->flags()[index] & kFlagFreeObject);
  }
  const double norm = std::sqrt(1.0 + b * b + c * c);
  result.height = static_cast<float>(a);
  result.normal_x = static_cast<float>(-b / norm);
  result.normal_y = static_cast<float>(-c / norm);
  result.tilt = static_cast<float>(std::atan(std::hypot(b, c)));
  result.supported_fraction = static_cast<float>(supporting_.size()) / static_cast<float>(cells.size());
  result.roughness = roughness;
  result.on_free_object = free_object;
  return result;
}

SoleSafety SoleEvaluator::safety() const {
  SoleSafety result;
  const float unknown_cost = static_cast<float>(parameters_.unknown_cost);
  if (map_ == nullptr) return result;
  if (last_fast_ && supporting_.empty()) {
    // One confident label over the whole window.
    const LabelId label = map_->label()[last_center_];
    const float cost = labelCost(label, map_->confidence()[last_center_]);
    result.label = label;
    result.known = !std::isnan(cost);
    result.safety_cost = result.known ? cost : unknown_cost;
    result.unknown_fraction = result.known ? 0.0f : 1.0f;
    return result;
  }
  if (supporting_.empty()) {
    result.safety_cost = unknown_cost;
    result.unknown_fraction = 1.0f;
    return result;
  }
  float worst = -1.0f;
  LabelId worst_label = kNoLabel;
  std::size_t unknown = 0;
  // The commonest unknown label: a few distinct labels at most under one sole.
  constexpr int kSlots = 8;
  LabelId slot_label[kSlots];
  std::uint32_t slot_count[kSlots];
  int slots = 0;
  const auto& labels = map_->label();
  const auto& confidence = map_->confidence();
  for (const std::uint32_t index : supporting_) {
    const LabelId label = labels[index];
    const float cost = labelCost(label, confidence[index]);
    if (std::isnan(cost)) {
      ++unknown;
      int s = 0;
      while (s < slots && slot_label[s] != label) ++s;
      if (s == slots && slots < kSlots) {
        slot_label[s] = label;
        slot_count[s] = 0;
        ++slots;
      }
      if (s < slots) ++slot_count[s];
    } else if (cost > worst) {
      worst = cost;
      worst_label = label;
    }
  }
  result.unknown_fraction = static_cast<float>(unknown) / static_cast<float>(supporting_.size());
  if (unknown > 0 && (worst < 0.0f || result.unknown_fraction >= static_cast<float>(parameters_.unknown_fraction))) {
    int best = 0;
    for (int s = 1; s < slots; ++s) {
      if (slot_count[s] > slot_count[best]) best = s;
    }
    result.known = false;
    result.label = slots > 0 ? slot_label[best] : kNoLabel;
    result.safety_cost = std::max(unknown_cost, worst);
  } else {
    result.known = true;
    result.label = worst_label;
    result.safety_cost = worst;
  }
  return result;
}

}  // namespace safe_locomotion::terrain
