// Eq. 1 (COG shift for a reference force on the swing sole), in x and y, and the quasi-static
// moment balance it is built on: with the shifted COG the support sole's CoP stays at its origin.
#include "safe_locomotion/control/cog_shift.hpp"

#include <gtest/gtest.h>

namespace safe_locomotion::control {
namespace {

constexpr double kMass = 67.0, kG = 9.80665;

TEST(CogShift, IsEquationOne) {
  const Eigen::Vector2d cog(0.0, 0.1), swing(0.3, -0.1);
  const double f = 100.0, w = kMass * kG;
  const Eigen::Vector2d expected = (cog * (w - f) + swing * f) / w;
  EXPECT_TRUE(shiftedCog(cog, swing, f, kMass, kG).isApprox(expected, 1e-12));
  // 100 N at 0.30 m ahead: 30 / 657 = 45.7 mm toward the swing sole, 30.4 mm sideways.
  const Eigen::Vector2d d = cogShift(cog, swing, f, kMass, kG);
  EXPECT_NEAR(d.x(), 0.3 * f / w, 1e-12);
  EXPECT_NEAR(d.y(), -0.2 * f / w, 1e-12);
  EXPECT_TRUE(cogShift(cog, swing, 0.0, kMass, kG).isZero());
}

TEST(CogShift, KeepsTheSupportCentreOfPressureAtItsOrigin) {
  const Eigen::Vector2d origin(0.05, 0.1);
  for (const Eigen::Vector2d& swing : {Eigen::Vector2d(0.35, -0.1), Eigen::Vector2d(-0.1, 0.1), Eigen::Vector2d(0.05, -0.15)}) {
    for (double f : {10.0, 50.0, 150.0}) {
      const Eigen::Vector2d cog = shiftedCog(origin, swing, f, kMass, kG);
      EXPECT_TRUE(supportCentreOfPressure(cog, swing, f, kMass, kG).isApprox(origin, 1e-12))
          << "swing " << swing.transpose() << ", f " << f;
      // Without the shift the support CoP moves away from the swing sole by f x_s / (M g - f).
      const Eigen::Vector2d unshifted = supportCentreOfPressure(origin, swing, f, kMass, kG);
      EXPECT_NEAR((unshifted - origin).norm(), f * (swing - origin).norm() / (kMass * kG - f), 1e-12);
    }
  }
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
