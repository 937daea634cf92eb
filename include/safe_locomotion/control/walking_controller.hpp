// The controller the robot driver hosts once per tick: idle standing, walking a footstep list (ZMP
// preview gait + body IK) and the quasi-static stance mode; measured state in, 12 joint references
// out. ROS-free.
#pragma once

#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/body_mass_model.hpp"
#include "safe_locomotion/control/gait_generator.hpp"
#include "safe_locomotion/control/stance_mode.hpp"
#include "safe_locomotion/control/walking_config.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace safe_locomotion::control {

/// What the robot's sensors say at one tick (all poses in the controller's fixed frame).
struct MeasuredState {
  double time{0.0};                                  ///< [s]
  std::array<LegJoints, 2> joints{LegJoints::Zero(), LegJoints::Zero()};  ///< measured leg joints [rad]
  std::array<FootWrench, 2> feet;                    ///< F/T wrench, sensor and sole poses, by index(Leg)
  std::optional<Eigen::Quaterniond> waist_orientation;  ///< waist IMU, world from waist (none: no tilt feedback)
  std::optional<Eigen::Vector3d> waist_angular_velocity;  ///< waist IMU gyro, in the waist frame [rad/s]
};

/// Outcome of one landed footstep, measured on the real (simulated) sole.
struct StepResult {
  int index{-1};                                               ///< footstep index in the walk (0-based)
  Leg leg{Leg::kLeft};
  Eigen::Isometry3d planned{Eigen::Isometry3d::Identity()};    ///< the footstep's sole pose [m]
  Eigen::Isometry3d measured{Eigen::Isometry3d::Identity()};   ///< measured sole pose after landing [m]
  double position_error{0.0};  ///< |p_measured - p_planned| [m]
  double yaw_error{0.0};       ///< |wrap(yaw_measured - yaw_planned)| [rad]
};

/// The controller's modes.
enum class ControllerMode {
  kUninitialized,  ///< before initialize()
  kStanding,       ///< double support, holding (or settling to) the standing posture
  kWalking,        ///< executing a footstep list
  kStance          ///< quasi-static stance mode (COG target + swing sole pose)
};

/// Name of a mode ("standing", ...).
const char* toString(ControllerMode mode);

/// The per-tick output.
struct ControllerOutput {
  BodyTarget target;                                           ///< commanded body state
  std::array<LegJoints, 2> joints{LegJoints::Zero(), LegJoints::Zero()};  ///< joint references [rad]
  bool ik_ok{true};         ///< false: the target was unreachable; the previous references are held
  BalanceState balance;     ///< measured ZMP and support polygon
};

/// Share of the robot's weight each foot carries under `target` (sums to 1): the support flags, and
/// in double support the ZMP reference (walking) or the COG (stance) projected on the sole-to-sole line.
std::array<double, 2> plannedLoadShare(const BodyTarget& target, bool walking);

/// Idle standing / walking / stance on top of GaitGenerator, StanceMode, solveBodyIk and the balance
/// monitor. Runs open loop on the commanded trajectory (the joint servos track the IK solution);
/// the measured state gives the start pose, the balance state and the landed sole errors.
class WalkingController {
 public:
  /// Throws std::invalid_argument when `config` or the legs are invalid.
  WalkingController(const WalkingControllerConfig& config, const BodyModel& body);

  /// Takes the measured soles and joints as the start and settles to the standing posture (COG
  /// cog_height above the lower sole, between the feet) at the stance speed bound. Returns "" or an
  /// error (invalid poses) and then stays uninitialized.
  std::string initialize(const MeasuredState& measured);

  /// Starts walking `steps` (sole poses in the fixed frame); only at rest in double support
  /// (standing, or stance with both feet down and converged). `gait` overrides the defaults.
  /// Returns "" or an error (wrong mode, bad footstep, invalid parameters); nothing changes then.
  std::string walk(const std::vector<Footstep>& steps, const std::optional<GaitParameters>& gait = std::nullopt);
  /// Preempts a walk: the step in progress completes, then the walk ends in double support between
  /// the feet. No effect when not walking.
  void preempt();
  /// Enters (or updates) the stance mode from standing / stance. A target with a swing leg is
  /// accepted only when the COG is already over that target's support sole (the caller moves the COG
  /// first). Returns "" or an error (wrong mode, target rejected by StanceMode).
  std::string stance(const StanceTarget& target);
  /// Leaves the stance mode for standing once both feet are down and converged; "" or an error.
  std::string endStance();

