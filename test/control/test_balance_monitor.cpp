// ZMP from 6-axis force/torque readings and the support polygon.
#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/support_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0, double roll = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return p;
}

// The reading of a sensor when the ground pushes the sole with `force` (world) at `point` (world).
sc::FootWrench pointForce(const Eigen::Isometry3d& sole, double sensor_height, const Eigen::Vector3d& point,
                          const Eigen::Vector3d& force) {
  sc::FootWrench w;
  w.sole_pose = sole;
  w.sensor_pose = sole * Eigen::Translation3d(0.0, 0.0, sensor_height);
  const Eigen::Matrix3d R = w.sensor_pose.linear();
  w.force = R.transpose() * force;
  w.torque = R.transpose() * (point - w.sensor_pose.translation()).cross(force);
  return w;
}

}  // namespace

TEST(BalanceMonitor, ZmpOfAKnownPointForce) {
  struct Case { const char* name; Eigen::Isometry3d sole; double h; Eigen::Vector2d offset; Eigen::Vector3d force; };
  const std::vector<Case> cases{
      {"pure Fz at the centre", pose(0.0, 0.1, 0.0), 0.1, {0.0, 0.0}, {0, 0, 600}},
      {"pure Fz ahead and inside", pose(0.0, 0.1, 0.0), 0.1, {0.03, -0.01}, {0, 0, 600}},
      {"with friction forces", pose(0.2, -0.1, 0.0), 0.1, {-0.05, 0.02}, {40, -25, 450}},
      {"yawed sole on a block", pose(0.3, 0.1, 0.08, 0.7), 0.06, {0.08, 0.04}, {-10, 30, 300}},
  };
  const sc::BalanceParameters p;
  for (const Case& c : cases) {
    const Eigen::Vector3d point = c.sole * Eigen::Vector3d(c.offset.x(), c.offset.y(), 0.0);
    const sc::FootZmp z = sc::footZmp(pointForce(c.sole, c.h, point, c.force), p);
    EXPECT_TRUE(z.contact) << c.name;
    EXPECT_LT((z.zmp - point).norm(), 1e-12) << c.name << ": got " << z.zmp.transpose();
    EXPECT_NEAR(z.normal_force, c.force.z(), 1e-9) << c.name;
  }
  // Textbook form for a level sensor: p_x = -tau_y / f_z, p_y = tau_x / f_z (h = 0).
  sc::FootWrench level;
  level.force << 0, 0, 500;
  level.torque << 10, -15, 0;
  const sc::FootZmp z = sc::footZmp(level, p);
  EXPECT_NEAR(z.zmp.x(), 0.03, 1e-12);
  EXPECT_NEAR(z.zmp.y(), 0.02, 1e-12);
}

TEST(BalanceMonitor, CombinedZmpIsForceWeightedAndNeedsContact) {
  const Eigen::Isometry3d left = pose(0.0, 0.1, 0.0), right = pose(0.0, -0.1, 0.0);
  const std::array<sc::FootWrench, 2> feet{pointForce(left, 0.1, {0.02, 0.1, 0}, {0, 0, 300}),
                                           pointForce(right, 0.1, {-0.01, -0.1, 0}, {0, 0, 500})};
  const sc::BalanceState s = sc::evaluateBalance(feet, {});
  ASSERT_TRUE(s.valid) << s.message;
  EXPECT_NEAR(s.zmp.x(), (300 * 0.02 - 500 * 0.01) / 800.0, 1e-12);
  EXPECT_NEAR(s.zmp.y(), (300 * 0.1 - 500 * 0.1) / 800.0, 1e-12);
  EXPECT_NEAR(s.total_normal_force, 800.0, 1e-9);
  // A foot below the contact threshold (50 N) counts for neither the ZMP nor the polygon.
  const std::array<sc::FootWrench, 2> lifted{pointForce(left, 0.1, {0.02, 0.1, 0}, {0, 0, 30}), feet[1]};
  const sc::BalanceState one = sc::evaluateBalance(lifted, {});
  ASSERT_TRUE(one.valid);
  EXPECT_FALSE(one.feet[0].contact);
  EXPECT_NEAR(one.zmp.x(), -0.01, 1e-12);
  EXPECT_NEAR(one.zmp.y(), -0.1, 1e-12);
  ASSERT_EQ(one.support_polygon.size(), 4u);
  // Inside the right sole (0.22 x 0.13): nearest edge is the side, 0.065 - 0 = 0.065 m away.
  EXPECT_NEAR(one.margin, 0.065, 1e-12);
  // Nobody in contact: invalid, with a reason; NaN input likewise.
  const std::array<sc::FootWrench, 2> air{pointForce(left, 0.1, {0, 0.1, 0}, {0, 0, 10}),
                                          pointForce(right, 0.1, {0, -0.1, 0}, {0, 0, 10})};
  EXPECT_FALSE(sc::evaluateBalance(air, {}).valid);
  std::array<sc::FootWrench, 2> broken = feet;
  broken[1].torque.x() = std::nan("");
  const sc::BalanceState bad = sc::evaluateBalance(broken, {});
  EXPECT_FALSE(bad.valid);
  EXPECT_FALSE(bad.message.empty());
}

