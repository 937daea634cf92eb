// Riccati solver, preview gains and the cart-table preview controller (Kajita 2003).
#include "safe_locomotion/control/gait_generator.hpp"
#include "safe_locomotion/control/preview_controller.hpp"
#include "safe_locomotion/control/riccati.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

// Scalar DARE b^2 x^2 + (r - q b^2 - a^2 r) x - q r = 0, positive root.
double scalarRiccati(double a, double b, double q, double r) {
  const double c1 = r - q * b * b - a * a * r;
  return (-c1 + std::sqrt(c1 * c1 + 4.0 * b * b * q * r)) / (2.0 * b * b);
}

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, z;
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return pose;
}

// Ten forward steps of `stride` alternating right/left from feet at y = +-0.1, then a closing step.
std::vector<sc::Footstep> straightWalk(int steps, double stride) {
  std::vector<sc::Footstep> out;
  for (int i = 0; i <= steps; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    const double x = stride * std::min(i + 1, steps);
    out.push_back({leg, sole(x, leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  return out;
}

}  // namespace

TEST(Riccati, ScalarEquationsMatchTheClosedForm) {
  struct Case { double a, b, q, r; };
  const std::vector<Case> cases{{1.0, 1.0, 1.0, 1.0}, {2.0, 1.0, 1.0, 1.0}, {0.5, 0.3, 2.0, 0.1},
                                {1.0, 0.005, 1.0, 1e-6}, {1.1, 2.0, 0.01, 5.0}};
  for (const Case& c : cases) {
    const sc::RiccatiSolution s = sc::solveDiscreteRiccati(scalar(c.a), scalar(c.b), scalar(c.q), scalar(c.r));
    const double expected = scalarRiccati(c.a, c.b, c.q, c.r);
    EXPECT_NEAR(s.P(0, 0), expected, 1e-9 * std::max(1.0, expected))
        << "a=" << c.a << " b=" << c.b << " q=" << c.q << " r=" << c.r;
  }
  // a = 1, b = 1, q = 1, r = 1: the golden ratio.
  EXPECT_NEAR(sc::solveDiscreteRiccati(scalar(1), scalar(1), scalar(1), scalar(1)).P(0, 0), (1 + std::sqrt(5.0)) / 2, 1e-12);
}

TEST(Riccati, MatrixSolutionAgreesWithPlainIterationAndStabilises) {
  Eigen::MatrixXd A(3, 3), B(3, 2), Q(3, 3), R(2, 2);
  A << 1.0, 0.1, 0.0, 0.0, 1.0, 0.1, 0.02, 0.0, 0.98;
  B << 0.0, 0.01, 0.1, 0.0, 0.0, 0.1;
  Q = Eigen::Vector3d(1.0, 0.0, 0.5).asDiagonal();
  R << 0.1, 0.01, 0.01, 0.2;
  const sc::RiccatiSolution s = sc::solveDiscreteRiccati(A, B, Q, R);
  Eigen::MatrixXd P = Q;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::MatrixXd S = R + B.transpose() * P * B;
    P = A.transpose() * P * A - A.transpose() * P * B * S.inverse() * B.transpose() * P * A + Q;
  }
  EXPECT_LT((s.P - P).cwiseAbs().maxCoeff(), 1e-8 * P.cwiseAbs().maxCoeff());
  EXPECT_LT(s.residual, 1e-9 * P.cwiseAbs().maxCoeff());
  EXPECT_LT(s.iterations, 30);
  const Eigen::MatrixXd K = (R + B.transpose() * s.P * B).inverse() * B.transpose() * s.P * A;
  const Eigen::Matrix3d closed_loop = A - B * K;  // fixed size: GCC 12 warns inside Eigen otherwise
  const Eigen::Vector3cd eigenvalues = closed_loop.eigenvalues();
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) EXPECT_LT(std::abs(eigenvalues(i)), 1.0) << i;
}

TEST(Riccati, BadInputIsRejected) {
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(sc::solveDiscreteRiccati(Eigen::MatrixXd::Identity(2, 3), I2, I2, I2), std::invalid_argument);
  EXPECT_THROW(sc::solveDiscreteRiccati(I2, I2, I2, -I2), std::invalid_argument);
  Eigen::MatrixXd nan = I2;
  nan(0, 1) = std::nan("");
  EXPECT_THROW(sc::solveDiscreteRiccati(nan, I2, I2, I2), std::invalid_argument);
  // Not stabilisable: an unstable mode the input cannot reach.
  Eigen::MatrixXd A = 2.0 * I2;
  Eigen::MatrixXd B(2, 1);
  B << 1.0, 0.0;
  EXPECT_THROW(sc::solveDiscreteRiccati(A, B, I2, scalar(1.0)), std::runtime_error);
}

TEST(PreviewGains, ClosedLoopIsStableAndPreviewDecays) {
  for (double dt : {0.005, 0.002, 0.001}) {
    sc::PreviewControlParameters p;
    p.dt = dt;
    const sc::PreviewGains g = sc::computePreviewGains(p);
    ASSERT_EQ(g.preview.size(), std::lround(1.6 / dt)) << "dt=" << dt;
    EXPECT_GT(g.integral, 0.0) << "dt=" << dt;
    // Preview weights fall off with the cart-table time constant sqrt(z_c/g) ~ 0.27 s.
    EXPECT_LT(std::abs(g.preview(g.preview.size() - 1)), 0.01 * std::abs(g.preview(0))) << "dt=" << dt;
    // Closed loop on (s, x) with s_k = sum_{i<k} e_i and a zero reference:
    // u = -G_I (s + C x) - G_x x, s' = s + C x, x' = A x + B u. It must be stable.
    const sc::CartTableModel m = sc::cartTableModel(p);
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    L(0, 0) = 1.0;
    L.block<1, 3>(0, 1) = m.C;
    L.block<3, 1>(1, 0) = -m.B * g.integral;
    L.block<3, 3>(1, 1) = m.A - m.B * (g.integral * m.C + g.state);
    const Eigen::VectorXcd ev = L.eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i) EXPECT_LT(std::abs(ev(i)), 1.0) << "dt=" << dt << " eig " << i;
  }
}

