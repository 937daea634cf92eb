// Foothold stiffness from one press-and-release of the swing sole (paper Eq. 5, Fig. 4). ROS-free.
//
// The ascertainment motion steps on the foothold (5 s), waits for F_z and P_z to settle (5 s),
// checks (5 s) and steps off (5 s). From the recorded series (t, F_z, P_z):
//   contact episode  the longest stretch around the check window with F_z > F_th throughout;
//   t_b, P_b         where F_z rose through F_th at the start of that episode,
//   t_e, P_e         where F_z fell through F_th at its end (after the check window),
//   F_m, P_m         means of F_z and P_z over the check window,
//   k = (F_m - F_th) / ((P_b + P_e) / 2 - P_m)                                        (Eq. 5)
// P_z is the pressing sole's height relative to the support sole [m] (it decreases as the sole
// sinks in), F_z the vertical reaction force on the pressing sole [N] (positive when pressed).
//
// The crossing points are de-noised: near F_th the loading (unloading) branch is a smooth curve
// P_z(F_z), so P_z and t are fitted as straight lines of F_z over the samples of that branch with
// |F_z - F_th| <= crossing_force_band, and P_b = P_z(F_th), t_b = t(F_th) (P_e, t_e alike). The
// band must stay below F_th so that samples before contact (F_z ~ 0) never enter the fit. The raw
// crossing (linear interpolation between the two samples that straddle F_th) is used when the band
// is 0, when fewer than 3 samples fall in it, or when the fit is degenerate.
//
// Errors (never NaN, never a throw; `stiffness` stays 0 unless kOk):
//   kInvalidInput             fewer than 3 samples, a non-finite value, times not strictly increasing,
//                             check window empty, reversed or not inside the series, bad parameters;
//   kNoContact                F_z never rose above F_th in the check window, or dropped to F_th or
//                             below inside it, or the rise before it or the release after it is not in
//                             the series (the series starts in contact, or ends before the release);
//   kNotConverged             F_z or P_z still moving or too noisy in the check window;
//   kNonPositiveDisplacement  dP = (P_b + P_e) / 2 - P_m <= min_delta_position (the sole did not sink
//                             in measurably, or P_z has the wrong sign).
#pragma once

#include <string>
#include <vector>

namespace safe_locomotion::safety {

/// One sample of the pressing sole.
struct PressSample {
  double time{0.0};      ///< t [s], strictly increasing along a series
  double force{0.0};     ///< F_z, vertical reaction force on the pressing sole [N]
  double position{0.0};  ///< P_z, pressing sole height relative to the support sole [m]
};

/// The check window [begin, end]: the ascertainment motion knows its own stage times.
struct CheckWindow {
  double begin{0.0};  ///< [s]
  double end{0.0};    ///< [s], > begin
};

/// Tunable thresholds of the estimator.
struct StiffnessEstimatorParameters {
  double contact_threshold{10.0};         ///< F_th [N], > 0
  double max_force_std{5.0};              ///< largest standard deviation of F_z in the window [N], > 0
  double max_force_drift{5.0};            ///< largest |slope of F_z| x window length [N], > 0
  double max_position_drift{0.5e-3};      ///< largest |slope of P_z| x window length [m], > 0
  double crossing_force_band{5.0};        ///< half width of the F_z band fitted at the crossings [N], in [0, F_th)
  double min_delta_position{0.1e-3};      ///< dP_z at or below this is no displacement (sensing resolution) [m], >= 0
};

enum class StiffnessStatus { kOk, kNoContact, kNotConverged, kNonPositiveDisplacement, kInvalidInput };

/// "ok", "no_contact", "not_converged", "nonpositive_displacement", "invalid_input".
const char* toString(StiffnessStatus status);

/// Result of one estimate with every intermediate value of Eq. 5 (0 where not reached).
struct StiffnessEstimate {
  StiffnessStatus status{StiffnessStatus::kInvalidInput};
  std::string message;            ///< one sentence: what was found, or why it failed
  double stiffness{0.0};          ///< k [N/m], > 0 when kOk, else 0
  double delta_force{0.0};        ///< dF = F_m - F_th [N]
  double delta_position{0.0};     ///< dP = (P_b + P_e) / 2 - P_m [m]
  double force_converged{0.0};    ///< F_m, mean F_z over the check window [N]
  double position_converged{0.0}; ///< P_m, mean P_z over the check window [m]
  double position_begin{0.0};     ///< P_b, P_z where F_z rose through F_th [m]
  double position_end{0.0};       ///< P_e, P_z where F_z fell through F_th [m]
  double time_begin{0.0};         ///< t_b [s]
  double time_end{0.0};           ///< t_e [s]
  double force_std{0.0};          ///< standard deviation of F_z in the check window [N]
  double force_drift{0.0};        ///< |slope of F_z| x window length [N]
  double position_drift{0.0};     ///< |slope of P_z| x window length [m]

  bool ok() const { return status == StiffnessStatus::kOk; }
};

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const StiffnessEstimatorParameters& parameters);

/// Eq. 5: k = (F_m - F_th) / ((P_b + P_e) / 2 - P_m) [N/m]. Forces [N], positions [m].
/// Throws std::invalid_argument on a non-finite argument, on a denominator <= 0 or on a non-finite k.
double stiffnessEq5(double force_converged, double contact_threshold, double position_begin,
                    double position_end, double position_converged);

/// Estimates k from one press-and-release series; see the file comment for the method and errors.
StiffnessEstimate estimateStiffness(const std::vector<PressSample>& samples, const CheckWindow& window,
                                    const StiffnessEstimatorParameters& parameters = {});

}  // namespace safe_locomotion::safety
