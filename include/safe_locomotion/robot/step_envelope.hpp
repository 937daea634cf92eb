// The one step envelope: how far CHIDORI can place its swing sole from its stance sole (forward,
// backward, lateral separation, turn, step up and down). The planner's footstep model and the
// walking controller's checks both read it from the `limits` section of
// config/chidori_footsteps.yaml, so a plan the planner makes is a plan the controller accepts.
// ROS-free.
#pragma once

#include "safe_locomotion/common/leg.hpp"

#include <Eigen/Geometry>

#include <string>

namespace safe_locomotion::robot {

/// Offsets are the swing sole's pose in the stance sole's frame, mirrored per leg: dx forward,
/// lateral = centre separation away from the stance foot, turn = outward yaw.
struct StepEnvelope {
  double max_forward{0.30};    ///< [m]
  double max_backward{0.15};   ///< [m], >= 0
  double min_lateral{0.16};    ///< foot centre separation across the stance foot [m]
  double max_lateral{0.32};    ///< [m]
  double max_turn_out{0.349};  ///< [rad]
  double max_turn_in{0.349};   ///< [rad]
  double max_step_up{0.10};    ///< [m]
  double max_step_down{0.10};  ///< [m]
  double min_sole_gap{0.0};    ///< the two soles' rectangles keep at least this distance [m]
  /// Combined limit: a step up or down by more than height_change_threshold goes at most this far
  /// forward or backward [m] (= max_forward: no combined limit).
  double max_stride_with_height{0.30};
  double height_change_threshold{0.02};  ///< [m]
};

/// Empty when consistent (finite, ordered, non-negative), else the first reason.
std::string validate(const StepEnvelope& envelope);

/// Reads the `limits` section of a footstep model file (other sections are the planner's); keys
/// absent keep their value, unknown keys are errors. Throws ConfigError.
void loadStepEnvelope(const std::string& path, StepEnvelope& envelope);

/// The swing sole's offset from the stance sole, mirrored for `swing` (see StepEnvelope).
struct StepOffset3D {
  double dx{0.0};       ///< [m]
  double lateral{0.0};  ///< [m]
  double turn{0.0};     ///< outward [rad]
  double dz{0.0};       ///< up [m]
};
StepOffset3D stepOffset(Leg swing, const Eigen::Isometry3d& stance_sole, const Eigen::Isometry3d& target);

/// The combined stride-and-height limit: false when the step goes up or down by more than
/// height_change_threshold and further than max_stride_with_height (+ tolerance) forward or back.
bool strideAllowed(const StepEnvelope& envelope, double dx, double dz, double tolerance = 0.0);

/// "" when `target` for the `swing` leg is inside the envelope around `stance_sole` (with
/// `tolerance` [m] and tolerance / 0.1 m [rad] of slack for a measured stance), else which limit it
/// breaks and by how much.
std::string checkStep(const StepEnvelope& envelope, Leg swing, const Eigen::Isometry3d& stance_sole,
                      const Eigen::Isometry3d& target, double tolerance = 0.0);

}  // namespace safe_locomotion::robot
