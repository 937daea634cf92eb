// DCM feedback on the centre of pressure of the single-support sole. ROS-free.
//
// The walking controller is position controlled: it places the COM on the preview controller's
// plan and the sole flat on its footstep, and the ground decides the centre of pressure (CoP). On
// the floor the rubber's tilt stiffness keeps the CoP near the plan; on a soft foothold (the metal
// frame of Fig. 9: ~130 N m/rad in roll under the whole sole, against m g z_c = 460 N m/rad) it
// does not, and the COM drifts off the sole within a step. As in hrpsys-base's Stabilizer, the
// measured COM's divergent component of motion xi = c + c'/omega against the plan's moves the
// desired CoP, p_d = p_ref + K (xi - xi_ref) (K > 1 makes the DCM error decay), and the sole is
// turned until its measured CoP is there: the tilt's rate is cop_gain times the CoP error (damping
// control), so the sole tilts as far as the ground under it needs, several times further on a soft
// foothold than on the floor, without knowing its stiffness.
#pragma once

#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/body_target.hpp"

#include <Eigen/Geometry>

#include <array>
#include <string>

namespace safe_locomotion::control {

struct CopStabilizerParameters {
  double dcm_gain{0.0};          ///< K [-], 0 (off) or > 1
  double cop_gain{30.0};         ///< sole tilt rate per metre of CoP error [rad/(s m)], >= 0
  double return_time{1.0};       ///< a loaded sole's tilt returns to none with this time constant [s], > 0
  double release_time{0.1};      ///< the same for a sole that bears no load [s], > 0
  double max_tilt{0.25};         ///< [rad], in (0, 0.5]
  double cop_margin{0.015};      ///< the desired CoP stays this far inside the sole's edges [m], >= 0
  double velocity_filter_time{0.02};  ///< low-pass on the measured COM velocity [s], >= 0
};

/// "" or what is wrong with `p`.
std::string validate(const CopStabilizerParameters& p);

/// What one sole's stabiliser sees at one tick.
struct SoleCopInput {
  bool single_support{false};  ///< the only sole the plan loads, and it bears load now
  FootZmp measured;            ///< its measured CoP and normal force
  Eigen::Isometry3d sole{Eigen::Isometry3d::Identity()};  ///< the sole's commanded pose [m]
  /// The sole's measured (estimated) pose: the COM is compared with the plan relative to the sole,
  /// as the estimate and the controller's targets part by their drift [m].
  Eigen::Isometry3d measured_sole{Eigen::Isometry3d::Identity()};
  Eigen::Vector2d sole_size{0.22, 0.13};                  ///< [m]
};

class CopStabilizer {
 public:
  explicit CopStabilizer(CopStabilizerParameters parameters = {});

  bool enabled() const { return parameters_.dcm_gain > 0.0; }
  /// Forgets the COM history and turns both soles back to none at once.
  void reset();
  /// The COM measured this tick (estimated soles, joints and the mass model) [m].
  void measureCom(const Eigen::Vector3d& com, double dt);
  /// Advances sole `j`'s tilt by dt against the plan's `target` and returns it, as a world rotation
  /// vector to turn the commanded sole by [rad].
  const Eigen::Vector3d& update(std::size_t j, double dt, const BodyTarget& target, const SoleCopInput& input);
  /// The desired CoP of the last update of a single-support sole [m].
  const Eigen::Vector3d& desiredCop() const { return desired_cop_; }
  /// xi - xi_ref of the last update [m].
  const Eigen::Vector2d& dcmError() const { return dcm_error_; }

 private:
  CopStabilizerParameters parameters_;
  Eigen::Vector3d com_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d com_velocity_{Eigen::Vector3d::Zero()};
  bool have_com_{false};
  std::array<Eigen::Vector3d, 2> tilt_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d desired_cop_{Eigen::Vector3d::Zero()};
  Eigen::Vector2d dcm_error_{Eigen::Vector2d::Zero()};
};

}  // namespace safe_locomotion::control
