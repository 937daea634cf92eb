// The reference ZMP limit of the foothold ascertainment balancer (paper Eq. 3 and Eq. 4), with the
// margins of each stepping direction (ahead of, behind, beside the support foot). ROS-free.
#pragma once

#include <Eigen/Core>

#include <string>

namespace safe_locomotion::control {

/// Sole-frame x offset [m] within which a target counts as beside the support foot.
constexpr double kDirectionDeadband = 0.10;

/// Where the target foothold lies seen from the support sole (its own frame).
enum class SteppingDirection { kForward, kBackward, kSideways };

/// "forward", "backward", "sideways".
const char* toString(SteppingDirection direction);

/// The direction of `target` [m] from the support sole at `support` [m] with heading `support_yaw`
/// [rad]: forward / backward when its sole-frame x offset is beyond +-kDirectionDeadband, else
/// sideways (a target beside the support foot is always at least the feet's separation away in y).
SteppingDirection steppingDirection(const Eigen::Vector2d& support, double support_yaw, const Eigen::Vector2d& target);

/// Margins and limit of one stepping direction, all measured from the original reference ZMP (the
/// support sole's origin) along one axis of the support sole's frame: +x for forward, -x for
/// backward, y (toward the swing side) for sideways. Eq. 3-4 hold per axis, as the paper applies them
/// "when the robot steps on backward or sideways if the margins are replaced".
struct ZmpMargins {
  double front_margin{0.09};  ///< x_f^mgn: to the support polygon's edge on the target's side [m], > 0
  double rear_margin{0.09};   ///< x_r^mgn: to the edge on the far side [m], > 0
  double limit{0.04};         ///< x_Z^lim: the COG/ZMP shift never exceeds this [m], > 0
  double max_stride{0.30};    ///< x_s^max: largest distance support origin -> target [m], > 0
};

/// The three directions. Defaults: CHIDORI's 0.22 x 0.13 m sole (0.11 / 0.065 m from its centre to
/// the edges) less 2 cm, strides of config/chidori_footsteps.yaml (0.30 ahead, 0.15 behind, 0.32 beside).
struct ZmpLimitParameters {
  ZmpMargins forward{0.09, 0.09, 0.04, 0.30};
  ZmpMargins backward{0.09, 0.09, 0.04, 0.15};
  ZmpMargins sideways{0.045, 0.045, 0.03, 0.32};
  const ZmpMargins& of(SteppingDirection direction) const;
};

/// Eq. 3: the largest ZMP shift the reference force can ask for,
/// dx_Z^max = |f_ref^max x_s^max / (M g)| [m].
double maxZmpShift(double max_reference_force, double max_stride, double mass, double gravity);

/// Eq. 4: dx_Z^max - x_r^mgn < x_Z^lim < x_f^mgn for every direction. Empty when it holds, else one
/// sentence naming the direction, the inequality that fails and its numbers (configuration time).
std::string validate(const ZmpLimitParameters& parameters, double max_reference_force, double mass, double gravity);

/// The shift `shift` [m, fixed frame] limited per axis of the support sole's frame (heading
/// `support_yaw` [rad]): x to forward.limit ahead and backward.limit behind, y to sideways.limit.
Eigen::Vector2d limitZmpShift(const Eigen::Vector2d& shift, double support_yaw, const ZmpLimitParameters& parameters);

}  // namespace safe_locomotion::control
