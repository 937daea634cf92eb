#include "depth_dropout.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::sim::detail {

void findMissingDepth(const CameraConfig& config, const DepthHits& hits, std::vector<std::uint8_t>& missing) {
  const int w = hits.width;
  const int h = hits.height;
  const std::vector<double>& t = *hits.t;
  missing.assign(static_cast<std::size_t>(w) * h, 0);
  const double b = config.depth_baseline;
  const double jump = config.depth_edge_jump;
  // Compared squared (the normals are unit vectors): no square root per pixel.
  const float min_cos2 = static_cast<float>(std::pow(std::cos(config.depth_max_incidence), 2));
  const Eigen::Matrix3f r = hits.world_from_optical.cast<float>();
  const std::vector<Eigen::Vector3f>& normal = *hits.normal;
  for (int v = 0; v < h; ++v) {
    const std::size_t row0 = static_cast<std::size_t>(v) * w;
    const double* tr = &t[row0];
    std::uint8_t* m = &missing[row0];
    // Outlines: the correlation window straddles two depths (or depth and nothing) and fails.
    // Branch-free: a miss is infinite, so two misses compare NaN (no jump), a miss and a hit differ.
    if (jump > 0.0) {
      for (int u = 0; u + 1 < w; ++u) {
        const double a = tr[u], c = tr[u + 1];
        const std::uint8_t j = ((a < 1e300) != (c < 1e300)) | (std::abs(a - c) > jump * std::min(a, c));
        m[u] |= j;
        m[u + 1] |= j;
      }
      if (v + 1 < h) {
        const double* tn = tr + w;
        std::uint8_t* mn = m + w;
        for (int u = 0; u < w; ++u) {
          const double a = tr[u], c = tn[u];
          const std::uint8_t j = ((a < 1e300) != (c < 1e300)) | (std::abs(a - c) > jump * std::min(a, c));
          m[u] |= j;
          mn[u] |= j;
        }
      }
    }
    // Grazing incidence: the pattern's dots smear along the surface beyond recognition.
    if (config.depth_max_incidence > 0.0) {
      const Eigen::Vector3f ray_row = r.col(1) * static_cast<float>((*hits.ray_y)[v]) + r.col(2);
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3f d = ray_row + r.col(0) * static_cast<float>((*hits.ray_x)[u]);
        const float dn = normal[row0 + u].dot(d);
        m[u] |= static_cast<std::uint8_t>((tr[u] < 1e300) & (dn * dn < min_cos2 * d.squaredNorm()));
      }
    }
    // Projector shadow. A point at normalized column x and depth z is lit from the projector's
    // column x - b / z; along a row (an epipolar line) the projector sees the points in that order,
    // so a point whose projector column lies beyond one already met, scanning from the projector's
    // side, is hidden from it behind a nearer surface.
    if (b != 0.0) {
      double extreme = b > 0.0 ? INFINITY : -INFINITY;
      for (int k = 0; k < w; ++k) {
        const int u = b > 0.0 ? w - 1 - k : k;
        if (!(tr[u] < 1e300)) continue;
        const double xp = (*hits.ray_x)[u] - b / tr[u];
        if (b > 0.0 ? xp > extreme : xp < extreme) {
          m[u] = 1;
        } else {
          extreme = xp;
        }
      }
    }
  }
}

}  // namespace safe_locomotion::sim::detail
