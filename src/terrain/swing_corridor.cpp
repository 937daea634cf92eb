#include "safe_locomotion/terrain/swing_corridor.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::terrain {
namespace {
constexpr float kNone = -std::numeric_limits<float>::infinity();

/// dst[i] = max of src over +-k cells along one axis (cells off the map add nothing).
void slidingMax(const std::vector<float>& src, std::vector<float>* dst, int nx, int ny, int k, bool along_x) {
  dst->assign(src.size(), kNone);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const int along = along_x ? ix : iy;
      const int extent = along_x ? nx : ny;
      float top = kNone;
      for (int j = std::max(0, along - k); j <= std::min(extent - 1, along + k); ++j) {
        top = std::max(top, src[along_x ? static_cast<std::size_t>(iy) * nx + j : static_cast<std::size_t>(j) * nx + ix]);
      }
      (*dst)[static_cast<std::size_t>(iy) * nx + ix] = top;
    }
  }
}
}  // namespace

void SwingCorridor::setMap(const TerrainMap* map) {
  if (map == map_ && map != nullptr && map->version() == version_) return;
  map_ = map;
  filter_built_ = false;
  top_.clear();
  block_top_.clear();
  map_top_ = kNone;
  if (map == nullptr || map->cellCount() == 0) return;
  version_ = map->version();
  radius_ = static_cast<int>(std::ceil(0.5 * sole_.width / map->resolution() - 1e-9));
  for (const float h : map->height()) {
    if (!std::isnan(h)) map_top_ = std::max(map_top_, h);
  }
}

void SwingCorridor::buildFilter() const {
  if (filter_built_ || map_ == nullptr || map_->cellCount() == 0) return;
  std::vector<float> heights(map_->height());
  for (float& h : heights) {
    if (std::isnan(h)) h = kNone;
  }
  std::vector<float> along_x;
  slidingMax(heights, &along_x, map_->sizeX(), map_->sizeY(), radius_, true);
  slidingMax(along_x, &top_, map_->sizeX(), map_->sizeY(), radius_, false);
  blocks_x_ = (map_->sizeX() + kBlock - 1) / kBlock;
  blocks_y_ = (map_->sizeY() + kBlock - 1) / kBlock;
  block_top_.assign(static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y_), kNone);
  for (int iy = 0; iy < map_->sizeY(); ++iy) {
    for (int ix = 0; ix < map_->sizeX(); ++ix) {
      float& block = block_top_[static_cast<std::size_t>(iy / kBlock) * blocks_x_ + ix / kBlock];
      block = std::max(block, top_[map_->index(ix, iy)]);
    }
  }
  filter_built_ = true;
}

float SwingCorridor::squareTop(int ix, int iy) const {
  if (filter_built_) return top_[map_->index(ix, iy)];
  const std::vector<float>& heights = map_->height();
  float top = kNone;
  for (int y = std::max(0, iy - radius_); y <= std::min(map_->sizeY() - 1, iy + radius_); ++y) {
    for (int x = std::max(0, ix - radius_); x <= std::min(map_->sizeX() - 1, ix + radius_); ++x) {
      const float h = heights[map_->index(x, y)];
      if (!std::isnan(h)) top = std::max(top, h);
    }
  }
  return top;
}

float SwingCorridor::roughTop(double x0, double y0, double x1, double y1) const {
  if (map_ == nullptr || map_->cellCount() == 0) return kNone;
  buildFilter();
  // The axis points lie within half the sole length of the path; top_ covers the width.
  const double reach = 0.5 * sole_.length;
  const Eigen::Vector2d& origin = map_->geometry().origin;
  const double block = kBlock * map_->resolution();
  const auto index = [&](double v, double o, int count) {
    return std::clamp(static_cast<int>(std::floor((v - o) / block)), 0, count - 1);
  };
  const int bx0 = index(std::min(x0, x1) - reach, origin.x(), blocks_x_), bx1 = index(std::max(x0, x1) + reach, origin.x(), blocks_x_);
  const int by0 = index(std::min(y0, y1) - reach, origin.y(), blocks_y_), by1 = index(std::max(y0, y1) + reach, origin.y(), blocks_y_);
  float top = kNone;
  for (int by = by0; by <= by1; ++by) {
    for (int bx = bx0; bx <= bx1; ++bx) top = std::max(top, block_top_[static_cast<std::size_t>(by) * blocks_x_ + bx]);
  }
  return top;
}

float SwingCorridor::highest(double x0, double y0, double yaw0, double x1, double y1, double yaw1) const {
  if (map_ == nullptr || map_->cellCount() == 0) return kNone;
  const double resolution = map_->resolution();
  const double reach = std::max(0.0, 0.5 * (sole_.length - sole_.width));  // axis points from the centre [m]
  const int path_samples = static_cast<int>(std::ceil(std::hypot(x1 - x0, y1 - y0) / resolution)) + 1;
  const int axis_samples = static_cast<int>(std::ceil(2.0 * reach / resolution)) + 1;
  const double turn = std::remainder(yaw1 - yaw0, 2.0 * M_PI);
  // Heading steps of at most ~a cell at the axis' ends (resolution / reach [rad]).
  const int samples = std::max(path_samples, reach > 0.0 ? static_cast<int>(std::ceil(std::abs(turn) * reach / resolution)) + 1 : 1);
  float top = kNone;
  for (int i = 0; i <= samples; ++i) {
    const double t = samples == 0 ? 0.0 : static_cast<double>(i) / samples;
    const double cx = x0 + t * (x1 - x0), cy = y0 + t * (y1 - y0), yaw = yaw0 + t * turn;
    const double ux = std::cos(yaw), uy = std::sin(yaw);
    for (int j = 0; j < axis_samples; ++j) {
      const double u = axis_samples == 1 ? 0.0 : -reach + 2.0 * reach * j / (axis_samples - 1);
      int ix, iy;
      if (map_->cellAt(cx + u * ux, cy + u * uy, &ix, &iy)) top = std::max(top, squareTop(ix, iy));
    }
  }
  return top;
}

}  // namespace safe_locomotion::terrain
