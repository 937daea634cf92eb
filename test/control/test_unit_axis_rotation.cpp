// rotateAboutUnitAxis against Eigen's AngleAxis product, entry for entry.
#include "safe_locomotion/control/unit_axis_rotation.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace sc = safe_locomotion::control;

TEST(UnitAxisRotation, SameNumbersAsTheAngleAxisProduct) {
  std::srand(5);
  for (int k = 0; k < 3; ++k) {
    for (int trial = 0; trial < 2000; ++trial) {
      const double angle = 3.2 * Eigen::Matrix<double, 1, 1>::Random()(0);
      const Eigen::Matrix3d start =
          Eigen::AngleAxisd(3.0, Eigen::Vector3d::Random().normalized()).toRotationMatrix();
      const Eigen::Matrix3d expected = start * Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(k)).toRotationMatrix();
      Eigen::Matrix3d got = start;
      sc::rotateAboutUnitAxis(got, k, angle);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(got(r, c), expected(r, c)) << "axis " << k << " angle " << angle;
    }
  }
}

TEST(UnitAxisRotation, RecognisesOnlyExactUnitAxes) {
  EXPECT_EQ(sc::unitAxisIndex(Eigen::Vector3d::UnitX()), 0);
  EXPECT_EQ(sc::unitAxisIndex(Eigen::Vector3d::UnitY()), 1);
  EXPECT_EQ(sc::unitAxisIndex(Eigen::Vector3d::UnitZ()), 2);
  EXPECT_EQ(sc::unitAxisIndex(-Eigen::Vector3d::UnitZ()), -1);
  EXPECT_EQ(sc::unitAxisIndex(Eigen::Vector3d(1.0, 1e-12, 0.0)), -1);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
