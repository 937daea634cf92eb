// Quasi-static stance mode for the foothold ascertainment motion: COG and swing sole track commanded
// targets at bounded speed. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"

#include <optional>
#include <string>

namespace safe_locomotion::control {

/// Defaults of the stance mode.
struct StanceParameters {
  double dt{0.005};                     ///< control period [s], > 0
  double max_linear_velocity{0.05};     ///< default bound on COG and sole speed [m/s], > 0
  double max_angular_velocity{0.25};    ///< default bound on sole rotation speed [rad/s], > 0
  double position_tolerance{1e-4};      ///< converged() position tolerance [m], > 0
  double orientation_tolerance{1e-3};   ///< converged() orientation tolerance [rad], > 0
  double max_cog_distance{0.5};         ///< reject a COG target farther than this from the support soles' centre [m]
  double max_sole_distance{0.6};        ///< reject a swing sole target farther than this from the support sole [m]
};

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const StanceParameters& parameters);

/// Upper bounds of a stance target's speed bounds [m/s], [rad/s] (its default bounds are the parameters').
constexpr double kMaxStanceLinearVelocity = 0.2;
constexpr double kMaxStanceAngularVelocity = 1.0;
/// How far a stance target may move the COG up or down from where it is [m].
constexpr double kMaxStanceCogHeightChange = 0.1;

/// A stance target, as StanceCommand.msg carries it (all in the controller's fixed frame).
struct StanceTarget {
  Eigen::Vector3d cog{Eigen::Vector3d::Zero()};                 ///< COG target [m]
  std::optional<Leg> swing_leg;                                 ///< none: double support, soles held
  Eigen::Isometry3d swing_sole{Eigen::Isometry3d::Identity()};  ///< swing sole target (swing only) [m]
  double max_linear_velocity{0.0};   ///< [m/s], in [0, 0.2]; 0 = StanceParameters default
  double max_angular_velocity{0.0};  ///< [rad/s], in [0, 1]; 0 = StanceParameters default
};

/// Per tick, moves the COG and the swing sole a rate-limited step toward their targets: each
/// position moves along the straight line at most v_max dt, the sole rotates along the geodesic at
/// most w_max dt. The support sole(s) do not move; the waist yaw is the mean sole yaw.
class StanceMode {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  explicit StanceMode(const StanceParameters& parameters);

  /// Starts from a body state (e.g. the walking controller's last target); the targets are the
  /// current state. Returns "" or an error (invalid poses), leaving the mode unchanged.
  std::string start(const BodyTarget& current);
  /// Sets new targets; returns "" or an error (not started, NaN, negative speed bound, COG or sole
  /// target farther than the parameters allow, swing handed directly from one leg to the other) and
  /// then keeps the previous targets. Without a swing leg both soles hold where they are.
  std::string command(const StanceTarget& target);
  /// Advances one dt and returns the new state.
  const BodyTarget& step();
  /// True once COG and swing sole are at their targets within the tolerances.
  bool converged() const;

  /// True after a successful start().
  bool started() const { return started_; }
  /// The current state (the last step()'s output).
  const BodyTarget& current() const { return current_; }
  /// The targets in force.
  const StanceTarget& target() const { return target_; }
  /// The parameters.
  const StanceParameters& parameters() const { return parameters_; }

 private:
  StanceParameters parameters_;
  BodyTarget current_;
  StanceTarget target_;
  bool started_{false};
};

}  // namespace safe_locomotion::control
