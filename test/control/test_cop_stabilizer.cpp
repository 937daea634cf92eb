// DCM feedback on the single-support sole's CoP: the sign of the turn that moves the CoP towards
// the DCM error, its rate, the desired CoP kept inside the sole, the return to none without load,
// and parameters out of range refused.
#include "safe_locomotion/control/cop_stabilizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::control {
namespace {

constexpr double kDt = 0.001;

// Single support on a sole at the origin turned by `yaw`; the plan's COM 0.7 m above it, at rest.
struct Scene {
  BodyTarget target;
  SoleCopInput input;
  explicit Scene(double yaw = 0.0) {
    target.cog = Eigen::Vector3d(0.0, 0.0, 0.7);
    target.zmp_reference = Eigen::Vector3d::Zero();
    input.single_support = true;
    input.measured.contact = true;
    input.measured.normal_force = 657.0;
    input.measured.zmp = Eigen::Vector3d::Zero();
    input.sole.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
};

CopStabilizer stabilizer(double gain = 2.0) {
  CopStabilizerParameters p;
  p.dcm_gain = gain;
  return CopStabilizer(p);
}

TEST(CopStabilizer, OnThePlanNothingTurns) {
  CopStabilizer s = stabilizer();
  Scene scene;
  for (int k = 0; k < 100; ++k) {
    s.measureCom(scene.target.cog, kDt);
    EXPECT_LT(s.update(0, kDt, scene.target, scene.input).norm(), 1e-12);
  }
}

TEST(CopStabilizer, AComDriftingSidewaysPressesThatEdgeDown) {
  CopStabilizer s = stabilizer(2.0);
  Scene scene;
  // The COM is 1 cm to +y of the plan and at rest: xi - xi_ref = (0, 0.01), the desired CoP
  // (0, 0.02); the measured CoP stays at the centre.
  const Eigen::Vector3d com = scene.target.cog + Eigen::Vector3d(0.0, 0.01, 0.0);
  s.measureCom(com, kDt);
  s.measureCom(com, kDt);
  Eigen::Vector3d turn = Eigen::Vector3d::Zero();
  for (int k = 0; k < 100; ++k) turn = s.update(0, kDt, scene.target, scene.input);
  EXPECT_NEAR(s.desiredCop().y(), 0.02, 1e-9);
  EXPECT_NEAR(s.dcmError().y(), 0.01, 1e-9);
  // A turn about -x lowers the +y edge, at 30 rad/(s m) x 0.02 m against the 1 s return:
  // x' = -0.6 - x for 0.1 s.
  EXPECT_LT(turn.x(), 0.0);
  EXPECT_NEAR(turn.x(), -0.6 * (1.0 - std::exp(-0.1)), 1e-4);
  EXPECT_NEAR(turn.y(), 0.0, 1e-12);
  const Eigen::Vector3d lowered_edge = Eigen::AngleAxisd(turn.norm(), turn.normalized()) * Eigen::Vector3d(0.0, 0.065, 0.0);
  EXPECT_LT(lowered_edge.z(), 0.0);
}

TEST(CopStabilizer, AComAheadPressesTheToesDownOnATurnedSole) {
  CopStabilizer s = stabilizer(2.0);
  Scene scene(M_PI / 2);  // the sole's +x points along the world's +y
  const Eigen::Vector3d com = scene.target.cog + Eigen::Vector3d(0.0, 0.01, 0.0);
  s.measureCom(com, kDt);
  s.measureCom(com, kDt);
  Eigen::Vector3d turn = Eigen::Vector3d::Zero();
  for (int k = 0; k < 50; ++k) turn = s.update(0, kDt, scene.target, scene.input);
  const Eigen::Vector3d toe = Eigen::AngleAxisd(turn.norm(), turn.normalized()) * Eigen::Vector3d(0.0, 0.11, 0.0);
  EXPECT_LT(toe.z(), 0.0) << turn.transpose();
}

TEST(CopStabilizer, TheDesiredCopStaysInsideTheSole) {
  CopStabilizer s = stabilizer(3.0);
  Scene scene;
  const Eigen::Vector3d com = scene.target.cog + Eigen::Vector3d(0.2, -0.2, 0.0);
  s.measureCom(com, kDt);
  s.update(0, kDt, scene.target, scene.input);
  EXPECT_NEAR(s.desiredCop().x(), 0.11 - 0.015, 1e-9);
  EXPECT_NEAR(s.desiredCop().y(), -(0.065 - 0.015), 1e-9);
}

TEST(CopStabilizer, WithoutLoadOrInDoubleSupportTheTurnReturnsToNone) {
  CopStabilizer s = stabilizer(2.0);
  Scene scene;
  const Eigen::Vector3d com = scene.target.cog + Eigen::Vector3d(0.0, 0.01, 0.0);
  s.measureCom(com, kDt);
  for (int k = 0; k < 200; ++k) s.update(0, kDt, scene.target, scene.input);
  const double loaded = s.update(0, kDt, scene.target, scene.input).norm();
  ASSERT_GT(loaded, 0.05);
  scene.input.measured.contact = false;  // lifted: release_time 0.1 s
  double turn = 0.0;
  for (int k = 0; k < 100; ++k) turn = s.update(0, kDt, scene.target, scene.input).norm();
  EXPECT_NEAR(turn, loaded * std::exp(-1.0), 0.01 * loaded);
  scene.input.measured.contact = true;
  scene.input.single_support = false;  // double support: return_time 1 s
  const double before = turn;
  for (int k = 0; k < 100; ++k) turn = s.update(0, kDt, scene.target, scene.input).norm();
  EXPECT_NEAR(turn, before * std::exp(-0.1), 0.01 * before);
}

TEST(CopStabilizer, OffItDoesNothing) {
  CopStabilizer s = stabilizer(0.0);
  EXPECT_FALSE(s.enabled());
  Scene scene;
  s.measureCom(scene.target.cog + Eigen::Vector3d(0.0, 0.05, 0.0), kDt);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(s.update(0, kDt, scene.target, scene.input).norm(), 0.0);
}

TEST(CopStabilizer, ParametersOutOfRangeAreRefused) {
  const auto refused = [](auto change) {
    CopStabilizerParameters p;
    p.dcm_gain = 2.0;
    change(p);
    return !validate(p).empty();
  };
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.dcm_gain = 0.5; }));  // 0 < K <= 1: the DCM error grows
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.dcm_gain = NAN; }));
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.cop_gain = -1.0; }));
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.return_time = 0.0; }));
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.max_tilt = 1.0; }));
  EXPECT_TRUE(refused([](CopStabilizerParameters& p) { p.cop_margin = 0.1; }));
  EXPECT_FALSE(refused([](CopStabilizerParameters&) {}));
  CopStabilizerParameters bad;
  bad.dcm_gain = 0.5;
  EXPECT_THROW(CopStabilizer{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
