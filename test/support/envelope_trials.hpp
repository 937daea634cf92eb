// The step envelope walked trial by trial (shared by test_walking_envelope and walking_bench): each
// trial steps the right foot to one offset from the left, then brings the left beside it (nominal
// separation); mid-walk trials take two 0.2 m steps first, so the offset is stepped with the body
// moving. Trials follow each other in one run, each laid out on the map from where the soles are (as
// a planner with chidori_sim's perfect localisation would) and walked in the odometry frame; each
// landing is measured against the other sole (the step placed against the step asked for, free of
// the odometry's drift over the run). ROS-free; runs in the package root.
#pragma once

#include "safe_locomotion/planner/footstep_model.hpp"
#include "walking_rig.hpp"

#include <string>
#include <vector>

namespace safe_locomotion::walking_test {

/// The envelope's own corners (its limits, not only the successor grid inside them): forward and
/// back, the narrowest and widest separation, in place and at either turn limit, where the soles
/// keep their gap.
std::vector<planner::StepOffset> envelopeCorners(const planner::FootstepModel& model);

/// A flat world whose floor is large enough for any run of trials (each moves the robot up to 0.7 m).
scenario::Scenario envelopeWorld();

struct EnvelopeTrials {
  int trials{0};                    ///< trials walked to the end
  double worst{0.0};                ///< worst landing against the other sole [m]
  double walk_time{0.0};            ///< simulated time of the walked trials [s]
  std::vector<std::string> failures;  ///< one line per failed trial (fall, refusal, a landing over max_error)
};

/// Walks `offsets` one after the other from where the robot stands; stops at the first fall.
EnvelopeTrials walkEnvelopeTrials(WalkingRig& rig, const planner::FootstepModel& model,
                                  const std::vector<planner::StepOffset>& offsets, bool mid_walk, double max_error);

}  // namespace safe_locomotion::walking_test
