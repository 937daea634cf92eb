#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/common/leg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace safe_locomotion {
namespace {

TEST(Angles, WrapAngleIntoMinusPiPi) {
  const struct { double in, out; } cases[] = {{0.0, 0.0}, {M_PI, M_PI}, {-M_PI, M_PI}, {3 * M_PI, M_PI},
                                               {2 * M_PI + 0.1, 0.1}, {-0.1 - 4 * M_PI, -0.1}};
  for (const auto& c : cases) EXPECT_NEAR(wrapAngle(c.in), c.out, 1e-12) << "wrapAngle(" << c.in << ")";
}

TEST(Angles, WrapAngleIsTheRemainderBitForBit) {
  // The fast path inside (-pi, pi] must give what std::remainder gives there, and NaN stays NaN.
  const auto reference = [](double a) {
    const double wrapped = std::remainder(a, 2.0 * M_PI);
    return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
  };
  std::vector<double> angles{std::nextafter(M_PI, 4.0), std::nextafter(-M_PI, 0.0), -M_PI, M_PI, 0.0, -0.0};
  for (int i = -4000; i <= 4000; ++i) angles.push_back(i * (M_PI / 1000.0));
  for (double a : angles) {
    ASSERT_EQ(wrapAngle(a), reference(a)) << a;
    ASSERT_EQ(std::signbit(wrapAngle(a)), std::signbit(reference(a))) << a;
  }
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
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

TEST(Angles, LevelFrameKeepsPositionAndYawOnly) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(0.3, -0.2, 0.1));
  p.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitY()));
  const Eigen::Isometry3d level = levelFrame(p);
  EXPECT_TRUE(level.translation().isApprox(p.translation(), 1e-12));
  EXPECT_NEAR(yawOf(level), 0.6, 1e-12);
  EXPECT_NEAR((level.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

// The estimate is the truth seen from a drifted odometry frame (turned 0.3 rad, shifted), except that
// each loaded sole's estimated heading is off by its leg's unseen twist: the transform follows the
// waist's heading, and the soles' middle lands where the truth has it.
TEST(Angles, MapFromOdomTakesTheHeadingFromTheWaist) {
  Eigen::Isometry3d odom_from_map = Eigen::Isometry3d::Identity();
  odom_from_map.translate(Eigen::Vector3d(0.5, -0.2, 0.03));
  odom_from_map.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const auto pose = [](double x, double y, double z, double yaw) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(Eigen::Vector3d(x, y, z));
    p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return p;
  };
  const Eigen::Isometry3d true_waist = pose(1.0, 2.0, 0.7, 0.5);
  const std::array<Eigen::Isometry3d, 2> true_soles{pose(1.1, 2.1, 0.0, 0.5), pose(0.9, 1.9, 0.0, 0.6)};
  std::array<Eigen::Isometry3d, 2> estimated_soles{odom_from_map * true_soles[0], odom_from_map * true_soles[1]};
  estimated_soles[0].rotate(Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitZ()));  // the legs' unseen twists
  estimated_soles[1].rotate(Eigen::AngleAxisd(0.003, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d map_from_odom = mapFromOdom(true_waist, true_soles, odom_from_map * true_waist, estimated_soles);
  EXPECT_TRUE(map_from_odom.isApprox(odom_from_map.inverse(), 1e-12));
  // Taken from the soles' headings instead, a point 3 m away would land 7.5 mm off.
  const Eigen::Isometry3d from_soles =
      midFootFrame(true_soles[0], true_soles[1]) * midFootFrame(estimated_soles[0], estimated_soles[1]).inverse();
  const Eigen::Vector3d far = odom_from_map * Eigen::Vector3d(4.0, 2.0, 0.0);
  EXPECT_NEAR((from_soles * far - map_from_odom * far).norm(), 0.0075, 0.0005);
}

TEST(Leg, OtherAndIndex) {
  EXPECT_EQ(otherLeg(Leg::kLeft), Leg::kRight);
  EXPECT_EQ(index(Leg::kRight), 1u);
  EXPECT_STREQ(toString(Leg::kLeft), "left");
}

}  // namespace
}  // namespace safe_locomotion
