// The foothold ascertainment motion generator (paper section III-A, Fig. 3, Fig. 4): seven
// quasi-static stages for a target foothold ahead of, behind or beside the support foot, from any
// standing stance. It sequences stance targets (StanceCommand.msg) and balancer commands for the
// robot-side balancer (ForceBalancer in the controller host), records F_z and P_z and estimates the
// foothold's stiffness (Eq. 5) and safety cost (Eq. 6) at the end. It only needs what a robot's
// driver offers (the pressing sole's force and relative height, the balancer's state, fallen), so
// the same class runs in the `foothold_ascertainment` node and in-process in the tests. ROS-free.
//
// Stages (the numbers of AscertainFoothold.action's feedback):
//   1 SHIFT_TO_SUPPORT   ZMP/COG onto the support sole's origin (Fig. 3 stages 1-2)
//   2 LIFT_ABOVE_TARGET  swing sole up, across, down to approach_height above the target (stage 3)
//   3 STEP_ON            down to stepping_amount below the target's surface; Eq. 1-2 act (stage 4)
//   4 WAIT               F_z and P_z converge (wait_time)
//   5 CHECK              the check window: F_z^m, P_z^m (check_time)
//   6 STEP_OFF           back to approach_height, f_ref linearly to 0 without K (stage 5)
//   7 RETURN             swing sole back to its start, COG back to its start (stages 6-7)
#pragma once

#include "safe_locomotion/common/status.hpp"
#include "safe_locomotion/control/force_balancer.hpp"
#include "safe_locomotion/control/stance_mode.hpp"
#include "safe_locomotion/robot/step_envelope.hpp"
#include "safe_locomotion/safety/safety_cost.hpp"
#include "safe_locomotion/safety/stiffness_estimator.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::control {

enum class AscertainmentStage : std::uint8_t {
  kIdle = 0,
  kShiftToSupport = 1,
  kLiftAboveTarget = 2,
  kStepOn = 3,
  kWait = 4,
  kCheck = 5,
  kStepOff = 6,
  kReturn = 7,
  kDone = 8,
};

/// "idle", "shift_to_support", ..., "done".
const char* toString(AscertainmentStage stage);

/// Timing and geometry of the motion (config/foothold_ascertainment.yaml, section `motion`).
struct MotionParameters {
  double cog_speed{0.05};          ///< COG speed bound [m/s], > 0
  double swing_speed{0.05};        ///< swing sole speed bound in the air [m/s], > 0
  double lift_height{0.05};        ///< swing sole clearance above the higher of its start and the target [m], > 0
  double approach_height{0.01};    ///< stepping on starts this far above the target's surface [m], > 0
  double settle_time{0.5};         ///< pause after each shift and lift [s], >= 0
  double step_on_time{5.0};        ///< [s], > 0 (paper Fig. 4: 5 s each)
  double wait_time{5.0};           ///< [s], > 0
  double check_time{5.0};          ///< [s], > 0
  double step_off_time{5.0};       ///< [s], > 0
  double stepping_amount{0.012};   ///< reference position: the sole is commanded this far below the surface [m], > 0
  double force_only_extra{0.02};   ///< force-only method: the sole may be commanded this much further [m], >= 0
  double envelope_tolerance{0.01}; ///< slack of the reach check against the step envelope [m]
};

/// Empty when valid, else a sentence naming the parameter.
std::string validate(const MotionParameters& parameters);

/// One ascertainment request.
struct AscertainmentRequest {
  Leg swing_leg{Leg::kRight};
  Eigen::Isometry3d target{Eigen::Isometry3d::Identity()};  ///< target sole pose; z = the foothold's surface [m]
  BalanceMethod method{BalanceMethod::kPositionAndForce};
  /// Swing sole clearance above the higher of its start and the target, as the footstep planner
  /// gives it for the terrain in between (Footstep.swing_height) [m], in [0, 0.25]; 0 = lift_height.
  /// The larger of the two is used: on the way to the Fig. 9 metal frame, debris 10-15 cm tall lies
  /// between the feet and the target.
  double swing_height{0.0};
};

