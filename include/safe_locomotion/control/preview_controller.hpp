// ZMP preview control on the cart-table model (Kajita et al., ICRA 2003), with integral action. ROS-free.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace safe_locomotion::control {

/// Parameters of the preview controller. Defaults: hrpsys-base AutoBalancer's Q, R and preview time.
struct PreviewControlParameters {
  double dt{0.005};           ///< control period [s], > 0
  double cog_height{0.70};    ///< z_c, COG height above the ZMP plane [m], > 0 (urdf/chidori.urdf: waist 0.72 m)
  double gravity{9.80665};    ///< g [m/s^2], > 0
  double preview_time{1.6};   ///< preview horizon [s], >= dt
  double zmp_weight{1.0};     ///< Q, weight of the ZMP tracking error [-], > 0
  double input_weight{1e-6};  ///< R, weight of the jerk increment [-], > 0
};

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const PreviewControlParameters& parameters);

/// Gains of u_k = -G_I sum_{i<=k} (p_i - p_ref_i) - G_x x_k - sum_{j=1..N} G_p(j) p_ref_{k+j}.
struct PreviewGains {
  double integral{0.0};                                 ///< G_I [m/s^3 per m]
  Eigen::RowVector3d state{Eigen::RowVector3d::Zero()};  ///< G_x on (x, xdot, xddot)
  Eigen::VectorXd preview;                              ///< G_p(1..N), N = round(preview_time / dt)
  int riccati_iterations{0};                            ///< doubling steps the Riccati solve took
};

/// Cart-table model x_{k+1} = A x_k + B u_k, p_k = C x_k with x = (x, xdot, xddot), u = jerk.
struct CartTableModel {
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;  ///< (1, 0, -z_c / g)
};

/// The discretised cart-table model for `parameters` (not validated).
CartTableModel cartTableModel(const PreviewControlParameters& parameters);

/// Preview gains from the Riccati equation of the error system (Kajita 2003, Eq. 18-21 in the
/// Katayama form: state (e_k, dx_k), input du_k). Throws std::invalid_argument on invalid parameters.
PreviewGains computePreviewGains(const PreviewControlParameters& parameters);

/// Both horizontal axes of the cart-table model under preview control. The controller owns the
/// window of reference ZMPs p_ref(k .. k+N); the caller feeds one new future sample per tick.
class ZmpPreviewController {
 public:
  /// Computes the gains; throws std::invalid_argument on invalid parameters.
  explicit ZmpPreviewController(const PreviewControlParameters& parameters);

  /// Starts at rest at `cog` [m] (x, y); reference(j) gives p_ref(k + j) for j = 0..N [m].
  template <typename Reference>
  void reset(const Eigen::Vector2d& cog, Reference&& reference) {
    state_.setZero();
    state_.row(0) = cog.transpose();
    error_sum_.setZero();
    rest_ = state_;
    rest_zmp_ = cog;
    refill(reference);
  }

  /// Replaces the whole window p_ref(k .. k+N) (e.g. after the footstep plan changed).
  template <typename Reference>
  void refill(Reference&& reference) {
    for (int j = 0; j <= previewLength(); ++j) window_[slot(j)] = reference(j);
  }

  /// Advances one dt with the current window, then shifts it by one, appending `newest` as
  /// p_ref(k+1+N) [m].
  void step(const Eigen::Vector2d& newest);

  /// N, the number of preview samples.
  int previewLength() const { return static_cast<int>(window_.size()) - 1; }
  /// Parameters the gains were computed for.
  const PreviewControlParameters& parameters() const { return parameters_; }
  /// The gains in use.
  const PreviewGains& gains() const { return gains_; }
  /// COG position (x, y) [m].
  Eigen::Vector2d position() const { return state_.row(0).transpose(); }
  /// COG velocity [m/s].
  Eigen::Vector2d velocity() const { return state_.row(1).transpose(); }
  /// COG acceleration [m/s^2].
  Eigen::Vector2d acceleration() const { return state_.row(2).transpose(); }
  /// Cart-table ZMP of the current state, p = x - z_c/g xddot [m].
  Eigen::Vector2d modelZmp() const { return (model_.C * state_).transpose(); }
  /// p_ref(k), the reference at the current tick [m].
  Eigen::Vector2d currentReference() const { return window_[slot(0)]; }

 private:
  std::size_t slot(int j) const { return (head_ + static_cast<std::size_t>(j)) % window_.size(); }

  PreviewControlParameters parameters_;
  CartTableModel model_;
  PreviewGains gains_;
  Eigen::Matrix<double, 3, 2> state_{Eigen::Matrix<double, 3, 2>::Zero()};  // columns: x, y axes
  Eigen::RowVector2d error_sum_{Eigen::RowVector2d::Zero()};
  Eigen::Matrix<double, 3, 2> rest_{Eigen::Matrix<double, 3, 2>::Zero()};  // state at reset()
  Eigen::Vector2d rest_zmp_{Eigen::Vector2d::Zero()};                     // model ZMP at reset()
  std::vector<Eigen::Vector2d> window_;  // ring buffer, slot(0) = p_ref(k)
  std::size_t head_{0};
};

}  // namespace safe_locomotion::control