  /// Horizontal COG offset added to the stance mode's COG each tick (the foothold ascertainment
  /// balancer's Eq. 1 shift, set by the controller host every tick; zero leaves the stance as it is;
  /// ignored while walking) [m].
  void setCogOffset(const Eigen::Vector2d& offset) { cog_offset_ = offset.allFinite() ? offset : Eigen::Vector2d::Zero(); }
  const Eigen::Vector2d& cogOffset() const { return cog_offset_; }

  /// Uses the whole-body COG of `mass` (leg motion included) instead of the fixed cog_in_waist to
  /// place the waist; an empty model switches back.
  void setMassModel(BodyMassModel mass);

  /// One tick: advances the active mode by one control period, solves the IK and evaluates balance.
  /// Before initialize() it returns the measured joints.
  const ControllerOutput& update(const MeasuredState& measured);

  /// Current mode.
  ControllerMode mode() const { return mode_; }
  /// True when standing or in stance with both feet down and the targets reached.
  bool atRest() const;
  /// The last update()'s output.
  const ControllerOutput& output() const { return output_; }
  /// Landed step results of the current (or last) walk, in order.
  const std::vector<StepResult>& stepResults() const { return step_results_; }
  /// Number of footsteps of the current (or last) walk [-].
  std::size_t stepCount() const { return generator_.plan().steps().size(); }
  /// True once a walk was preempted and has stopped (until the next walk()).
  bool preempted() const { return preempted_; }
  /// Control period [s].
  double dt() const { return config_.preview.dt; }
  /// The configuration in use.
  const WalkingControllerConfig& config() const { return config_; }
  /// The body model (legs, COG offset).
  const BodyModel& body() const { return body_; }

 private:
  void recordLandings(const MeasuredState& measured);
  void finishWalk();
  /// The target with each sole moved down its z axis by leg_compliance times its planned load.
  BodyTarget compensateCompliance(const BodyTarget& target);
  /// The target with each loaded support sole turned by a PD law on the waist's measured lean.
  BodyTarget compensateTilt(const MeasuredState& measured, const BalanceState& balance, const BodyTarget& target);
  /// The COM the measured soles and joints give, through the more loaded leg [m].
  Eigen::Vector3d measuredCom(const MeasuredState& measured, const BalanceState& balance) const;
  /// Waist placement and both legs' IK for `target`, seeded with the last references.
  BodyIkResult solveIk(const BodyTarget& target) const;
  /// Lowers the target's COG as far as a leg needs to reach its sole (a long or downward step at
  /// the nominal COG height would stretch it beyond the knee's reach), rate-limited.
  BodyTarget keepInReach(const BodyTarget& target);
  /// solveIk(), and where a leg is out of its joint limits, the nearest COG height offset (kept
  /// from tick to tick, relaxing back to none) at which both legs are solvable; `commanded` gets it.
  BodyIkResult solveIkWithinLimits(BodyTarget& commanded);

  WalkingControllerConfig config_;
  BodyModel body_;
  BodyMassModel mass_;
  GaitGenerator generator_;
  StanceMode stance_;
  LandingFeedback landing_;
  CopStabilizer cop_;
  std::array<Eigen::Isometry3d, 2> measured_soles_{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d estimate_from_target_{Eigen::Isometry3d::Identity()};  ///< of the walk in progress
  ControllerMode mode_{ControllerMode::kUninitialized};
  ControllerOutput output_;
  BodyTarget current_;
  std::vector<StepResult> step_results_;
  std::size_t landed_{0};       ///< steps the plan has landed so far
  std::vector<double> landing_due_;  ///< time at which each landed step is measured [s]
  bool preempted_{false};
  bool preempt_requested_{false};
  std::array<Eigen::Vector3d, 2> sole_tilt_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< [rad]
  std::array<double, 2> filtered_load_{0.0, 0.0};  ///< low-passed planned normal load per foot [N]
  double reach_drop_{0.0};  ///< current COG lowering for the legs' reach [m]
  double height_offset_{0.0};  ///< current COG height offset for the joint limits [m]
  Eigen::Vector2d sole_size_{0.22, 0.13};  ///< sole rectangle for the stance COG check [m]
  Eigen::Vector2d cog_offset_{Eigen::Vector2d::Zero()};  ///< balancer COG offset in stance [m]
};

}  // namespace safe_locomotion::control
