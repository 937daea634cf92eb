// The successor set snapped to the planner's lattice (map cells x discrete headings), per stance
// heading and swing leg, each entry re-checked against the step limits after snapping. ROS-free.
#pragma once

#include "safe_locomotion/planner/footstep_model.hpp"

#include <cstdint>
#include <vector>

namespace safe_locomotion::planner {

/// One lattice step: the swing foot's cell and heading offsets from the stance foot.
struct LatticeStep {
  std::int16_t dx;        ///< cells along the map's x
  std::int16_t dy;        ///< cells along the map's y
  std::int16_t dheading;  ///< heading index change
  float forward;          ///< the snapped step's dx in the stance foot's frame [m]
};

class LatticeSuccessors {
 public:
  /// Snaps `model`'s successors for a lattice of `resolution` [m] and `heading_count` headings. Each
  /// nominal step takes the nearest lattice pose (of the four cell roundings) that is within the
  /// step limits; duplicates are merged.
  LatticeSuccessors(const FootstepModel& model, double resolution, int heading_count);

  /// Steps of the `swing_leg` foot from a stance foot at heading index `heading`.
  const std::vector<LatticeStep>& steps(int heading, Leg swing_leg) const {
    return steps_[static_cast<std::size_t>(heading) * 2 + static_cast<std::size_t>(swing_leg)];
  }
  int headingCount() const { return heading_count_; }
  double resolution() const { return resolution_; }
  /// Largest distance between the stance and swing foot centres of one step [m].
  double oneStepReach() const { return one_step_reach_; }
  /// Largest distance a foot moves over two consecutive steps (its own step from the other foot,
  /// composed with the other foot's step from it) [m]: the hop of one foot's chain.
  double twoStepReach() const { return two_step_reach_; }

 private:
  int heading_count_;
  double resolution_;
  std::vector<std::vector<LatticeStep>> steps_;
  double one_step_reach_{0.0};
  double two_step_reach_{0.0};
};

}  // namespace safe_locomotion::planner
