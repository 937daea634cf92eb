// What a biped can step: sole size, kinematic step limits and the nominal successor set, loaded from
// YAML (config/chidori_footsteps.yaml). ROS-free.
//
// Step offsets are given for the swing foot in the stance foot's frame, mirrored per leg: dx forward,
// `lateral` = separation away from the stance foot (> 0 means the feet do not cross), `turn` = yaw
// change, positive outward (a left swing foot turning left).
#pragma once

#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/robot/step_envelope.hpp"

#include "safe_locomotion/planner/footstep_types.hpp"
#include "safe_locomotion/terrain/sole_footprint.hpp"

#include <string>
#include <vector>

namespace safe_locomotion::planner {

/// The one step envelope, shared with the walking controller's checks (robot/step_envelope.hpp).
using StepLimits = robot::StepEnvelope;

/// What the walking controller's swing can clear (config/chidori_footsteps.yaml, `swing`).
struct SwingLimits {
  double max_apex{0.15};   ///< highest swing apex above the higher of a step's two footholds [m]
  double min_apex{0.05};   ///< apex asked for when nothing is in the way (the controller's default) [m]
  double clearance{0.03};  ///< margin kept above the terrain along the swing corridor [m]
};

/// A nominal step, in the mirrored stance frame.
struct StepOffset {
  double dx{0.0};       ///< forward [m]
  double lateral{0.2};  ///< away from the stance foot [m]
  double turn{0.0};     ///< outward yaw change [rad]
};

struct FootstepModel {
  terrain::SoleShape sole;
  StepLimits limits;
  double nominal_separation{0.20};     ///< foot centre separation of a standing stance [m]
  std::vector<StepOffset> successors;  ///< nominal successor set
  SwingLimits swing;                   ///< swing clearance
};

/// Empty string when valid (positive sizes, ordered limits, successors inside the limits), else why.
std::string validate(const FootstepModel& model);

/// Reads a model file; throws std::runtime_error naming the file and the key on any problem.
FootstepModel loadFootstepModel(const std::string& path);
/// Same, from YAML text.
FootstepModel parseFootstepModel(const std::string& yaml_text, const std::string& source_name = "<string>");

/// Pose of `swing` in the frame of `stance`, mirrored for the swing leg: (dx, lateral, outward turn).
StepOffset relativeStep(const FootPose2D& stance, const FootPose2D& swing, Leg swing_leg);

/// True when `swing` (of `swing_leg`) is a step the model allows from `stance` in the plane (forward,
/// backward, lateral, turn and the soles' gap). Step height is checked by the planner. When false
/// and `why` is given, it says which limit.
bool withinStepLimits(const FootstepModel& model, const FootPose2D& stance, const FootPose2D& swing, Leg swing_leg,
                      std::string* why = nullptr);

/// Distance between the two sole rectangles along the best separating axis [m] (< 0: they overlap).
double soleSeparation(const terrain::SoleShape& sole, const FootPose2D& a, const FootPose2D& b);

/// Feet of a stance: the left and right sole centres at +-separation/2 across `stance`'s heading.
FootPose2D stanceFoot(const StancePose& stance, Leg leg, double separation);

using safe_locomotion::wrapAngle;

}  // namespace safe_locomotion::planner
