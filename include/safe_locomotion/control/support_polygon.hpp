// Planar convex polygons for the support region. ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace safe_locomotion::control {

/// Convex hull (Andrew's monotone chain), counter-clockwise, no repeated or collinear points [m].
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Signed distance from `point` to the boundary of the convex counter-clockwise polygon `hull`:
/// > 0 inside, < 0 outside [m]. For fewer than 3 vertices, minus the distance to the point / segment.
double signedDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& point);

/// The four corners of a sole rectangle `size` (x length, y width) centred on `sole`, projected onto
/// the horizontal plane [m].
std::array<Eigen::Vector2d, 4> soleCorners(const Eigen::Isometry3d& sole, const Eigen::Vector2d& size);

}  // namespace safe_locomotion::control
