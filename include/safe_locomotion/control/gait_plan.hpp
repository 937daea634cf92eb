// The timeline of a walk: phases, reference ZMP and sole poses as functions of time. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"
#include "safe_locomotion/control/swing_trajectory.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace safe_locomotion::control {

/// One foothold: which leg goes where (sole frame: centre of the sole's bottom face, z up).
struct Footstep {
  Leg leg{Leg::kLeft};
  Eigen::Isometry3d sole{Eigen::Isometry3d::Identity()};  ///< target sole pose [m]
  double step_time{0.0};     ///< this step's duration, single support and the double support before it [s]; 0: the gait's.
                             ///< Either is lengthened to the step's minimumStepTime() (timing adaptation)
  double swing_height{0.0};  ///< this step's swing apex above the higher foothold [m]; 0: the gait's
};

/// "" when the footstep's own step_time (0 or (0, 10] s) and swing_height (0 or (0, 0.25] m) are in
/// range, else which is not.
std::string validateTiming(const Footstep& step);

/// Timing and swing parameters. Defaults follow hrpsys-base AutoBalancer's gait generator.
struct GaitParameters {
  double step_time{1.0};                   ///< one step: double support + single support [s], in (0, 10]
  double double_support_ratio{0.2};        ///< fraction of step_time in double support [-], in (0, 1)
  double swing_height{0.05};               ///< swing apex above the higher foothold [m], in [0, 0.25]
  double swing_horizontal_delay{0.15};     ///< SwingShape::horizontal_delay [-], in [0, 0.5)
  double start_hold_time{1.2};             ///< ZMP held between the feet before the first shift [s], >= 0:
                                           ///< the preview controller starts at rest, and a reference that
                                           ///< moves sooner than ~1.2 s ahead demands a jerk spike at t = 0
  double initial_double_support_time{0.8}; ///< ZMP from between the feet to the first support foot [s], > 0
  double final_double_support_time{0.8};   ///< ZMP from the last support foot to between the feet [s], > 0
  double settle_time{1.6};                 ///< hold between the feet at the end, COG settles [s], >= 0
  /// Timing adaptation for large steps: a swing is given at least the time its sole needs to travel
  /// at this speed and to turn at max_swing_yaw_rate (0 switches each off).
  double max_swing_speed{0.0};             ///< swing sole speed, start to target, averaged over the swing [m/s], >= 0
  double max_swing_yaw_rate{0.0};          ///< swing sole yaw rate, averaged over the swing [rad/s], >= 0
  /// Reach: where the soles of a phase are further apart horizontally than reach_drop_start, the COG
  /// is lowered by reach_drop_gain per metre beyond it, so the legs reach a long step without
  /// stretching (a lower COG everywhere bends the knees too far on a block). 0 gain: constant height.
  double reach_drop_start{0.0};            ///< [m], >= 0
  double reach_drop_gain{0.0};             ///< [-], >= 0
};

/// The shortest step time (double support + swing) `parameters` allow for a swing from `from` to
/// `to`: the swing lasts at least |travel| / max_swing_speed and |yaw change| / max_swing_yaw_rate [s].
double minimumStepTime(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const GaitParameters& parameters);

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const GaitParameters& parameters);

/// What the plan prescribes at one instant.
struct GaitPlanSample {
  Eigen::Vector3d zmp{Eigen::Vector3d::Zero()};  ///< reference ZMP, z = its ground height [m]
  double ground_height{0.0};  ///< ground height for the COG [m]: the phases' height_target joined by
                              ///< quintics, each spread over the two phases it connects
  std::array<Eigen::Isometry3d, 2> sole{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  std::array<bool, 2> support{true, true};  ///< by index(Leg)
  int step_index{-1};  ///< step in progress, counting the double support before its swing;
                       ///< steps().size() after the last swing; -1 for a default-constructed plan
};

/// A footstep sequence laid out in time: a hold and the initial double support, then per step a single support
/// (the swing) followed by a double support (the ZMP moves linearly to the next support foot), the
/// final double support back to between the feet, then a settle hold.
class GaitPlan {
 public:
  /// Kinds of phase.
  enum class PhaseType { kDoubleSupport, kSingleSupport, kSettle };
  /// One phase: the ZMP moves linearly from zmp_begin to zmp_end; soles start at sole_begin.
  struct Phase {
    PhaseType type{PhaseType::kDoubleSupport};
    double begin{0.0};  ///< [s]
    double end{0.0};    ///< [s]
    int step_index{-1};
    Eigen::Vector3d zmp_begin{Eigen::Vector3d::Zero()};  ///< [m]
    Eigen::Vector3d zmp_end{Eigen::Vector3d::Zero()};    ///< [m]
    std::array<Eigen::Isometry3d, 2> sole_begin{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
    Leg swing_leg{Leg::kLeft};                           ///< single support only
    Eigen::Isometry3d swing_target{Eigen::Isometry3d::Identity()};  ///< single support only
    double swing_height{0.0};  ///< single support only [m]
    double height_target{0.0};  ///< ground height for the COG: support sole (single support), lower sole [m]
  };

  /// An empty plan (duration 0, both soles at the identity).
  GaitPlan() = default;

  /// Lays out `steps` from the current soles. Returns an error sentence and leaves `plan` unchanged
  /// on bad input (invalid poses, NaN, steps too long / high, invalid parameters), else "".
  static std::string build(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                           const std::vector<Footstep>& steps, const GaitParameters& parameters,
                           GaitPlan& plan);

  /// The plan's prescription at time t [s] (clamped to [0, duration()]).
  GaitPlanSample sample(double t) const;
  /// Ground height under the COG at time t [m] (see GaitPlanSample::ground_height).
  double groundHeight(double t) const;
  /// Total duration including the settle hold [s].
  double duration() const { return phases_.empty() ? 0.0 : phases_.back().end; }
  /// End of the final double support (all feet down, ZMP centred) [s].
  double walkEnd() const;
  /// Time at which step i's single support ends (its sole has landed) [s].
  double landingTime(std::size_t step) const;
  /// The phases in time order.
  const std::vector<Phase>& phases() const { return phases_; }
  /// The footsteps laid out.
  const std::vector<Footstep>& steps() const { return steps_; }
  /// The gait parameters the plan was built with.
  const GaitParameters& parameters() const { return parameters_; }
  /// Sole poses at the beginning.
  const std::array<Eigen::Isometry3d, 2>& initialSoles() const { return initial_soles_; }

 private:
  std::size_t phaseAt(double t) const;

  GaitParameters parameters_;
  std::vector<Footstep> steps_;
  std::array<Eigen::Isometry3d, 2> initial_soles_{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  std::vector<Phase> phases_;
};

}  // namespace safe_locomotion::control
