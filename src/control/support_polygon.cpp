#include "safe_locomotion/control/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safe_locomotion::control {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower_size = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) {  // upper hull
    while (k >= lower_size && cross(hull[k - 2], hull[k - 1], *it) <= 0.0) --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1);
  return hull;
}

double signedDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& point) {
  if (hull.empty()) return -std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return -(point - hull[0]).norm();
  if (hull.size() == 2) return -distanceToSegment(point, hull[0], hull[1]);
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, point) < 0.0) inside = false;
    nearest = std::min(nearest, distanceToSegment(point, a, b));
  }
  return inside ? nearest : -nearest;
}

std::array<Eigen::Vector2d, 4> soleCorners(const Eigen::Isometry3d& sole, const Eigen::Vector2d& size) {
  std::array<Eigen::Vector2d, 4> corners;
  const double hx = 0.5 * size.x();
  const double hy = 0.5 * size.y();
  const std::array<Eigen::Vector2d, 4> local{Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy),
                                             Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy)};
  for (std::size_t i = 0; i < 4; ++i)
    corners[i] = (sole * Eigen::Vector3d(local[i].x(), local[i].y(), 0.0)).head<2>();
  return corners;
}

}  // namespace safe_locomotion::control
