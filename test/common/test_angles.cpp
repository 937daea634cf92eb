#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/common/leg.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion {
namespace {

TEST(Angles, WrapAngleIntoMinusPiPi) {
  const struct { double in, out; } cases[] = {{0.0, 0.0}, {M_PI, M_PI}, {-M_PI, M_PI}, {3 * M_PI, M_PI},
                                               {2 * M_PI + 0.1, 0.1}, {-0.1 - 4 * M_PI, -0.1}};
  for (const auto& c : cases) EXPECT_NEAR(wrapAngle(c.in), c.out, 1e-12) << "wrapAngle(" << c.in << ")";
}

TEST(Angles, YawMeanAndValidity) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(yawOf(p), 0.7, 1e-12);
  EXPECT_NEAR(meanYaw(M_PI - 0.1, -M_PI + 0.1), M_PI, 1e-12);
  EXPECT_TRUE(isValidPose(p));
  Eigen::Isometry3d bad = p;
  bad.linear() *= 2.0;
  EXPECT_FALSE(isValidPose(bad));
  bad.matrix()(0, 3) = std::nan("");
  EXPECT_FALSE(isValidPose(bad));
}

TEST(Angles, WithYawKeepsTheTilt) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Matrix3d w = withYaw(r, -1.2);
  EXPECT_NEAR(yawOf(w), -1.2, 1e-12);
  EXPECT_NEAR((w * Eigen::Vector3d::UnitZ()).z(), (r * Eigen::Vector3d::UnitZ()).z(), 1e-12);
}

TEST(Leg, OtherAndIndex) {
  EXPECT_EQ(otherLeg(Leg::kLeft), Leg::kRight);
  EXPECT_EQ(index(Leg::kRight), 1u);
  EXPECT_STREQ(toString(Leg::kLeft), "left");
}

}  // namespace
}  // namespace safe_locomotion
