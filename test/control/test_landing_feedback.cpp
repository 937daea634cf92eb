// LandingFeedback: the swing sole reaches its world target from the real waist; corrections move
// smoothly and return to none on support legs; implausible measurements are ignored.
#include "safe_locomotion/control/landing_feedback.hpp"

#include <gtest/gtest.h>

namespace sc = safe_locomotion::control;

namespace {

constexpr double kDt = 0.001;

Eigen::Isometry3d pose(double x, double y, double z, double roll = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return p;
}

// Right leg stance, left leg swinging: the plan and the IK for it.
struct Scene {
  sc::BodyModel body;
  sc::BodyTarget target;
  sc::BodyIkResult ik;
  Scene() {
    // Knees bent, soles flat; the left sole then moved forward and up (swinging).
    sc::LegJoints crouch;
    crouch << 0.0, 0.0, -0.3, 0.6, -0.3, 0.0;
    ik.waist = pose(0.02, -0.05, 0.72);
    for (std::size_t j = 0; j < 2; ++j) target.sole[j] = ik.waist * sc::legForwardKinematics(body.legs[j], crouch);
    target.sole[0].translation() += Eigen::Vector3d(0.05, 0.0, 0.03);
    target.support = {false, true};
    for (std::size_t j = 0; j < 2; ++j) ik.legs[j] = sc::solveLegIkWorld(body.legs[j], ik.waist, target.sole[j]);
  }
  // The stance sole measured where the stance leg's joints put it under a waist at `real_waist`.
  std::array<Eigen::Isometry3d, 2> measuredSoles(const Eigen::Isometry3d& real_waist) const {
    return {real_waist * sc::legForwardKinematics(body.legs[0], ik.legs[0].joints),
            real_waist * sc::legForwardKinematics(body.legs[1], ik.legs[1].joints)};
  }
};

TEST(LandingFeedback, SwingSoleReachesItsTargetFromTheRealWaist) {
  Scene s;
  ASSERT_TRUE(s.ik.ok());
  // The body gave: the real waist is 8 mm behind, 5 mm aside, rolled 0.01 rad, yawed 0.02 rad.
  const Eigen::Isometry3d real = pose(0.012, -0.055, 0.715, 0.01, 0.02);
  const std::array<sc::LegJoints, 2> joints{s.ik.legs[0].joints, s.ik.legs[1].joints};
  const std::array<Eigen::Isometry3d, 2> soles = s.measuredSoles(real);
  sc::LandingFeedback feedback(sc::LandingFeedbackParameters{true, 0.05, 0.3, 0.05});
  const auto landed = [&](const sc::BodyIkResult& ik) -> Eigen::Vector3d {  // where the swing sole really goes [m]
    return (real * sc::legForwardKinematics(s.body.legs[0], ik.legs[0].joints)).translation();
  };
  const double error_without = (landed(s.ik) - s.target.sole[0].translation()).norm();
  EXPECT_GT(error_without, 0.01);  // without feedback the sole misses by over a centimetre
  sc::BodyIkResult ik = s.ik;
  for (int tick = 0; tick < 500; ++tick) {  // 10 time constants of the ramp
    ik = s.ik;
    feedback.apply(kDt, s.target, soles, joints, s.body, {}, &ik);
  }
  ASSERT_TRUE(ik.ok());
  // The horizontal position is exact; the height keeps the plan's waist height (sag is not in the joints).
  const Eigen::Vector3d error = landed(ik) - s.target.sole[0].translation();
  EXPECT_LT(error.head<2>().norm(), 2e-4) << error.transpose();
  EXPECT_LT(std::abs(error.z() - (real.translation().z() - s.ik.waist.translation().z())), 1e-3);
  // The stance leg's own reference is unchanged (it has no correction).
  EXPECT_TRUE(feedback.offset(1).zero());
  EXPECT_TRUE(ik.legs[1].joints.isApprox(s.ik.legs[1].joints));
}

TEST(LandingFeedback, CorrectionsMoveSmoothlyAndReturnOnSupport) {
  Scene s;
  const Eigen::Isometry3d real = pose(0.0, -0.05, 0.72);  // 2 cm behind the plan
  const std::array<sc::LegJoints, 2> joints{s.ik.legs[0].joints, s.ik.legs[1].joints};
  sc::LandingFeedback feedback(sc::LandingFeedbackParameters{true, 0.05, 0.3, 0.05});
  sc::BodyIkResult ik = s.ik;
  feedback.apply(kDt, s.target, s.measuredSoles(real), joints, s.body, {}, &ik);
  // One tick moves the correction by dt / ramp_time of the live 2 cm only.
  EXPECT_NEAR(feedback.offset(0).shift.x(), -0.02 * kDt / 0.05, 1e-9);
  for (int tick = 0; tick < 300; ++tick) {
    ik = s.ik;
    feedback.apply(kDt, s.target, s.measuredSoles(real), joints, s.body, {}, &ik);
  }
  EXPECT_NEAR(feedback.offset(0).shift.x(), -0.02, 1e-4);
  // Touch-down: both legs support; the landed leg's correction decays with decay_time, no jump.
  s.target.support = {true, true};
  const double before = feedback.offset(0).shift.x();
  ik = s.ik;
  feedback.apply(kDt, s.target, s.measuredSoles(real), joints, s.body, {}, &ik);
  EXPECT_NEAR(feedback.offset(0).shift.x(), before * (1.0 - kDt / 0.3), 1e-9);
  for (int tick = 0; tick < 6000; ++tick) feedback.apply(kDt, s.target, s.measuredSoles(real), joints, s.body, {}, &ik);
  EXPECT_LT(feedback.offset(0).shift.norm(), 1e-6);
}

TEST(LandingFeedback, ImplausibleOrDisabledChangesNothing) {
  Scene s;
  const std::array<sc::LegJoints, 2> joints{s.ik.legs[0].joints, s.ik.legs[1].joints};
  // A 10 cm discrepancy (a slipped or fallen robot) is beyond max_offset: ignored.
  sc::LandingFeedback feedback(sc::LandingFeedbackParameters{true, 0.05, 0.3, 0.05});
  sc::BodyIkResult ik = s.ik;
  feedback.apply(kDt, s.target, s.measuredSoles(pose(0.12, -0.05, 0.72)), joints, s.body, {}, &ik);
  EXPECT_TRUE(feedback.offset(0).zero());
  EXPECT_TRUE(ik.legs[0].joints.isApprox(s.ik.legs[0].joints));
  // Disabled: nothing moves whatever is measured.
  sc::LandingFeedback off(sc::LandingFeedbackParameters{false, 0.05, 0.3, 0.05});
  off.apply(kDt, s.target, s.measuredSoles(pose(0.03, -0.05, 0.72)), joints, s.body, {}, &ik);
  EXPECT_TRUE(off.offset(0).zero());
  EXPECT_TRUE(ik.legs[0].joints.isApprox(s.ik.legs[0].joints));
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
