// The robot-side controller host: once per control period it reads the robot (robot::RobotInterface),
// estimates its state from what it measured (StateEstimator), ticks the walking / stance controller
// and writes the joint references. It also owns the walking goal state machine (pending until the
// robot is at rest, walking, preempted, finished, fallen, reset), so that machine is tested without a
// ROS master; the ROS wrapper only turns its goals and outcomes into actionlib calls. ROS-free.
#pragma once

#include "safe_locomotion/common/status.hpp"
#include "safe_locomotion/control/force_balancer.hpp"
#include "safe_locomotion/control/state_estimator.hpp"
#include "safe_locomotion/control/walking_controller.hpp"
#include "safe_locomotion/robot/robot_description.hpp"
#include "safe_locomotion/robot/robot_interface.hpp"
#include "safe_locomotion/robot/step_envelope.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace safe_locomotion::control {

struct HostParameters {
  double startup_time{0.2};        ///< the controller starts once the robot stood this long [s]
  double rest_timeout{10.0};       ///< a goal waits this long for the robot to come to rest [s]
  double fall_tilt{0.7854};        ///< fallen when the waist (IMU) tilts more [rad]
  double fall_waist_height{0.45};  ///< fallen when the waist is lower above the anchor sole [m]
  double gravity{9.80665};         ///< [m/s^2]
  EstimatorParameters estimator;
  /// Every footstep must lie in this envelope around the other foot's sole before it (the first
  /// around the estimated stance); config/chidori_footsteps.yaml, as the planner's.
  robot::StepEnvelope envelope;
  double envelope_tolerance{0.01};  ///< slack for the estimated stance [m] (and that / 0.1 m [rad])
  /// A goal holds at most this many footsteps [-], in [1, 100000]: 1000 steps are at least 100 m,
  /// beyond any map; a longer goal is refused at once (INVALID_ARGUMENT) before any per-step work.
  std::size_t max_footsteps{1000};
};

/// Empty when valid, else why not.
std::string validate(const HostParameters& parameters);

/// How a walking goal ended.
struct WalkOutcome {
  std::uint64_t goal{0};        ///< the id walk() gave it
  Outcome status;                ///< kOk, kPreempted, kFallDetected, kUnreachableStep, kRobotNotReady
  std::size_t steps_completed{0};
  std::array<Eigen::Isometry3d, 2> soles{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  ///< estimated, odom
};

/// The body model, estimator model and joint indices the host builds from a robot description.
struct HostRobotModel {
  BodyModel body;
  BodyMassModel mass;
  EstimatorModel estimator;
  std::array<std::array<int, kLegJoints>, 2> dof{};  ///< leg joints' indices in RobotMeasurement::q
  Eigen::Vector2d sole_size{0.22, 0.13};             ///< [m]
  double mass_kg{0.0};
  double leg_stiffness{0.0};  ///< rubber and leg compliance in series [N/m]
};

/// Reads what the host needs out of the description; throws LegGeometryError / std::out_of_range.
HostRobotModel makeHostRobotModel(const robot::RobotDescription& description, const Eigen::Vector3d& cog_in_waist);

/// The pressing sole as the ascertainment balancer saw it at the last tick (what a driver publishes
/// for the `foothold_ascertainment` node's record; the node itself reads F/T and tf).
struct PressState {
  double time{0.0};                ///< [s]
  BalancerPhase phase{BalancerPhase::kIdle};
  Leg leg{Leg::kRight};            ///< the pressing (swing) leg
  double force{0.0};               ///< F_z of the pressing sole's F/T sensor [N]
  double position{0.0};            ///< P_z: pressing sole (encoders, from the estimated waist) above the ground under the support sole [m]
  double reference_force{0.0};     ///< f_ref in force [N]
  Eigen::Vector2d cog_offset{Eigen::Vector2d::Zero()};  ///< Eq. 1 shift in force [m]
  Eigen::Vector2d zmp_offset{Eigen::Vector2d::Zero()};  ///< support sole's measured CoP minus its origin [m]
  bool zmp_valid{false};           ///< the support foot is in contact
  bool stopped{false};             ///< stepping on stopped at the force limit; the sole holds
  bool aborted{false};
  Outcome abort;                   ///< the abort's code and sentence
};

class ControllerHost {
 public:
  /// `config`'s control period is the robot's; its compliance compensation is set from the
  /// description. Throws std::invalid_argument on an invalid configuration or description.
  ControllerHost(const robot::RobotDescription& description, WalkingControllerConfig config,
                 robot::RobotInterface& robot, HostParameters parameters = {});

  /// Where the soles are, asked when the controller starts (a localisation prior, e.g. the simulator's
  /// perfect localisation); none, or an empty function: the odometry frame starts on the ground
  /// between the feet. Kept across resets.
  using SolePrior = std::function<std::array<Eigen::Isometry3d, 2>()>;
  void setInitialSoles(SolePrior prior) { initial_soles_ = std::move(prior); }

  /// One control period: read, estimate, control, write, goal bookkeeping.
  void tick();