TEST(PreviewGains, InvalidParametersAreRejected) {
  std::vector<sc::PreviewControlParameters> bad(6);
  bad[0].dt = 0.0;
  bad[1].cog_height = -0.7;
  bad[2].preview_time = 0.001;
  bad[3].input_weight = 0.0;
  bad[4].zmp_weight = std::nan("");
  bad[5].gravity = 0.0;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_FALSE(sc::validate(bad[i]).empty()) << "case " << i;
    EXPECT_THROW(sc::computePreviewGains(bad[i]), std::invalid_argument) << "case " << i;
  }
}

TEST(PreviewController, OffsetStartConvergesToTheReference) {
  sc::ZmpPreviewController c{sc::PreviewControlParameters{}};
  const Eigen::Vector2d p(0.05, -0.03);
  c.reset(Eigen::Vector2d::Zero(), [&](int) { return p; });
  for (int k = 0; k < 1200; ++k) c.step(p);  // 6 s
  EXPECT_LT((c.position() - p).norm(), 1e-4);
  EXPECT_LT((c.modelZmp() - p).norm(), 1e-4);
}

TEST(PreviewController, ConstantReferenceAtRestStaysAtRest) {
  sc::ZmpPreviewController c{sc::PreviewControlParameters{}};
  const Eigen::Vector2d p(0.3, -0.2);
  c.reset(p, [&](int) { return p; });
  for (int k = 0; k < 1000; ++k) c.step(p);
  EXPECT_LT((c.position() - p).norm(), 1e-12);
  EXPECT_LT(c.velocity().norm(), 1e-12);
}

TEST(PreviewController, TenStepWalkTracksTheReference) {
  // 10 steps of 0.2 m; hrpsys gait tests accept 50 mm between the cart-table ZMP and the reference.
  for (double dt : {0.005, 0.001}) {
    sc::PreviewControlParameters preview;
    preview.dt = dt;
    sc::GaitGenerator generator(preview, sc::GaitParameters{});
    ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), straightWalk(10, 0.2)), "");
    std::vector<sc::BodyTarget> t{generator.current()};
    while (generator.active()) t.push_back(generator.step());
    ASSERT_GT(t.size(), 100u);
    double model_error = 0.0, cart_table_error = 0.0;
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
      if (t[k].time <= preview.preview_time) continue;  // after the initial preview transient
      model_error = std::max(model_error, (t[k].model_zmp - t[k].zmp_reference).head<2>().norm());
      const Eigen::Vector2d acceleration = (t[k + 1].cog - 2.0 * t[k].cog + t[k - 1].cog).head<2>() / (dt * dt);
      const Eigen::Vector2d zmp = t[k].cog.head<2>() - preview.cog_height / preview.gravity * acceleration;
      cart_table_error = std::max(cart_table_error, (zmp - t[k].zmp_reference.head<2>()).norm());
    }
    EXPECT_LT(model_error, 0.020) << "dt=" << dt;
    EXPECT_LT(cart_table_error, 0.050) << "dt=" << dt;
    // Ends at rest between the last two footholds.
    EXPECT_NEAR(t.back().cog.x(), 2.0, 1e-3) << "dt=" << dt;
    EXPECT_NEAR(t.back().cog.y(), 0.0, 1e-3) << "dt=" << dt;
    EXPECT_NEAR(t.back().cog.z(), preview.cog_height, 1e-12) << "dt=" << dt;
    EXPECT_LT(t.back().cog_velocity.norm(), 1e-3) << "dt=" << dt;
  }
}

TEST(PreviewController, StartDoesNotJerk) {
  // The start hold keeps the model ZMP near the reference from the very first tick.
  sc::GaitGenerator generator(sc::PreviewControlParameters{}, sc::GaitParameters{});
  ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), straightWalk(2, 0.2)), "");
  double worst = 0.0;
  while (generator.active()) {
    const sc::BodyTarget& t = generator.step();
    worst = std::max(worst, (t.model_zmp - t.zmp_reference).head<2>().norm());
  }
  EXPECT_LT(worst, 0.020);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
