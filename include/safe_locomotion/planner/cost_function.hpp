// The footstep planner's cost function (paper Eq. 9). ROS-free.
#pragma once

namespace safe_locomotion::planner {

/// Eq. 9: g(N) = g(N_p) + 1 + w_s * s. Returns the step's increment 1 + w_s * s: one step plus the
/// weighted safety cost `safety_cost` [-] of the foothold the step lands on.
inline double stepCost(double safety_weight, double safety_cost) { return 1.0 + safety_weight * safety_cost; }

}  // namespace safe_locomotion::planner
