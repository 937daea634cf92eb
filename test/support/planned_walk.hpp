// Plans with the footstep planner from where the simulated robot stands and walks the whole plan
// through the controller host, as a user of footstep_planner and execute_footsteps would: planned
// on the map (the simulator's world), walked in the odometry frame through chidori_sim's perfect
// localisation, each landing measured against its footstep on the map (the simulator's truth).
// Shared by the planned-walks test and walking_bench. ROS-free; runs in the package root.
#pragma once

#include "safe_locomotion/planner/footstep_planner.hpp"
#include "walking_rig.hpp"

#include <string>
#include <vector>

namespace safe_locomotion::walking_test {

struct PlannedWalk {
  bool planned{false};      ///< the planner reached the goal (not partial)
  std::string message;      ///< the planner's message, or the walk's when it failed
  int steps{0};             ///< footsteps in the plan
  bool walked{false};       ///< the walk ended without a fall, refusal or timeout
  bool fell{false};
  std::vector<double> errors;  ///< per landing, true sole against its footstep on the map [m]
  double walk_time{0.0};    ///< simulated time of the walk (start hold and settle included) [s]
  double distance{0.0};     ///< straight distance from the start stance to the end stance [m]
  long ik_failure_ticks{0}; ///< controller ticks the leg IK found no solution
  double worst() const;     ///< [m]
};

/// Every material of `scene` known: floor-like ones free, Table IV's sponge and metal frame as measured.
terrain::SafetyCostTable knownCosts(const scenario::Scenario& scene);

/// Plans to `goal` and walks the plan (the rig's own on_tick is called too). `verbose` prints every step's offset from its stance foot
/// and every landing's error to stdout (prefixed with `what`).
PlannedWalk planAndWalk(WalkingRig& rig, planner::FootstepPlanner& planner, const terrain::TerrainMap& map,
                        const terrain::SafetyCostTable& costs, const planner::StancePose& goal,
                        const std::string& what = "", bool verbose = false);

}  // namespace safe_locomotion::walking_test
