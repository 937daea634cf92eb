// Post-multiplying a rotation by a turn about a coordinate axis, cheaply and with Eigen's rounding.
#pragma once

#include <Eigen/Geometry>

#include <cmath>

namespace safe_locomotion::control {

/// Which unit axis `axis` is exactly (0, 1, 2 for x, y, z), else -1.
inline int unitAxisIndex(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k)
    if (axis == Eigen::Vector3d::Unit(k)) return k;
  return -1;
}

/// The turn below from the angle's sine `s` and cosine `c` (std::sin, std::cos of it), when they
/// are known already.
template <typename Linear>
void rotateAboutUnitAxis(Linear&& linear, int k, double s, double c) {
  const int i = (k + 1) % 3;
  const int j = (k + 2) % 3;
  const Eigen::Vector3d li = linear.col(i);
  const Eigen::Vector3d lj = linear.col(j);
  linear.col(i) = li * c + lj * s;
  linear.col(j) = lj * c - li * s;
  linear.col(k) *= (1.0 - c) + c;
}

/// linear = linear * AngleAxisd(angle, Unit(k)).toRotationMatrix(), the same numbers bit for bit:
/// Eigen's coefficients (the axis's own diagonal entry is (1 - c) + c, as Eigen rounds it) without
/// the products with its exact zeros, so every column is a sum of at most two products, which rounds
/// the same in any order. (Only the sign of an exactly zero entry may differ.) 15 multiplications
/// instead of 27, and no matrix built: the leg chains turn about such axes several times a tick.
template <typename Linear>
void rotateAboutUnitAxis(Linear&& linear, int k, double angle) {
  rotateAboutUnitAxis(linear, k, std::sin(angle), std::cos(angle));
}

}  // namespace safe_locomotion::control
