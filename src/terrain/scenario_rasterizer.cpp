#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::terrain {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Interval [t0, t1] of a line o + t d inside the slab |component| <= half; false when empty.
bool clipSlab(double o, double d, double half, double* t0, double* t1) {
  if (std::abs(d) < 1e-12) return std::abs(o) <= half;
  double a = (-half - o) / d;
  double b = (half - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

/// Bounding radius of an object around its centre [m].
double boundingRadius(const scenario::Object& object) {
  switch (object.shape) {
    case scenario::Shape::kBox:
      return 0.5 * object.size.norm();
    case scenario::Shape::kCylinder:
      return std::hypot(object.size.x(), 0.5 * object.size.z());
    case scenario::Shape::kSphere:
      return object.size.x();
  }
  return 0.0;
}

}  // namespace

std::optional<double> objectTopHeight(const scenario::Object& object, double x, double y) {
  // The vertical line (x, y, t) in the object's frame: o + t d.
  const Eigen::Matrix3d rotation_t = object.pose.linear().transpose();
  const Eigen::Vector3d o = rotation_t * (Eigen::Vector3d(x, y, 0.0) - object.pose.translation());
  const Eigen::Vector3d d = rotation_t * Eigen::Vector3d::UnitZ();
  double t0 = -kInf;
  double t1 = kInf;
  switch (object.shape) {
    case scenario::Shape::kBox: {
      const Eigen::Vector3d half = 0.5 * object.size;
      for (int axis = 0; axis < 3; ++axis) {
        if (!clipSlab(o[axis], d[axis], half[axis], &t0, &t1)) return std::nullopt;
      }
      return t1;
    }
    case scenario::Shape::kCylinder: {
      const double radius = object.size.x();
      if (!clipSlab(o.z(), d.z(), 0.5 * object.size.z(), &t0, &t1)) return std::nullopt;
      const double a = d.x() * d.x() + d.y() * d.y();
      const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
      const double c = o.x() * o.x() + o.y() * o.y() - radius * radius;
      if (a < 1e-12) {
        if (c > 0.0) return std::nullopt;
      } else {
        const double discriminant = b * b - 4.0 * a * c;
        if (discriminant < 0.0) return std::nullopt;
        const double root = std::sqrt(discriminant);
        t0 = std::max(t0, (-b - root) / (2.0 * a));
        t1 = std::min(t1, (-b + root) / (2.0 * a));
        if (t0 > t1) return std::nullopt;
      }
      return t1;
    }
    case scenario::Shape::kSphere: {
      const double radius = object.size.x();
      const Eigen::Vector2d offset(x - object.pose.translation().x(), y - object.pose.translation().y());
      const double squared = radius * radius - offset.squaredNorm();
      if (squared < 0.0) return std::nullopt;
      return object.pose.translation().z() + std::sqrt(squared);
    }
  }
  return std::nullopt;
}

TerrainMap rasterizeScenario(const scenario::Scenario& scenario, const RasterOptions& options) {
  if (!std::isfinite(options.margin) || options.margin < 0.0) {
    throw std::invalid_argument("raster margin must be finite and >= 0 [m]");
  }
  const scenario::Floor& floor = scenario.floor;
  GridGeometry geometry;
  geometry.resolution = options.resolution;
  const Eigen::Vector2d extent = floor.size + Eigen::Vector2d::Constant(2.0 * options.margin);
  if (!std::isfinite(extent.x()) || !std::isfinite(extent.y()) || !(options.resolution > 0.0)) {
    throw std::invalid_argument("scenario floor size and raster resolution must be finite and > 0");
  }
  geometry.size_x = static_cast<int>(std::ceil(extent.x() / options.resolution - 1e-9));
  geometry.size_y = static_cast<int>(std::ceil(extent.y() / options.resolution - 1e-9));
  geometry.origin = floor.center - 0.5 * extent;
  TerrainMap map(geometry);  // validates

  const LabelId floor_label = map.labelId(floor.material);
  const Eigen::Vector2d floor_min = floor.center - 0.5 * floor.size;
  const Eigen::Vector2d floor_max = floor.center + 0.5 * floor.size;
  for (int iy = 0; iy < map.sizeY(); ++iy) {
    for (int ix = 0; ix < map.sizeX(); ++ix) {
      const Eigen::Vector2d c = map.cellCenter(ix, iy);
      if ((c.array() < floor_min.array()).any() || (c.array() > floor_max.array()).any()) continue;
      const std::size_t i = map.index(ix, iy);
      map.height()[i] = static_cast<float>(floor.height);
      map.label()[i] = floor_label;
      map.confidence()[i] = 1.0f;
      map.observations()[i] = 1;
    }
  }

  for (const scenario::Object& object : scenario.objects) {
    const LabelId label = map.labelId(object.material);
    const double radius = boundingRadius(object);
    const Eigen::Vector2d centre = object.pose.translation().head<2>();
    int x0, y0, x1, y1;
    const Eigen::Vector2d lo = (centre.array() - radius).max(map.geometry().origin.array());
    const Eigen::Vector2d hi = centre.array() + radius;
    x0 = std::max(0, static_cast<int>(std::floor((lo.x() - geometry.origin.x()) / geometry.resolution)));
    y0 = std::max(0, static_cast<int>(std::floor((lo.y() - geometry.origin.y()) / geometry.resolution)));
    x1 = std::min(map.sizeX() - 1, static_cast<int>(std::floor((hi.x() - geometry.origin.x()) / geometry.resolution)));
    y1 = std::min(map.sizeY() - 1, static_cast<int>(std::floor((hi.y() - geometry.origin.y()) / geometry.resolution)));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const Eigen::Vector2d c = map.cellCenter(ix, iy);
        const std::optional<double> top = objectTopHeight(object, c.x(), c.y());
        if (!top) continue;
        const std::size_t i = map.index(ix, iy);
        if (!std::isnan(map.height()[i]) && *top <= map.height()[i]) continue;
        map.height()[i] = static_cast<float>(*top);
        map.label()[i] = label;
        map.confidence()[i] = 1.0f;
        map.observations()[i] = 1;
        map.flags()[i] = object.fixed ? kFlagNone : kFlagFreeObject;
      }
    }
  }
  map.touch();
  return map;
}

}  // namespace safe_locomotion::terrain
