#include "depth_dropout.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::sim::detail {

void findMissingDepth(const CameraConfig& config, const DepthHits& hits, std::vector<std::uint8_t>& missing) {
  const int w = hits.width;
  const int h = hits.height;
  const std::vector<double>& t = *hits.t;
  missing.assign(static_cast<std::size_t>(w) * h, 0);
  const auto hit = [&](std::size_t i) { return std::isfinite(t[i]); };

  // Grazing incidence: the pattern's dots smear along the surface beyond recognition.
  if (config.depth_max_incidence > 0.0) {
    const double min_cos = std::cos(config.depth_max_incidence);
    const Eigen::Matrix3d& r = hits.world_from_optical;
    for (int v = 0; v < h; ++v) {
      const Eigen::Vector3d row = r.col(1) * (*hits.ray_y)[v] + r.col(2);
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (!hit(i)) continue;
        const Eigen::Vector3d d = row + r.col(0) * (*hits.ray_x)[u];
        const Eigen::Vector3d n =
            (*hits.primitive)[i] < 0 ? Eigen::Vector3d(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d((*hits.normal)[i].cast<double>());
        if (std::abs(n.dot(d)) < min_cos * d.norm() * n.norm()) missing[i] = 1;
      }
    }
  }

  // Projector shadow. A point at normalized column x and depth z is lit from the projector's column
  // x - b / z; along a row (an epipolar line) the projector sees the points in that order, so a
  // point whose projector column lies beyond one already met scanning from the projector's side is
  // hidden from it behind a nearer surface.
  if (config.depth_baseline != 0.0) {
    const double b = config.depth_baseline;
    for (int v = 0; v < h; ++v) {
      double extreme = b > 0.0 ? INFINITY : -INFINITY;
      for (int k = 0; k < w; ++k) {
        const int u = b > 0.0 ? w - 1 - k : k;  // from the projector's side
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (!hit(i)) continue;
        const double xp = (*hits.ray_x)[u] - b / t[i];
        if (b > 0.0 ? xp > extreme : xp < extreme) {
          missing[i] = 1;
        } else {
          extreme = xp;
        }
      }
    }
  }

  // Outlines: the correlation window straddles two depths (or depth and nothing) and fails.
  if (config.depth_edge_jump > 0.0) {
    const auto jump = [&](std::size_t a, std::size_t b) {
      if (hit(a) != hit(b)) return true;
      if (!hit(a)) return false;
      return std::abs(t[a] - t[b]) > config.depth_edge_jump * std::min(t[a], t[b]);
    };
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (u + 1 < w && jump(i, i + 1)) missing[i] = missing[i + 1] = 1;
        if (v + 1 < h && jump(i, i + w)) missing[i] = missing[i + w] = 1;
      }
    }
  }
}

}  // namespace safe_locomotion::sim::detail