  /// Queues a walk of `steps` (sole poses in the odometry frame); it starts once the robot is at rest
  /// in double support. A goal still pending ends PREEMPTED at once; a walk in progress is preempted
  /// and this one starts when it stands (the preempted one ends PREEMPTED "replaced by a new goal").
  /// Returns the goal id, or an error and nothing changes: kInvalidArgument for no footsteps, more
  /// than max_footsteps, a non-finite pose, an unknown leg or gait values out of range (checked in
  /// that order, each in O(n)), kUnreachableStep for a step outside the envelope, kRobotNotReady
  /// before the controller runs or after a fall.
  std::uint64_t walk(const std::vector<Footstep>& steps, const std::optional<GaitParameters>& gait, Outcome* status);
  /// Cancels the current goal: a pending one ends PREEMPTED now, a walking one in double support.
  void cancel();
  /// Stance-mode target (ascertainment); refused while a walking goal is active.
  Outcome stance(const StanceTarget& target);
  /// Leaves the stance mode for standing once both feet are down and converged.
  Outcome endStance();
  /// Parameters of the foothold ascertainment balancer; its mass and gravity are set from the robot
  /// description and the host. Refused (kBusy) while a press is in force, kInvalidArgument when invalid
  /// (the sentence of validate(), Eq. 4 with its numbers).
  Outcome setBalancerParameters(BalancerParameters parameters);
  /// A balancer command (the motion generator's): a press needs the stance mode with a lifted swing
  /// foot; it acts from the next tick, beside the walking controller. kRobotNotReady / kInvalidArgument.
  Outcome balance(const BalancerCommand& command);
  const ForceBalancer& balancer() const { return *balancer_; }
  /// Schedules a stance target and / or a balancer command for control time `time` [s] (the robot's
  /// clock): applied at the first tick at or after it, in time order, so a motion generator that
  /// sends its next move ahead of time is not delayed by its own update rate or latency. A new command
  /// drops the queued ones of its kind at or after its time (it supersedes them); an abort of the
  /// balancer drops what was queued before it, a fall or a reset everything. A command due already is applied now and its answer
  /// returned; a scheduled one returns OK and a refusal at its time shows in scheduleError().
  Outcome schedule(double time, const std::optional<StanceTarget>& stance, const std::optional<BalancerCommand>& command);
  /// Why the last scheduled command was refused when it came due ("" when it was not).
  const std::string& scheduleError() const { return schedule_error_; }
  const PressState& press() const { return press_; }
  /// P_z of `leg` now: its sole from the encoders (no compliance of its own) hung on the estimated
  /// waist, above the ground under the other (support) sole [m]. What tf gives for the sole frame
  /// in odom, less a constant while the support sole stands.
  double pressHeight(Leg leg) const;

  /// The next finished goal, oldest first.
  std::optional<WalkOutcome> takeOutcome();

  /// Id of the goal pending or walking; 0 for none.
  std::uint64_t activeGoal() const { return active_goal_; }
  /// True once the walk of the active goal has started.
  bool walking() const { return walking_goal_ != 0; }
  /// Id of the goal the controller walks (the active one, or one it replaced that is still stopping); 0 for none.
  std::uint64_t walkingGoal() const { return walking_goal_; }
  bool fallen() const { return fallen_; }
  /// The robot's time at the last complete sample [s] (-1 before the first); it goes back on a reset.
  double robotTime() const { return last_time_; }
  const StateEstimate& estimate() const { return estimator_->estimate(); }
  const StateEstimator& estimator() const { return *estimator_; }
  const WalkingController& controller() const { return *controller_; }
  const HostRobotModel& model() const { return model_; }
  const HostParameters& parameters() const { return parameters_; }
  /// The controller's view of the robot at the last tick (estimated poses, measured wrenches).
  const MeasuredState& measured() const { return measured_; }

 private:
  void rebuild();
  bool startController(const robot::RobotMeasurement& m);
  /// The legs' joints and F/T normal forces out of a sample.
  void legReadings(const robot::RobotMeasurement& m, std::array<LegJoints, 2>& q, std::array<double, 2>& normal) const;
  MeasuredState measure(const robot::RobotMeasurement& m);
  void detectFall();
  void advanceGoals();
  void finish(std::uint64_t goal, StatusCode code, const std::string& message);
  /// One balancer tick (before the controller's): Eq. 1-4 and the guards on this sample.
  void tickBalancer(const robot::RobotMeasurement& m);

  HostRobotModel model_;
  WalkingControllerConfig config_;
  robot::RobotInterface& robot_;
  HostParameters parameters_;
  std::unique_ptr<WalkingController> controller_;
  std::unique_ptr<StateEstimator> estimator_;
  SolePrior initial_soles_;
  MeasuredState measured_;
  Eigen::VectorXd q_ref_;
  double last_time_{-1.0};
  double last_sample_{-1.0};  ///< time of the estimator's last sample [s]
  double start_time_{0.0};
  bool fallen_{false};
  std::uint64_t next_goal_{1};
  std::uint64_t active_goal_{0};   ///< pending or walking
  std::uint64_t walking_goal_{0};  ///< the goal the controller walks (may be preempted by active_goal_)
  std::vector<Footstep> pending_steps_;
  std::optional<GaitParameters> pending_gait_;
  double pending_since_{0.0};
  std::string stop_reason_;  ///< why the walking goal was preempted ("" when it was not)
  std::deque<WalkOutcome> outcomes_;
  // Foothold ascertainment balancer.
  BalancerParameters balancer_parameters_;
  std::unique_ptr<ForceBalancer> balancer_;
  PressState press_;
  std::optional<StanceTarget> stance_target_;  ///< the last accepted stance target
  Eigen::Isometry3d press_start_sole_{Eigen::Isometry3d::Identity()};  ///< commanded swing sole when the press began
  bool held_{false};          ///< stepping on stopped: the sole is held at hold_height_
  double hold_height_{0.0};   ///< [m]
  bool retracting_{false};    ///< an abort: the sole holds, then goes back to press_start_sole_
  double retract_at_{0.0};    ///< when the held sole starts back after an abort (0: not waiting) [s]
  std::vector<double> last_wrench_time_;
  struct Scheduled {
    double time{0.0};
    std::optional<StanceTarget> stance;
    std::optional<BalancerCommand> balancer;
  };
  std::deque<Scheduled> schedule_;  ///< by time
  std::string schedule_error_;
  void applySchedule();
};

}  // namespace safe_locomotion::control
