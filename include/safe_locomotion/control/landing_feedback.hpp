// Landing feedback: the swing sole reaches its world target although the stance leg gives. ROS-free.
//
// The legs' IK places the waist where the plan wants it; when the loaded stance leg yields (servo
// give, rubber), the real waist is off by a few millimetres to centimetres and the swing sole lands
// off by as much. The real waist follows from the measured stance sole and the stance leg's
// measured joints; the swing leg's IK starts from it (its orientation and horizontal position; the
// height stays the plan's, as the legs' compliance sag is not in the joints), so the swing sole
// tracks its world target. Per leg the correction moves smoothly: a swing leg's goes to
// the live one within ramp_time, a support leg's returns to none within decay_time (the body
// settles back onto its plan), so no joint reference ever jumps.
#pragma once

#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/body_target.hpp"

#include <array>

namespace safe_locomotion::control {

/// Parameters of LandingFeedback.
struct LandingFeedbackParameters {
  bool enabled{true};
  double ramp_time{0.05};   ///< time constant of a swing leg's correction towards the live one [s], >= 0
  double decay_time{0.3};   ///< time constant of a support leg's correction back to none [s], >= 0
  double max_offset{0.05};  ///< larger live corrections are not trusted (a slip, a fall) [m], > 0
};

/// Correction of a leg's IK waist: a horizontal shift and a rotation about the planned waist.
struct WaistOffset {
  Eigen::Vector2d shift{Eigen::Vector2d::Zero()};     ///< x, y [m]
  Eigen::Vector3d rotation{Eigen::Vector3d::Zero()};  ///< rotation vector, world frame [rad]
  bool zero() const { return shift.isZero(0.0) && rotation.isZero(0.0); }
  /// The world-frame transform: the rotation about `pivot`, then the shift.
  Eigen::Isometry3d transform(const Eigen::Vector3d& pivot) const;
};

class LandingFeedback {
 public:
  explicit LandingFeedback(LandingFeedbackParameters parameters = {}) : parameters_(parameters) {}

  /// Back to no correction (a new walk or mode).
  void reset() { offset_ = {}; }

  /// One control tick of `dt` [s]: updates the corrections from the planned waist (`ik.waist`),
  /// which legs `target` loads, and the measured stance sole pose and joints; re-solves the IK of
  /// every leg that has a correction, keeping a leg's planned solution where the corrected one fails.
  void apply(double dt, const BodyTarget& target, const std::array<Eigen::Isometry3d, 2>& measured_soles,
             const std::array<LegJoints, 2>& measured_joints, const BodyModel& body, const IkOptions& options,
             BodyIkResult* ik);

  const WaistOffset& offset(std::size_t leg) const { return offset_[leg]; }

 private:
  LandingFeedbackParameters parameters_;
  std::array<WaistOffset, 2> offset_{};
};

}  // namespace safe_locomotion::control
