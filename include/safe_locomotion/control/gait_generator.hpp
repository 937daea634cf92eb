// Walking pattern generator: footsteps -> per-tick COG and sole poses by ZMP preview control. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"
#include "safe_locomotion/control/gait_plan.hpp"
#include "safe_locomotion/control/preview_controller.hpp"

#include <optional>
#include <string>
#include <vector>

namespace safe_locomotion::control {

/// Runs a GaitPlan through the cart-table preview controller, one tick of PreviewControlParameters::dt
/// per step(). The COG height is cog_height above the (smoothed) ground under the reference ZMP; the
/// waist yaw is the mean of the two sole yaws. Stateful and online: stop() shortens the plan while
/// walking, and the controller's preview window is refilled from the new plan.
class GaitGenerator {
 public:
  /// Throws std::invalid_argument on invalid parameters (the Riccati solve happens here, once).
  GaitGenerator(const PreviewControlParameters& preview, const GaitParameters& gait);

  /// Starts a walk from the current soles with the default gait parameters. Call it at rest: the COG
  /// starts with zero velocity at `cog` (x, y) [m], or between the feet when absent. Returns "" or
  /// an error sentence (the generator is then unchanged).
  std::string start(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                    const std::vector<Footstep>& steps,
                    const std::optional<Eigen::Vector2d>& cog = std::nullopt);
  /// Same with per-walk gait parameters (e.g. an action goal's step time).
  std::string start(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                    const std::vector<Footstep>& steps, const GaitParameters& gait,
                    const std::optional<Eigen::Vector2d>& cog = std::nullopt);

  /// Advances one tick and returns the new target; after the end it keeps returning the final one.
  const BodyTarget& step();
  /// Preempts: the step in progress (or about to swing) completes, then `extra_steps` more of the
  /// plan, the rest are dropped, and the walk ends in double support centred between the feet. One
  /// extra step (the default) moves the change of reference >= ~1 s ahead, where the preview
  /// controller absorbs it smoothly; with 0 the COG needs a jerk spike (model ZMP ~0.1-0.2 m off for
  /// a few ticks). No effect when the plan already ends there.
  void stop(int extra_steps = 1);

  /// True between a successful start() and the end of the settle hold.
  bool active() const { return active_; }
  /// The current target (time 0 right after start()).
  const BodyTarget& current() const { return current_; }
  /// The plan being executed (shortened by stop()).
  const GaitPlan& plan() const { return plan_; }
  /// Number of steps whose sole has landed [-].
  std::size_t stepsCompleted() const;
  /// Control period [s].
  double dt() const { return controller_.parameters().dt; }
  /// Preview-control parameters.
  const PreviewControlParameters& previewParameters() const { return controller_.parameters(); }
  /// Gait parameters used by start() without explicit ones.
  const GaitParameters& defaultGaitParameters() const { return default_gait_; }
  /// The cart-table preview controller (state, gains).
  const ZmpPreviewController& controller() const { return controller_; }

 private:
  void refillWindow();
  void updateTarget();

  ZmpPreviewController controller_;
  GaitParameters default_gait_;
  GaitPlan plan_;
  BodyTarget current_;
  long tick_{0};
  bool active_{false};
};

}  // namespace safe_locomotion::control
