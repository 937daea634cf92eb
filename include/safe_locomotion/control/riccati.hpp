// Discrete algebraic Riccati equation, solved by the structure-preserving doubling algorithm. ROS-free.
#pragma once

#include <Eigen/Core>

namespace safe_locomotion::control {

/// Result of solveDiscreteRiccati().
struct RiccatiSolution {
  Eigen::MatrixXd P;     ///< stabilising solution, symmetric positive semi-definite
  int iterations{0};     ///< doubling steps taken
  double residual{0.0};  ///< max |rhs - P| of the equation at P (absolute)
};

/// Solves P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q for the stabilising P with the doubling algorithm
/// (A_{k+1} = A_k (I + G_k H_k)^-1 A_k, G_{k+1} = G_k + A_k (I + G_k H_k)^-1 G_k A_k',
/// H_{k+1} = H_k + A_k' H_k (I + G_k H_k)^-1 A_k, H_k -> P; quadratic convergence).
/// Throws std::invalid_argument on mismatched sizes, non-finite entries or R not positive definite,
/// std::runtime_error when it does not converge in `max_iterations`.
RiccatiSolution solveDiscreteRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                     int max_iterations = 60, double relative_tolerance = 1e-13);

/// Residual max |A'PA - A'PB (R + B'PB)^-1 B'PA + Q - P| of a candidate P.
double riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

}  // namespace safe_locomotion::control
