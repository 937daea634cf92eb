// Stance mode: bounded-speed tracking of a COG target and a swing-sole pose.
#include "safe_locomotion/control/stance_mode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0, double pitch = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, z;
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())).toRotationMatrix();
  return pose;
}

sc::BodyTarget standing() {
  sc::BodyTarget b;
  b.cog << 0.0, 0.0, 0.72;
  b.sole = {sole(0, 0.1), sole(0, -0.1)};
  return b;
}

double angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::Quaterniond(a.linear()).angularDistance(Eigen::Quaterniond(b.linear()));
}

}  // namespace

TEST(StanceMode, TracksTargetsWithinTheSpeedBoundsAndConverges) {
  struct Case { const char* name; Eigen::Vector3d cog; sc::Leg swing; Eigen::Isometry3d target; double v, w; };
  const std::vector<Case> cases{
      {"COG onto left, lift right 5 cm", {0.0, 0.1, 0.72}, sc::Leg::kRight, sole(0.0, -0.1, 0.05), 0.05, 0.2},
      {"reach forward onto a block", {0.02, -0.09, 0.70}, sc::Leg::kLeft, sole(0.25, 0.1, 0.1, 0.2), 0.1, 0.5},
      {"default speeds (0)", {0.0, -0.1, 0.72}, sc::Leg::kLeft, sole(0.05, 0.12, 0.04, -0.1, 0.05), 0.0, 0.0},
  };
  sc::StanceParameters p;
  p.dt = 0.002;
  for (const Case& c : cases) {
    sc::StanceMode mode(p);
    ASSERT_EQ(mode.start(standing()), "") << c.name;
    sc::StanceTarget target;
    target.cog = c.cog;
    target.swing_leg = c.swing;
    target.swing_sole = c.target;
    target.max_linear_velocity = c.v;
    target.max_angular_velocity = c.w;
    ASSERT_EQ(mode.command(target), "") << c.name;
    const double v = c.v > 0 ? c.v : p.max_linear_velocity;
    const double w = c.w > 0 ? c.w : p.max_angular_velocity;
    const std::size_t swing = sc::index(c.swing), support = sc::index(sc::otherLeg(c.swing));
    const Eigen::Isometry3d support_start = mode.current().sole[support];
    const Eigen::Isometry3d swing_start = mode.current().sole[swing];
    // Expected duration: the slowest of the three motions at full speed.
    const double expected = std::max({(c.cog - standing().cog).norm() / v,
                                      (c.target.translation() - swing_start.translation()).norm() / v,
                                      angle(c.target, swing_start) / w});
    int ticks = 0;
    sc::BodyTarget previous = mode.current();
    while (!mode.converged() && ticks < 100000) {
      const sc::BodyTarget& b = mode.step();
      ++ticks;
      EXPECT_LE((b.cog - previous.cog).norm(), v * p.dt * (1 + 1e-9)) << c.name << " tick " << ticks;
      EXPECT_LE((b.sole[swing].translation() - previous.sole[swing].translation()).norm(), v * p.dt * (1 + 1e-9))
          << c.name << " tick " << ticks;
      EXPECT_LE(angle(b.sole[swing], previous.sole[swing]), w * p.dt * (1 + 1e-6)) << c.name << " tick " << ticks;
      EXPECT_LT((b.sole[support].matrix() - support_start.matrix()).norm(), 1e-15) << c.name << " support moved";
      EXPECT_FALSE(b.support[swing]) << c.name;
      EXPECT_TRUE(b.support[support]) << c.name;
      previous = b;
    }
    ASSERT_TRUE(mode.converged()) << c.name;
    EXPECT_NEAR(ticks * p.dt, expected, 2 * p.dt) << c.name;
    // converged() allows the tolerance; one more tick lands exactly on the targets and stays there.
    for (int k = 0; k < 3; ++k) mode.step();
    EXPECT_LT((mode.current().cog - c.cog).norm(), 1e-12) << c.name;
    EXPECT_LT((mode.current().sole[swing].translation() - c.target.translation()).norm(), 1e-12) << c.name;
    EXPECT_LT(angle(mode.current().sole[swing], c.target), 1e-9) << c.name;
    // Quasi-static: the reference ZMP is the COG's ground projection.
    EXPECT_LT((mode.current().zmp_reference.head<2>() - c.cog.head<2>()).norm(), 1e-12) << c.name;
  }
}

