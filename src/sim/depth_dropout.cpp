#include "depth_dropout.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::sim::detail {

void findMissingDepth(const CameraConfig& config, const DepthHits& hits, std::vector<std::uint8_t>& missing) {
  const int w = hits.width;
  const int h = hits.height;
  const std::vector<double>& t = *hits.t;
  missing.assign(static_cast<std::size_t>(w) * h, 0);
  const auto hit = [&](std::size_t i) { return t[i] < 1e300; };  // no hit: infinite
  const bool grazing = config.depth_max_incidence > 0.0;
  const bool shadow = config.depth_baseline != 0.0;
  const bool edges = config.depth_edge_jump > 0.0;
  if (!grazing && !shadow && !edges) return;
  // Compared squared (the normals are unit vectors): no square root per pixel.
  const float min_cos2 = static_cast<float>(std::pow(std::cos(config.depth_max_incidence), 2));
  const Eigen::Matrix3f r = hits.world_from_optical.cast<float>();
  const double b = config.depth_baseline;
  const double jump = config.depth_edge_jump;
  // One pass per row, from the projector's side (+x first for b > 0), so that the shadow's scan,
  // the incidence and the outlines (right and lower neighbours) read each pixel once.
  for (int v = 0; v < h; ++v) {
    const Eigen::Vector3f row = r.col(1) * static_cast<float>((*hits.ray_y)[v]) + r.col(2);
    double extreme = b >= 0.0 ? INFINITY : -INFINITY;
    for (int k = 0; k < w; ++k) {
      const int u = b >= 0.0 ? w - 1 - k : k;
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const bool here = hit(i);
      // Outlines: the correlation window straddles two depths (or depth and nothing) and fails.
      if (edges) {
        if (u + 1 < w) {
          const bool there = hit(i + 1);
          if (here != there || (here && std::abs(t[i] - t[i + 1]) > jump * std::min(t[i], t[i + 1])))
            missing[i] = missing[i + 1] = 1;
        }
        if (v + 1 < h) {
          const std::size_t j = i + static_cast<std::size_t>(w);
          const bool there = hit(j);
          if (here != there || (here && std::abs(t[i] - t[j]) > jump * std::min(t[i], t[j]))) missing[i] = missing[j] = 1;
        }
      }
      if (!here) continue;
      // Grazing incidence: the pattern's dots smear along the surface beyond recognition.
      if (grazing) {
        const Eigen::Vector3f d = row + r.col(0) * static_cast<float>((*hits.ray_x)[u]);
        const float dn = (*hits.primitive)[i] < 0 ? d.z() : (*hits.normal)[i].dot(d);
        if (dn * dn < min_cos2 * d.squaredNorm()) missing[i] = 1;
      }
      // Projector shadow. A point at normalized column x and depth z is lit from the projector's
      // column x - b / z; along a row (an epipolar line) the projector sees the points in that
      // order, so a point whose projector column lies beyond one already met, scanning from the
      // projector's side, is hidden from it behind a nearer surface.
      if (shadow) {
        const double xp = (*hits.ray_x)[u] - b / t[i];
        if (b > 0.0 ? xp > extreme : xp < extreme) {
          missing[i] = 1;
        } else {
          extreme = xp;
        }
      }
    }
  }
}

}  // namespace safe_locomotion::sim::detail