/// The robot when the request is made (fixed / odometry frame).
struct AscertainmentStart {
  double time{0.0};                                           ///< [s]
  std::array<Eigen::Isometry3d, 2> soles{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Vector3d cog{Eigen::Vector3d::Zero()};               ///< the COG target it stands with [m]
  bool standing{false};   ///< at rest in double support (both feet loaded, not walking)
  bool fallen{false};
};

/// One update's measurement.
struct MotionInput {
  double time{0.0};        ///< [s]
  double force{0.0};       ///< F_z of the pressing sole [N]
  double position{0.0};    ///< P_z, pressing sole height relative to the support sole [m]
  bool fallen{false};
  bool balancer_aborted{false};         ///< the robot-side balancer reports an abort
  Outcome balancer_abort;               ///< its code and sentence
  double reference_force{0.0};          ///< f_ref the balancer applies [N]
  Eigen::Vector2d zmp_offset{Eigen::Vector2d::Zero()};  ///< ZMP (support CoP) minus support origin [m], for the record
  bool zmp_valid{false};
};

/// The commands of one move, to be applied by the robot at `time` (its own clock).
struct MotionCommand {
  double time{0.0};              ///< when the move begins [s]
  bool has_stance{false};
  StanceTarget stance;
  bool has_balancer{false};
  BalancerCommand balancer;
};

/// What to send this update. The moves have fixed durations, so each update also gives the next
/// move's commands ahead of time: the robot side (ControllerHost's schedule) applies them on its own
/// clock, and the motion does not depend on how late the generator's updates come.
struct MotionOutput {
  bool stance_changed{false};    ///< send `stance`
  StanceTarget stance;
  bool balancer_changed{false};  ///< send `balancer`
  BalancerCommand balancer;
  double command_time{0.0};      ///< when `stance` / `balancer` take effect (their move's start; may be past) [s]
  bool has_next{false};          ///< the following move's commands, scheduled at next.time
  MotionCommand next;
  bool end_stance{false};        ///< the motion is over: leave the stance mode
  AscertainmentStage stage{AscertainmentStage::kIdle};
  double progress{0.0};          ///< within the stage, 0..1
};

/// One sample of the time series (Fig. 4).
struct AscertainmentSample {
  double time{0.0};             ///< [s]
  double force{0.0};            ///< F_z [N]
  double position{0.0};         ///< P_z [m]
  double reference_force{0.0};  ///< f_ref [N]
  Eigen::Vector2d zmp_offset{Eigen::Vector2d::Zero()};  ///< [m]
  AscertainmentStage stage{AscertainmentStage::kIdle};
};

/// The result (AscertainmentResult.msg without the database fields).
struct AscertainmentOutcome {
  Outcome status;                        ///< OK, or why not (an abort's, Eq. 5's, FALL_DETECTED)
  safety::StiffnessEstimate estimate;    ///< Eq. 5 and its intermediate values
  double safety_cost{0.0};               ///< Eq. 6 (when status is OK)
  double contact_threshold{0.0};         ///< F_th [N]
  double max_reference_force{0.0};       ///< [N]
  double max_zmp_offset{0.0};            ///< largest |ZMP - support origin| seen [m]
  std::array<double, 7> stage_durations{};  ///< stages 1..7 [s]
  SteppingDirection direction{SteppingDirection::kForward};
  BalanceMethod method{BalanceMethod::kPositionAndForce};
  bool aborted{false};                   ///< the motion was cut short (never recorded)
};

class AscertainmentMotion {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  AscertainmentMotion(const MotionParameters& motion, const BalancerParameters& balancer,
                      const robot::StepEnvelope& envelope, const safety::StiffnessEstimatorParameters& estimator = {},
                      const safety::SafetyCostParameters& cost = {});

  /// Plans the seven stages. Refuses (and stays idle) with kInvalidArgument (non-finite target,
  /// unknown leg), kRobotNotReady (not standing, fallen), kUnreachableStep (target outside the step
  /// envelope around the support sole, named limit) or kBusy (a motion in progress).
  Outcome start(const AscertainmentRequest& request, const AscertainmentStart& robot);
  /// One update (any rate; the stages run on `input.time`). Returns what to send. The time series is
  /// recorded by record(); without record() calls, each update's input is recorded.
  const MotionOutput& update(const MotionInput& input);
  /// Records one sensor sample (F/T rate, stamped with its own time; samples not newer than the last
  /// one are dropped): the series of Eq. 5 and Fig. 4 then does not depend on the update rate.
  void record(const AscertainmentSample& sample, bool zmp_valid);
  /// Cuts the motion short as an abort would (PREEMPTED): the sole retracts and returns.
  void cancel(double time);
  /// Aborts with `why` (e.g. SENSOR_TIMEOUT seen by the caller): the sole holds while the COG goes back,
  /// retracts and returns; the outcome is `why`.
  void abort(double time, const Outcome& why);

  bool active() const { return stage_ != AscertainmentStage::kIdle && stage_ != AscertainmentStage::kDone; }
  bool done() const { return stage_ == AscertainmentStage::kDone; }
  AscertainmentStage stage() const { return stage_; }
  const AscertainmentOutcome& outcome() const { return outcome_; }
  const std::vector<AscertainmentSample>& samples() const { return samples_; }
  const safety::CheckWindow& checkWindow() const { return window_; }
  const MotionParameters& motion() const { return motion_; }
  const BalancerParameters& balancer() const { return balancer_; }

 private:
  struct Move {
    AscertainmentStage stage;
    StanceTarget target;
    double duration{0.0};
    bool has_balancer{false};
    BalancerCommand balancer;
    bool send_stance{true};
    std::size_t next{0};  ///< the move after this one
  };
  void plan();
  void enter(std::size_t index, double time);
  void abortMotion(double time, const Outcome& why);
  void finish(double time);
  double travel(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double speed) const;

  MotionParameters motion_;
  BalancerParameters balancer_;
  robot::StepEnvelope envelope_;
  safety::StiffnessEstimatorParameters estimator_;
  safety::SafetyCostParameters cost_;
  AscertainmentRequest request_;
  AscertainmentStart start_;
  std::vector<Move> moves_;
  std::size_t move_{0};
  std::size_t ahead_{static_cast<std::size_t>(-1)};  ///< the move whose commands went out ahead of time
  double move_start_{0.0};
  double time_{0.0};
  AscertainmentStage stage_{AscertainmentStage::kIdle};
  std::array<double, 8> stage_begin_{};
  std::array<double, 8> stage_end_{};
  MotionOutput output_;
  MotionOutput pending_;  ///< commands of the moves entered since the last update()
  AscertainmentOutcome outcome_;
  std::vector<AscertainmentSample> samples_;
  safety::CheckWindow window_;
  bool aborting_{false};
  Outcome abort_reason_;
  std::size_t return_move_{0};   ///< first move of stage 7 (swing sole back up above the target)
  std::size_t cog_back_move_{0}; ///< last move of stage 7 (COG back)
  std::size_t retreat_move_{0};  ///< an abort's first move: retract to the approach height
  double max_zmp_{0.0};
  bool external_record_{false};  ///< record() was called: update() does not record
  double max_reference_{0.0};
};

}  // namespace safe_locomotion::control
