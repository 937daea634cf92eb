// The balancer of the foothold ascertainment motion, robot side (as hrpsys-base's
// ReferenceForceUpdater + AutoBalancer tick on the real CHIDORI): once per control period it takes
// the pressing sole's measured force and height and gives the COG offset of Eq. 1 for the reference
// force of Eq. 2, limited by Eq. 3-4, stops stepping on at the force limit, and aborts within the
// same tick when the stepping amount departs from its reference, the foothold gives way or the F/T
// stream stops. Paper section III-B's three balance methods are its modes. ROS-free.
#pragma once

#include "safe_locomotion/common/status.hpp"
#include "safe_locomotion/control/reference_force_updater.hpp"
#include "safe_locomotion/control/stepping_guard.hpp"
#include "safe_locomotion/control/zmp_limit.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

namespace safe_locomotion::control {

/// Section III-B's balance methods.
enum class BalanceMethod : std::uint8_t {
  kPositionAndForce = 0,  ///< 3) reference position with reference force update (Eq. 1-2): the paper's choice
  kPositionOnly = 1,      ///< 1) reference position command: the COG stays on the support sole
  kForceOnly = 2,         ///< 2) reference force command: the COG is shifted for a fixed f_ref (Eq. 1) and
                          ///<    the sole goes down until it feels f_ref
};

/// "position_and_force", "position_only", "force_only".
const char* toString(BalanceMethod method);
/// Parses the names above; false for any other text.
bool parseBalanceMethod(const std::string& text, BalanceMethod* method);

/// What the balancer does now (the motion generator's command).
enum class BalancerPhase : std::uint8_t {
  kIdle = 0,     ///< no COG offset
  kPress = 1,    ///< stepping on, waiting, checking: Eq. 1-2 act, the guards watch
  kRelease = 2,  ///< stepping off "without K": f_ref goes linearly to 0 over the release time
};

const char* toString(BalancerPhase phase);

/// Parameters (every one with its unit; the defaults are config/foothold_ascertainment.yaml's).
struct BalancerParameters {
  ReferenceForceParameters force;     ///< Eq. 2; force.max_force is f_ref^max of Eq. 3
  ZmpLimitParameters zmp;             ///< Eq. 3-4 per stepping direction
  SteppingGuardParameters stepping;   ///< reference stepping amount and tolerance
  double contact_threshold{20.0};     ///< F_th [N], > 0
  double force_only_reference{150.0}; ///< f_ref of the force-only method [N], > 0
  double force_filter_time{0.05};     ///< the stop and collapse checks use F_z low-passed with this time constant [s], >= 0
  double collapse_ratio{0.5};         ///< the foothold gave way when F_z falls below this share of its peak [-], in (0, 1)
  double collapse_min_peak{40.0};     ///< ... once the peak exceeded this [N], > contact_threshold
  double sensor_timeout{0.02};        ///< no fresh F/T sample for this long aborts [s], > 0
  double abort_time{0.5};             ///< on an abort f_ref goes to 0 over this [s], > 0
  double mass{67.0};                  ///< M [kg], > 0 (the robot description's)
  double gravity{9.80665};            ///< g [m/s^2], > 0
};

/// Empty when valid, else one sentence naming the parameter; Eq. 4 violations name the inequality
/// and its numbers.
std::string validate(const BalancerParameters& parameters);

/// The command of one press (from the motion generator).
struct BalancerCommand {
  BalancerPhase phase{BalancerPhase::kIdle};
  BalanceMethod method{BalanceMethod::kPositionAndForce};
  double reference_force{0.0};  ///< force-only f_ref [N]; 0 = parameters' force_only_reference
  double release_time{5.0};     ///< stepping off: f_ref to 0 over this [s], >= 0
  /// A press may carry the balancer's parameters (the motion generator's configuration): the
  /// controller host takes them before the press begins (its mass and gravity kept).
  std::optional<BalancerParameters> parameters;
};

/// One control tick's measurement of the pressing sole, in the fixed frame.
struct BalancerInput {
  double time{0.0};                                          ///< control time [s]
  Eigen::Vector2d support_origin{Eigen::Vector2d::Zero()};   ///< support sole origin: the original reference ZMP [m]
  double support_yaw{0.0};                                   ///< [rad]
  Eigen::Vector2d swing{Eigen::Vector2d::Zero()};            ///< x_swg, the pressing sole [m]
  double force{0.0};                ///< F_z of the pressing sole [N] (positive when pressed)
  bool force_fresh{true};           ///< false: no new F/T sample this tick
  double commanded_height{0.0};     ///< commanded pressing sole height relative to the support sole [m]
  double measured_height{0.0};      ///< the same measured (P_z, with the support's unloading removed) [m]
};

/// The balancer's output of one tick.
struct BalancerOutput {
  Eigen::Vector2d cog_offset{Eigen::Vector2d::Zero()};  ///< dx_G to add to the COG target [m]
  double reference_force{0.0};     ///< f_ref in force now [N]
  bool stop_stepping{false};       ///< stepping on has stopped: hold the sole where it is commanded now
  bool aborted{false};             ///< an abort is in force: retract the sole, the COG returns
  Outcome abort;                   ///< the abort's code and sentence (kOk when none)
  SteppingDirection direction{SteppingDirection::kForward};
  double peak_force{0.0};          ///< largest low-passed F_z since the press began [N]
  double filtered_force{0.0};      ///< low-passed F_z [N]
};

class ForceBalancer {
 public:
  /// Throws std::invalid_argument on invalid parameters (the sentence of validate()).
  explicit ForceBalancer(const BalancerParameters& parameters = {});

  /// Takes a new command at control time `time`; "" or why not (invalid values; a press while an
  /// abort is in force), leaving the state unchanged. A press starts Eq. 2 from f_ref = 0.
  std::string command(const BalancerCommand& command, double time);
  /// One control tick.
  const BalancerOutput& update(const BalancerInput& input);
  /// Back to idle, abort cleared.
  void reset();

  const BalancerCommand& current() const { return command_; }
  const BalancerOutput& output() const { return output_; }
  const BalancerParameters& parameters() const { return parameters_; }
  const ReferenceForceUpdater& updater() const { return updater_; }
  const SteppingGuard& guard() const { return guard_; }

 private:
  void abort(double time, StatusCode code, const std::string& message);

  BalancerParameters parameters_;
  BalancerCommand command_;
  BalancerOutput output_;
  ReferenceForceUpdater updater_;
  SteppingGuard guard_;
  double press_start_{0.0};
  double last_fresh_{0.0};
  double ramp_start_{0.0};      ///< release / abort ramp start time [s]
  double ramp_duration_{0.0};
  double ramp_from_{0.0};       ///< f_ref when the ramp began [N]
  bool ramping_{false};
  double last_time_{0.0};
};

}  // namespace safe_locomotion::control
