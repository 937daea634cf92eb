// Shared fixture of the ascertainment tests and bench: the simulated CHIDORI (WalkingRig: simulator,
// robot interface, controller host with its balancer) and the 7-stage motion generator driven
// in-process with the quantities the `foothold_ascertainment` node reads from the driver's topics
// (pressing sole F_z, relative sole height P_z, the balancer's state, fallen). Also builds the Table
// III press scenes: one block of a shipped material under the target sole. Runs in the package root.
#pragma once

#include "walking_rig.hpp"

#include "safe_locomotion/control/ascertainment_config.hpp"

#include <functional>
#include <string>
#include <vector>

namespace safe_locomotion::walking_test {

inline const char* kAscertainmentConfig = "config/foothold_ascertainment.yaml";

/// Contact area of paper Fig. 8: the whole sole on the block, its front half, its front row.
enum class ContactArea { kWhole, kHalf, kEdge };
const char* toString(ContactArea area);

/// The right sole's target in the press scenes (0.28 m ahead of the start stance's right foot) [m].
Eigen::Isometry3d pressTarget(double surface_height = 0.0);

/// A flat world with one block of `material` (its stiffness, damping, friction and height as in
/// `world`, 0.30 m long) placed so that the sole at pressTarget() touches it with `area`. Returns the
/// scene; `surface` gets the block's top height [m] and `k_true` its stiffness [N/m].
scenario::Scenario pressScene(const std::string& material, ContactArea area, double* surface, double* k_true,
                              const std::string& world = "config/worlds/table3_bench.yaml");

/// A flat world with one block of `material` (as in `world`) of horizontal size `size` centred at
/// `centre` [m]; `surface` and `k_true` as pressScene's. `flush`: its top is level with the floor (a
/// slab let into it, which the feet may stand on from the start).
scenario::Scenario blockScene(const std::string& material, const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                              double* surface, double* k_true, bool flush = false,
                              const std::string& world = "config/worlds/table3_bench.yaml");

/// One ascertainment's record.
struct AscertainmentRun {
  Outcome start;                              ///< the motion generator's answer to the request
  sc::AscertainmentOutcome outcome;
  std::vector<sc::AscertainmentSample> samples;
  bool fallen{false};
  double sim_seconds{0.0};                    ///< simulated duration [s]
  double wall_seconds{0.0};                   ///< wall time of the whole motion [s]
  double check_wall_seconds{0.0};             ///< wall time from stepping on to the end of stepping off [s]
  double check_sim_seconds{0.0};              ///< the same, simulated [s]
  double min_support_margin{1.0};             ///< support foot's measured CoP to its sole's edge, worst while pressing [m] (> 0 inside)
  double max_support_cop_offset{0.0};         ///< support foot's CoP from the support sole's origin, worst [m]
  double end_sole_error{0.0};                 ///< swing sole's true end position from its start, relative to the support sole [m]
  bool ended_standing{false};                 ///< the controller is back in standing (both feet down, COG between them)
  double support_slip{0.0};                   ///< how far the support sole slid on the ground (truth) [m]
};

/// Simulator + host + motion generator.
class AscertainmentRig {
 public:
  /// Loads config/foothold_ascertainment.yaml unless `config` is given; the host's balancer gets its
  /// parameters.
  explicit AscertainmentRig(scenario::Scenario scene, const sc::AscertainmentConfig* config = nullptr);

  WalkingRig& walking() { return rig_; }
  sim::Simulator& sim() { return rig_.sim(); }
  sc::ControllerHost& host() { return rig_.host(); }
  const sc::AscertainmentConfig& config() const { return config_; }
  /// Whether the next move's commands go to the host's schedule ahead of time (default; the node does
  /// the same); false: each move is commanded when the generator's update sees it begin.
  void setScheduleAhead(bool ahead) { schedule_ahead_ = ahead; }
  /// The swing clearance of the next ascertainments (AscertainmentRequest::swing_height) [m].
  void setSwingHeight(double height) { swing_height_ = height; }

  /// Settles to standing (WalkingRig::standUp).
  bool standUp() { return rig_.standUp(); }
  /// Runs one ascertainment of `target` (odometry frame = the world at the start) with `swing`;
  /// the motion generator is updated every `update_period` simulated seconds (the node's rate).
  /// `each_tick` (optional) runs every physics step (fault injection).
  AscertainmentRun ascertain(Leg swing, const Eigen::Isometry3d& target, sc::BalanceMethod method,
                             double update_period = 0.01, const std::function<void()>& each_tick = {});
  /// The motion generator aborts with `why` (as the node does on stale F/T) this long after stepping
  /// on began [s]; negative: never. For the next ascertain() only.
  void abortAfterStepOn(double seconds, Outcome why) {
    abort_after_ = seconds;
    abort_why_ = std::move(why);
  }

 private:
  sc::AscertainmentConfig config_;
  WalkingRig rig_;
  double swing_height_{0.0};
  bool schedule_ahead_{true};
  double abort_after_{-1.0};
  Outcome abort_why_;
};

}  // namespace safe_locomotion::walking_test