TEST(SupportPolygon, TwoSolesSideBySide) {
  const Eigen::Vector2d size(0.22, 0.13);
  const std::array<sc::FootWrench, 2> feet{pointForce(pose(0, 0.1, 0), 0.1, {0, 0.1, 0}, {0, 0, 300}),
                                           pointForce(pose(0, -0.1, 0), 0.1, {0, -0.1, 0}, {0, 0, 300})};
  const sc::BalanceState s = sc::evaluateBalance(feet, {});
  ASSERT_TRUE(s.valid);
  ASSERT_EQ(s.support_polygon.size(), 4u);
  for (const Eigen::Vector2d& v : s.support_polygon) {
    EXPECT_NEAR(std::abs(v.x()), 0.11, 1e-12) << v.transpose();
    EXPECT_NEAR(std::abs(v.y()), 0.165, 1e-12) << v.transpose();
  }
  EXPECT_NEAR(s.margin, 0.11, 1e-12);  // ZMP at the centre: front and back edges are nearest
  struct Probe { Eigen::Vector2d p; double expected; };
  const std::vector<Probe> probes{{{0.0, 0.0}, 0.11},   {{0.1, 0.0}, 0.01},  {{0.0, 0.16}, 0.005},
                                  {{0.2, 0.0}, -0.09},  {{0.0, -0.3}, -0.135},
                                  {{0.21, 0.265}, -std::hypot(0.1, 0.1)}};
  for (const Probe& probe : probes)
    EXPECT_NEAR(sc::signedDistance(s.support_polygon, probe.p), probe.expected, 1e-12) << probe.p.transpose();
  // Counter-clockwise.
  double area = 0.0;
  for (std::size_t i = 0; i < s.support_polygon.size(); ++i) {
    const Eigen::Vector2d& a = s.support_polygon[i];
    const Eigen::Vector2d& b = s.support_polygon[(i + 1) % s.support_polygon.size()];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(area, 0.22 * 0.33, 1e-12);
  (void)size;
}

TEST(SupportPolygon, HullOfStaggeredYawedSolesAndDegenerateInput) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& c : sc::soleCorners(pose(0.0, 0.1, 0.0, 0.3), {0.22, 0.13})) points.push_back(c);
  for (const auto& c : sc::soleCorners(pose(0.2, -0.1, 0.0), {0.22, 0.13})) points.push_back(c);
  points.push_back({0.05, 0.0});  // interior point
  points.push_back(points[0]);    // duplicate
  const std::vector<Eigen::Vector2d> hull = sc::convexHull(points);
  EXPECT_GE(hull.size(), 5u);
  EXPECT_LE(hull.size(), 8u);
  for (const Eigen::Vector2d& p : points) EXPECT_GE(sc::signedDistance(hull, p), -1e-12) << p.transpose();
  // Collinear points: a segment; a point off it has negative distance.
  const std::vector<Eigen::Vector2d> line = sc::convexHull({{0, 0}, {1, 0}, {0.5, 0}});
  EXPECT_EQ(line.size(), 2u);
  EXPECT_NEAR(sc::signedDistance(line, {0.5, 0.2}), -0.2, 1e-12);
  EXPECT_TRUE(std::isinf(sc::signedDistance({}, {0, 0})));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
