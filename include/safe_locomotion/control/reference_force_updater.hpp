// The reference force updater of the foothold ascertainment balancer (paper Eq. 2, after hrpsys-base's
// ReferenceForceUpdater): f_ref follows the actual force of the pressing sole with a gain K at a
// fixed update rate, blended in and out. ROS-free.
#pragma once

#include <string>

namespace safe_locomotion::control {

/// Parameters of Eq. 2. Defaults are hrpsys-base ReferenceForceUpdater's (p_gain 0.02 at 50 Hz).
struct ReferenceForceParameters {
  double gain{0.02};           ///< K of Eq. 2 per update [-], in (0, 1]
  double update_rate{50.0};    ///< updates per second [Hz], > 0; the actual force is sampled then
  double blend_time{0.5};      ///< start blend: the output rises from 0 to f_ref over this [s], >= 0
  double max_force{100.0};     ///< f_ref^max (Eq. 3): f_ref never exceeds it [N], > 0
};

/// Empty string when valid, else a sentence naming the parameter.
std::string validate(const ReferenceForceParameters& parameters);

/// Eq. 2, one update: f_ref^{k+1} = f_ref^k + K (f_act^k - f_ref^k) [N].
double referenceForceStep(double reference, double actual, double gain);

/// Eq. 2 on the robot's control period. Each update the actual force is sampled and
///   f_ref <- clamp(f_ref + K (max(f_act, 0) - f_ref), 0, f_ref^max)
/// The guard against negative growth: a pulling reading (f_act < 0, sensor noise or a sole leaving
/// the foothold) counts as 0, and f_ref never goes below 0, so the COG shift of Eq. 1 never points
/// away from the foothold. The updates fall on multiples of 1 / update_rate of the control time, so
/// the result does not depend on how often update() is called between them (nor on how fast the
/// simulation runs). The output is f_ref, interpolated linearly between the last two updates (it lags
/// one update period, and the COG it shifts moves at the control rate, not in steps), times a blend
/// weight that rises linearly over blend_time after start(). release(duration) stops the updates (stepping off "without K") and ramps the output
/// linearly from its current value to 0 over `duration`.
class ReferenceForceUpdater {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  explicit ReferenceForceUpdater(const ReferenceForceParameters& parameters = {});

  /// Starts updating at control time `time` [s] from f_ref = 0.
  void start(double time);
  /// Stops updating at `time` [s]; the output goes linearly to 0 over `duration` [s] (0: at once).
  void release(double time, double duration);
  /// Back to idle (output 0).
  void reset();
  /// Advances to control time `time` [s] (non-decreasing) with the actual force `actual` [N] (a
  /// non-finite value is ignored: the last valid one is used). Returns the output [N].
  double update(double time, double actual);

  /// The output of the last update(): blended f_ref, or the release ramp [N].
  double output() const { return output_; }
  /// f_ref of Eq. 2 itself (before the blend) [N].
  double reference() const { return reference_; }
  /// True between start() and the end of the release ramp.
  bool active() const { return state_ != State::kIdle; }
  bool releasing() const { return state_ == State::kReleasing; }
  /// Number of Eq. 2 updates since start().
  long updates() const { return updates_; }
  const ReferenceForceParameters& parameters() const { return parameters_; }

 private:
  enum class State { kIdle, kUpdating, kReleasing };
  ReferenceForceParameters parameters_;
  State state_{State::kIdle};
  double start_time_{0.0};
  double release_time_{0.0};
  double release_duration_{0.0};
  double release_from_{0.0};
  double reference_{0.0};
  double previous_{0.0};  ///< f_ref before the last update [N]
  double output_{0.0};
  double last_actual_{0.0};
  long updates_{0};
};

}  // namespace safe_locomotion::control
