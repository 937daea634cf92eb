// The nearest return per viewing direction of one scan, seen from its sensor origin: a cube map of
// square bins (each of the six faces a gnomonic projection, so every direction has a bin and no
// pole or seam needs care). The semantic map's free-space test reads it like a z-buffer: a voxel
// whose centre lies well in front of every return of its direction bin is on a ray, hence free.
// ROS-free.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace safe_locomotion::mapping {

class DirectionRangeImage {
 public:
  /// `bin_size`: edge of a bin on a cube face in tangent units (~ its angle [rad] at the face
  /// centre, half that at a face corner), in [0.001, 0.1]. Throws std::invalid_argument otherwise.
  explicit DirectionRangeImage(double bin_size);

  /// Forgets every return (cost: the bins touched since the last clear).
  void clear();

  /// Records a return in `direction` (any non-zero length) at `range` [m].
  void add(const Eigen::Vector3f& direction, float range);

  /// Nearest range recorded in the bin of `direction` [m]; +infinity when it holds no return.
  float nearest(const Eigen::Vector3f& direction) const;

  int binsPerFaceSide() const { return side_; }

 private:
  /// Bin index of a direction; -1 for the zero vector.
  int bin(const Eigen::Vector3f& direction) const;

  int side_;      ///< bins along a face edge
  float half_;    ///< side_ / 2: maps [-1, 1] to [0, side_]
  std::vector<float> nearest_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace safe_locomotion::mapping
