// A lower bound of the cost from the start feet to a lattice node, from the distance its "body
// point" (a point fixed in the foot's frame, beside the foot towards the other one) lies from the
// start feet's. One step moves that point by at most `hop` (the successor table's largest such
// move, which the offset is chosen to make small: ~0.34 m against the 0.41 m a foot centre can jump
// to the other foot), and every landing costs at least 1, so dist / hop landings at least; the
// bound is 1/hop-Lipschitz, so consistent along every lattice step. ROS-free.
#pragma once

#include "safe_locomotion/planner/footstep_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace safe_locomotion::planner {

class BodyBound {
 public:
  /// Chooses the offset and measures the hop on the graph's snapped successor table (exact lattice
  /// only: one map cell, one heading per node).
  void configure(const FootstepGraph& graph);
  /// The start feet (left, right): their body points, and the first step's largest body move from
  /// those real (off-lattice) poses.
  void setStart(const FootstepGraph& graph, const std::array<FootPose2D, 2>& start);
  /// The larger of `other` and the landings needed at least to reach a foot of `leg` at map cell
  /// (ix, iy), heading `heading` [-]; the square root only where the bound wins (the search's hot loop).
  float max(int ix, int iy, int heading, Leg leg, float other) const {
    const std::size_t plane = static_cast<std::size_t>(heading) * 2 + static_cast<std::size_t>(leg);
    const float bx = static_cast<float>(ix) + offset_[plane * 2];
    const float by = static_cast<float>(iy) + offset_[plane * 2 + 1];
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t f = 0; f < 2; ++f) {
      const float dx = bx - start_[f * 2], dy = by - start_[f * 2 + 1];
      nearest = std::min(nearest, dx * dx + dy * dy);
    }
    const float reach = other * hop_ + slack_;  // the distance at which the bound equals `other`
    if (reach >= 0.0f && nearest <= reach * reach) return other;
    return std::max(other, std::max(0.0f, (std::sqrt(nearest) - slack_) * inverse_hop_));
  }
  /// The largest body-point move of one lattice step [m].
  double hop() const { return hop_ * resolution_; }

 private:
  /// Body point offset of a foot of `leg` at heading angle `yaw` [cells].
  void bodyOffset(double yaw, Leg leg, float* out) const;

  double resolution_{0.02};
  double ox_{0.0};  ///< body point along the foot's x [cells]
  double oy_{0.0};  ///< and towards the other foot [cells]
  std::vector<float> offset_;       ///< per (heading, leg): x, y [cells]
  float start_[4]{0.0f, 0.0f, 0.0f, 0.0f};  ///< the start feet's body points [cells]
  float hop_{1.0f};                 ///< [cells]
  float inverse_hop_{1.0f};
  float slack_{0.0f};               ///< how much farther than hop_ the first step may move it [cells]
};

}  // namespace safe_locomotion::planner
