#include "safe_locomotion/control/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <stdexcept>
#include <string>

namespace safe_locomotion::control {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("solveDiscreteRiccati: " + message);
}

}  // namespace

double riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  const Eigen::MatrixXd rhs = A.transpose() * P * A - BtPA.transpose() * S.ldlt().solve(BtPA) + Q;
  return (rhs - P).cwiseAbs().maxCoeff();
}

RiccatiSolution solveDiscreteRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                     int max_iterations, double relative_tolerance) {
  const Eigen::Index n = A.rows();
  require(n > 0 && A.cols() == n, "A must be square and non-empty");
  require(B.rows() == n && B.cols() > 0, "B must have as many rows as A");
  require(Q.rows() == n && Q.cols() == n, "Q must be n x n");
  require(R.rows() == B.cols() && R.cols() == B.cols(), "R must be m x m with m = B.cols()");
  require(A.allFinite() && B.allFinite() && Q.allFinite() && R.allFinite(), "non-finite entry");
  require(max_iterations > 0 && relative_tolerance > 0.0, "bad iteration limits");
  const Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  require(r_llt.info() == Eigen::Success, "R must be symmetric positive definite");

  // Doubling: after k steps H_k is the Riccati iterate of 2^k steps, so a few tens suffice even for
  // the slow modes of a 1 kHz cart-table model.
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Gk = B * r_llt.solve(B.transpose());
  Eigen::MatrixXd Hk = Q;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  RiccatiSolution solution;
  for (int k = 1; k <= max_iterations; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WinvA = W.solve(Ak);
    const Eigen::MatrixXd WinvG = W.solve(Gk);
    Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * WinvA;
    Eigen::MatrixXd G_next = Gk + Ak * WinvG * Ak.transpose();
    Ak = Ak * WinvA;
    H_next = 0.5 * (H_next + H_next.transpose()).eval();
    G_next = 0.5 * (G_next + G_next.transpose()).eval();
    if (!H_next.allFinite()) break;
    const double change = (H_next - Hk).cwiseAbs().maxCoeff();
    Hk = std::move(H_next);
    Gk = std::move(G_next);
    solution.iterations = k;
    if (change <= relative_tolerance * std::max(1.0, Hk.cwiseAbs().maxCoeff())) {
      solution.P = Hk;
      solution.residual = riccatiResidual(A, B, Q, R, Hk);
      return solution;
    }
  }
  throw std::runtime_error("solveDiscreteRiccati: the doubling algorithm did not converge in " +
                           std::to_string(max_iterations) +
                           " steps (is (A, B) stabilisable and (A, Q) detectable?)");
}

}  // namespace safe_locomotion::control
