// Eq. 3 and Eq. 4 (reference ZMP limit): the bound, the per-direction margins, and configuration-time
// rejection that names the inequality and its numbers.
#include "safe_locomotion/control/zmp_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::control {
namespace {

constexpr double kMass = 67.0, kG = 9.80665;

TEST(ZmpLimit, EquationThree) {
  EXPECT_NEAR(maxZmpShift(100.0, 0.30, kMass, kG), 30.0 / (kMass * kG), 1e-12);
  EXPECT_NEAR(maxZmpShift(-100.0, 0.30, kMass, kG), 30.0 / (kMass * kG), 1e-12);  // |.|
}

TEST(ZmpLimit, ShippedDefaultsSatisfyEquationFour) { EXPECT_EQ(validate(ZmpLimitParameters{}, 100.0, kMass, kG), ""); }

TEST(ZmpLimit, LeftInequalityRejectedWithItsNumbers) {
  ZmpLimitParameters p;
  p.forward.rear_margin = 0.02;
  p.forward.limit = 0.02;  // 0.0457 - 0.02 = 0.0257 is not < 0.02
  const std::string e = validate(p, 100.0, kMass, kG);
  ASSERT_NE(e, "");
  EXPECT_NE(e.find("forward"), std::string::npos) << e;
  EXPECT_NE(e.find("Eq. 4"), std::string::npos) << e;
  EXPECT_NE(e.find("dx_Z^max - x_r^mgn < x_Z^lim"), std::string::npos) << e;
  EXPECT_NE(e.find("0.0457"), std::string::npos) << e;  // dx_Z^max
  EXPECT_NE(e.find("0.0257"), std::string::npos) << e;  // the left side
  EXPECT_NE(e.find("0.0200"), std::string::npos) << e;  // x_Z^lim
}

TEST(ZmpLimit, RightInequalityRejectedWithItsNumbers) {
  ZmpLimitParameters p;
  p.sideways.limit = 0.05;  // not < front margin 0.045
  const std::string e = validate(p, 100.0, kMass, kG);
  ASSERT_NE(e, "");
  EXPECT_NE(e.find("sideways"), std::string::npos) << e;
  EXPECT_NE(e.find("x_Z^lim < x_f^mgn"), std::string::npos) << e;
  EXPECT_NE(e.find("0.0500"), std::string::npos) << e;
  EXPECT_NE(e.find("0.0450"), std::string::npos) << e;
}

TEST(ZmpLimit, LargerForceBreaksTheBackwardMargins) {
  ZmpLimitParameters p;
  p.forward.max_stride = 0.01;  // only the backward direction is binding here
  p.sideways.max_stride = 0.01;
  // 400 N x 0.15 m / 657 N = 0.0913 m; 0.0913 - 0.09 = 0.0013 < 0.04 holds; 600 N: 0.137 - 0.09 does not.
  EXPECT_EQ(validate(p, 400.0, kMass, kG), "");
  const std::string e = validate(p, 600.0, kMass, kG);
  ASSERT_NE(e, "");
  EXPECT_NE(e.find("backward"), std::string::npos) << e;
  EXPECT_NE(e.find("0.1370"), std::string::npos) << e;
}

TEST(ZmpLimit, BadValuesRejected) {
  ZmpLimitParameters p;
  p.backward.front_margin = -0.1;
  EXPECT_NE(validate(p, 100.0, kMass, kG), "");
  p = {};
  p.forward.limit = std::nan("");
  EXPECT_NE(validate(p, 100.0, kMass, kG), "");
  EXPECT_NE(validate(ZmpLimitParameters{}, 100.0, 0.0, kG), "");
}

TEST(ZmpLimit, SteppingDirectionInTheSupportSoleFrame) {
  const Eigen::Vector2d s(1.0, 2.0);
  EXPECT_EQ(steppingDirection(s, 0.0, s + Eigen::Vector2d(0.3, -0.2)), SteppingDirection::kForward);
  EXPECT_EQ(steppingDirection(s, 0.0, s + Eigen::Vector2d(-0.15, -0.2)), SteppingDirection::kBackward);
  EXPECT_EQ(steppingDirection(s, 0.0, s + Eigen::Vector2d(0.04, -0.25)), SteppingDirection::kSideways);
  // The sole turned 90 degrees left: world +y is its forward.
  EXPECT_EQ(steppingDirection(s, M_PI / 2, s + Eigen::Vector2d(0.2, 0.3)), SteppingDirection::kForward);
}

TEST(ZmpLimit, ShiftLimitedPerAxisOfTheSupportSole) {
  ZmpLimitParameters p;  // 0.04 ahead and behind, 0.03 sideways
  EXPECT_TRUE(limitZmpShift(Eigen::Vector2d(0.03, 0.01), 0.0, p).isApprox(Eigen::Vector2d(0.03, 0.01)));
  EXPECT_TRUE(limitZmpShift(Eigen::Vector2d(0.06, -0.05), 0.0, p).isApprox(Eigen::Vector2d(0.04, -0.03)));
  EXPECT_TRUE(limitZmpShift(Eigen::Vector2d(-0.06, 0.0), 0.0, p).isApprox(Eigen::Vector2d(-0.04, 0.0)));
  // Turned 90 degrees: world x is the sole's -y (sideways).
  EXPECT_TRUE(limitZmpShift(Eigen::Vector2d(0.06, 0.0), M_PI / 2, p).isApprox(Eigen::Vector2d(0.03, 0.0), 1e-12));
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
