#include "safe_locomotion/control/preview_controller.hpp"

#include "safe_locomotion/control/riccati.hpp"

#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

std::string validate(const PreviewControlParameters& p) {
  if (!positiveFinite(p.dt)) return "dt must be a finite number > 0 [s]";
  if (!positiveFinite(p.cog_height)) return "cog_height must be a finite number > 0 [m]";
  if (!positiveFinite(p.gravity)) return "gravity must be a finite number > 0 [m/s^2]";
  if (!std::isfinite(p.preview_time) || p.preview_time < p.dt)
    return "preview_time must be finite and >= dt [s]";
  if (p.preview_time / p.dt > 100000.0) return "preview_time / dt must be at most 1e5 samples";
  if (!positiveFinite(p.zmp_weight)) return "zmp_weight (Q) must be a finite number > 0";
  if (!positiveFinite(p.input_weight)) return "input_weight (R) must be a finite number > 0";
  return "";
}

CartTableModel cartTableModel(const PreviewControlParameters& p) {
  const double dt = p.dt;
  CartTableModel model;
  model.A << 1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  model.B << dt * dt * dt / 6.0, dt * dt / 2.0, dt;
  model.C << 1.0, 0.0, -p.cog_height / p.gravity;
  return model;
}

PreviewGains computePreviewGains(const PreviewControlParameters& parameters) {
  const std::string error = validate(parameters);
  if (!error.empty()) throw std::invalid_argument("computePreviewGains: " + error);
  const CartTableModel m = cartTableModel(parameters);

  // Error system (Kajita 2003 with Katayama's integral form): state (e_k, dx_k), input du_k,
  // e_{k+1} = e_k + C A dx_k + C B du_k - dp_ref_{k+1}, cost sum Q e^2 + R du^2.
  Eigen::Matrix4d At = Eigen::Matrix4d::Zero();
  At(0, 0) = 1.0;
  At.block<1, 3>(0, 1) = m.C * m.A;
  At.block<3, 3>(1, 1) = m.A;
  Eigen::Vector4d Bt;
  Bt(0) = m.C * m.B;
  Bt.tail<3>() = m.B;
  Eigen::Matrix4d Qt = Eigen::Matrix4d::Zero();
  Qt(0, 0) = parameters.zmp_weight;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, parameters.input_weight);
  const RiccatiSolution riccati = solveDiscreteRiccati(At, Bt, Qt, R);
  const Eigen::Matrix4d P = riccati.P;

  const double S = parameters.input_weight + Bt.dot(P * Bt);
  const Eigen::RowVector4d K = (Bt.transpose() * P * At) / S;  // (G_I, G_x)
  PreviewGains gains;
  gains.integral = K(0);
  gains.state = K.tail<3>();
  gains.riccati_iterations = riccati.iterations;

  // Preview gains G_p(j) = -S^-1 B' (A_c')^(j-1) P I, A_c = A - B K (I = unit error direction).
  const Eigen::Matrix4d Ac = At - Bt * K;
  const int N = static_cast<int>(std::lround(parameters.preview_time / parameters.dt));
  gains.preview.resize(N);
  Eigen::Vector4d X = P.col(0);
  for (int j = 0; j < N; ++j) {
    gains.preview(j) = -Bt.dot(X) / S;
    X = Ac.transpose() * X;
  }
  return gains;
}

ZmpPreviewController::ZmpPreviewController(const PreviewControlParameters& parameters)
    : parameters_(parameters),
      model_(cartTableModel(parameters)),
      gains_(computePreviewGains(parameters)),
      window_(static_cast<std::size_t>(gains_.preview.size()) + 1, Eigen::Vector2d::Zero()) {}

void ZmpPreviewController::step(const Eigen::Vector2d& newest) {
  // Kajita 2003 Eq. 21: u_k = -G_I sum_{i<=k} e_i - G_x x_k - sum_{j=1..N} G_p(j) p_ref(k+j).
  // The sums of the increments start at rest (x = (cog, 0, 0), u = 0), so the absolute form is
  // taken relative to the starting point: a reference equal to the starting ZMP gives u = 0.
  error_sum_ += modelZmp().transpose() - currentReference().transpose();
  Eigen::RowVector2d u = -gains_.integral * error_sum_ - gains_.state * (state_ - rest_);
  // sum_j G_p(j) (p_ref(k+j) - p_0), walking the ring buffer in its two contiguous runs.
  const std::size_t size = window_.size();
  Eigen::Vector2d preview_sum = Eigen::Vector2d::Zero();
  double gain_sum = 0.0;
  std::size_t j = 1;
  for (std::size_t s = head_ + 1; j < size && s < size; ++j, ++s) {
    preview_sum += gains_.preview(static_cast<Eigen::Index>(j - 1)) * window_[s];
    gain_sum += gains_.preview(static_cast<Eigen::Index>(j - 1));
  }
  for (std::size_t s = 0; j < size; ++j, ++s) {
    preview_sum += gains_.preview(static_cast<Eigen::Index>(j - 1)) * window_[s];
    gain_sum += gains_.preview(static_cast<Eigen::Index>(j - 1));
  }
  u -= (preview_sum - gain_sum * rest_zmp_).transpose();
  state_ = model_.A * state_ + model_.B * u;
  head_ = slot(1);
  window_[slot(previewLength())] = newest;
}

}  // namespace safe_locomotion::control