TEST(StanceMode, BadCommandsAreRejectedAndKeepThePreviousTarget) {
  sc::StanceMode mode{sc::StanceParameters{}};
  sc::StanceTarget ok;
  ok.cog << 0.0, 0.05, 0.72;
  EXPECT_NE(mode.command(ok), "");  // not started
  ASSERT_EQ(mode.start(standing()), "");
  ASSERT_EQ(mode.command(ok), "");
  sc::StanceTarget nan_cog = ok;
  nan_cog.cog.x() = std::nan("");
  sc::StanceTarget far_cog = ok;
  far_cog.cog.x() = 2.0;
  sc::StanceTarget negative_speed = ok;
  negative_speed.max_linear_velocity = -0.1;
  // Speed bounds far above quasi-static (1e300 m/s jumped to the target in one tick), and NaN.
  sc::StanceTarget fast = ok;
  fast.max_linear_velocity = 1e300;
  sc::StanceTarget just_too_fast = ok;
  just_too_fast.max_linear_velocity = sc::kMaxStanceLinearVelocity * 1.001;
  sc::StanceTarget spinning = ok;
  spinning.max_angular_velocity = 2.0 * sc::kMaxStanceAngularVelocity;
  sc::StanceTarget nan_speed = ok;
  nan_speed.max_angular_velocity = std::nan("");
  sc::StanceTarget high_cog = ok;  // was taken: the stance mode never converged
  high_cog.cog.z() = 1e300;
  sc::StanceTarget low_cog = ok;
  low_cog.cog.z() = mode.current().cog.z() - sc::kMaxStanceCogHeightChange - 0.001;
  sc::StanceTarget far_sole = ok;
  far_sole.swing_leg = sc::Leg::kRight;
  far_sole.swing_sole = sole(1.5, -0.1);
  sc::StanceTarget bad_sole = ok;
  bad_sole.swing_leg = sc::Leg::kRight;
  bad_sole.swing_sole = sole(0.1, -0.1);
  bad_sole.swing_sole.linear() *= 2.0;
  for (const sc::StanceTarget* t :
       {&nan_cog, &far_cog, &negative_speed, &fast, &just_too_fast, &spinning, &nan_speed, &high_cog, &low_cog,
        &far_sole, &bad_sole}) {
    EXPECT_NE(mode.command(*t), "");
    EXPECT_EQ(mode.target().cog, ok.cog);
    EXPECT_FALSE(mode.target().swing_leg.has_value());
  }
  sc::BodyTarget broken = standing();
  broken.cog.z() = std::nan("");
  EXPECT_NE(mode.start(broken), "");
  EXPECT_TRUE(mode.started());
  sc::StanceParameters bad;
  bad.max_linear_velocity = 0.0;
  EXPECT_THROW(sc::StanceMode{bad}, std::invalid_argument);
}

TEST(StanceMode, SwingPassesThroughDoubleSupportBetweenLegs) {
  sc::StanceMode mode{sc::StanceParameters{}};
  ASSERT_EQ(mode.start(standing()), "");
  sc::StanceTarget lift_right;
  lift_right.cog << 0.0, 0.1, 0.72;
  lift_right.swing_leg = sc::Leg::kRight;
  lift_right.swing_sole = sole(0.0, -0.1, 0.05);
  ASSERT_EQ(mode.command(lift_right), "");
  sc::StanceTarget lift_left = lift_right;
  lift_left.cog << 0.0, -0.1, 0.72;
  lift_left.swing_leg = sc::Leg::kLeft;
  lift_left.swing_sole = sole(0.0, 0.1, 0.05);
  EXPECT_NE(mode.command(lift_left), "");
  EXPECT_EQ(*mode.target().swing_leg, sc::Leg::kRight);
  sc::StanceTarget both;
  both.cog = lift_right.cog;
  ASSERT_EQ(mode.command(both), "");
  EXPECT_EQ(mode.command(lift_left), "");
}

TEST(StanceMode, DoubleSupportHoldsBothSoles) {
  sc::StanceMode mode{sc::StanceParameters{}};
  ASSERT_EQ(mode.start(standing()), "");
  sc::StanceTarget t;
  t.cog << 0.03, -0.06, 0.70;
  ASSERT_EQ(mode.command(t), "");
  for (int k = 0; k < 1000; ++k) mode.step();
  EXPECT_TRUE(mode.converged());
  EXPECT_LT((mode.current().sole[0].matrix() - standing().sole[0].matrix()).norm(), 1e-15);
  EXPECT_LT((mode.current().sole[1].matrix() - standing().sole[1].matrix()).norm(), 1e-15);
  EXPECT_TRUE(mode.current().support[0] && mode.current().support[1]);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
