#include "safe_locomotion/mapping/direction_range_image.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::mapping {
namespace {
constexpr float kEmpty = std::numeric_limits<float>::infinity();
}  // namespace

DirectionRangeImage::DirectionRangeImage(double bin_size) {
  if (!(bin_size >= 0.001 && bin_size <= 0.1)) {
    throw std::invalid_argument("direction range image: bin size must be in [0.001, 0.1]");
  }
  side_ = static_cast<int>(std::ceil(2.0 / bin_size));
  half_ = 0.5f * static_cast<float>(side_);
  nearest_.assign(static_cast<std::size_t>(6) * side_ * side_, kEmpty);
}

void DirectionRangeImage::clear() {
  for (const std::uint32_t i : touched_) nearest_[i] = kEmpty;
  touched_.clear();
}

int DirectionRangeImage::bin(const Eigen::Vector3f& d) const {
  const float ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
  int face;
  float major, u, v;
  if (ax >= ay && ax >= az) {
    face = d.x() >= 0 ? 0 : 1, major = ax, u = d.y(), v = d.z();
  } else if (ay >= az) {
    face = d.y() >= 0 ? 2 : 3, major = ay, u = d.x(), v = d.z();
  } else {
    face = d.z() >= 0 ? 4 : 5, major = az, u = d.x(), v = d.y();
  }
  if (!(major > 0.0f)) return -1;  // zero or NaN
  const int iu = std::min(side_ - 1, static_cast<int>((u / major + 1.0f) * half_));
  const int iv = std::min(side_ - 1, static_cast<int>((v / major + 1.0f) * half_));
  return (face * side_ + iv) * side_ + iu;
}

void DirectionRangeImage::add(const Eigen::Vector3f& direction, float range) {
  const int i = bin(direction);
  if (i < 0) return;
  float& n = nearest_[static_cast<std::size_t>(i)];
  if (n == kEmpty) touched_.push_back(static_cast<std::uint32_t>(i));
  n = std::min(n, range);
}

float DirectionRangeImage::nearest(const Eigen::Vector3f& direction) const {
  const int i = bin(direction);
  return i < 0 ? kEmpty : nearest_[static_cast<std::size_t>(i)];
}

}  // namespace safe_locomotion::mapping
