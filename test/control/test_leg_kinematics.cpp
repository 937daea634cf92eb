// Leg forward / inverse kinematics: round trips over the workspace, unreachable poses, joint limits.
#include "safe_locomotion/control/leg_geometry.hpp"
#include "safe_locomotion/control/leg_joint_trig.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct PoseError { double position, angle; };

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return {(a.translation() - b.translation()).norm(),
          Eigen::Quaterniond(a.linear()).angularDistance(Eigen::Quaterniond(b.linear()))};
}

Eigen::Isometry3d pose(double x, double y, double z, double roll = 0.0, double pitch = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  return p;
}

std::string describe(const sc::LegJoints& q) {
  std::ostringstream s;
  s << "q = (" << q.transpose() << ")";
  return s.str();
}

// Joint-space grid strictly inside the limits: every FK pose must come back with status ok.
void expectJointGridRoundTrips(const sc::LegGeometry& g) {
  int cases = 0;
  const double f[] = {0.1, 0.5, 0.9};
  for (double f0 : f) for (double f1 : f) for (double f2 : f) for (double f3 : {0.05, 0.3, 0.6})
  for (double f4 : f) for (double f5 : f) {
    sc::LegJoints q;
    const double fraction[] = {f0, f1, f2, f3, f4, f5};
    for (int i = 0; i < sc::kLegJoints; ++i) q(i) = g.lower(i) + fraction[i] * (g.upper(i) - g.lower(i));
    const Eigen::Isometry3d target = sc::legForwardKinematics(g, q);
    const sc::IkResult r = sc::solveLegIk(g, target);
    const PoseError e = poseError(sc::legForwardKinematics(g, r.joints), target);
    ++cases;
    ASSERT_EQ(r.status, sc::IkStatus::kOk) << describe(q) << ": " << r.message;
    EXPECT_LT(e.position, 1e-4) << describe(q);   // 0.1 mm
    EXPECT_LT(e.angle, 0.01 * kDeg) << describe(q);  // 0.01 degree
    EXPECT_LT((r.joints - q).cwiseAbs().maxCoeff(), 1e-6) << describe(q) << " got " << describe(r.joints);
  }
  EXPECT_EQ(cases, 729);
}

// Cartesian grid of sole poses below the hip: IK(pose) is ok and FK(IK(pose)) matches.
void expectCartesianGridRoundTrips(const sc::LegGeometry& g, double nominal_height) {
  const double side = g.side == sc::Leg::kLeft ? 1.0 : -1.0;
  const Eigen::Vector3d hip = g.hip_offset + g.hip_yaw_to_roll + g.hip_roll_to_pitch;
  int ok = 0, total = 0;
  for (double dx : {-0.1, -0.05, 0.0, 0.1, 0.2})
  for (double dy : {-0.03, 0.0, 0.05, 0.1})
  for (double dz : {-0.05, -0.025, 0.0, 0.025})
  for (double yaw : {-0.3, 0.0, 0.3})
  for (double tilt : {-0.1, 0.0, 0.1}) {
    const Eigen::Isometry3d target = pose(hip.x() + dx, hip.y() + side * dy, hip.z() - nominal_height + dz,
                                          side * tilt, tilt, side * yaw);
    const sc::IkResult r = sc::solveLegIk(g, target);
    ++total;
    ASSERT_EQ(r.status, sc::IkStatus::kOk) << "dx=" << dx << " dy=" << dy << " dz=" << dz << " yaw=" << yaw
                                           << " tilt=" << tilt << ": " << r.message;
    const PoseError e = poseError(sc::legForwardKinematics(g, r.joints), target);
    EXPECT_LT(e.position, 1e-4) << "dx=" << dx << " dy=" << dy << " dz=" << dz;
    EXPECT_LT(e.angle, 0.01 * kDeg) << "dx=" << dx << " dy=" << dy << " dz=" << dz;
    EXPECT_NEAR(r.position_error, e.position, 1e-12);
    ++ok;
  }
  EXPECT_EQ(ok, total);
}

}  // namespace

TEST(LegKinematics, ForwardKinematicsOfTheStraightLeg) {
  for (sc::Leg side : {sc::Leg::kLeft, sc::Leg::kRight}) {
    const sc::LegGeometry g = sc::defaultLegGeometry(side);
    const Eigen::Isometry3d sole = sc::legForwardKinematics(g, sc::LegJoints::Zero());
    const double y = side == sc::Leg::kLeft ? 0.08 : -0.08;
    EXPECT_LT((sole.translation() - Eigen::Vector3d(0.0, y, -0.68)).norm(), 1e-12);
    EXPECT_TRUE(sole.linear().isIdentity(1e-12));
    // Knee bent by 90 degrees with the thigh level: ankle below the knee, 0.3 m ahead of the hip.
    sc::LegJoints q = sc::LegJoints::Zero();
    q(2) = -M_PI / 2;
    q(3) = M_PI / 2;
    const Eigen::Vector3d bent = sc::legForwardKinematics(g, q).translation();
    EXPECT_LT((bent - Eigen::Vector3d(0.3, y, -0.38)).norm(), 1e-12) << bent.transpose();
  }
}

TEST(LegKinematics, JacobianMatchesFiniteDifferences) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kLeft);
  sc::LegJoints q;
  q << 0.2, 0.1, -0.5, 0.9, -0.4, -0.05;
  const Eigen::Matrix<double, 6, 6> J = sc::legJacobian(g, q);
  const Eigen::Isometry3d T = sc::legForwardKinematics(g, q);
  const double h = 1e-7;
  for (int i = 0; i < sc::kLegJoints; ++i) {
    sc::LegJoints qh = q;
    qh(i) += h;
    const Eigen::Isometry3d Th = sc::legForwardKinematics(g, qh);
    const Eigen::Vector3d v = (Th.translation() - T.translation()) / h;
    const Eigen::AngleAxisd w(Th.linear() * T.linear().transpose());
    EXPECT_LT((v - J.block<3, 1>(0, i)).norm(), 1e-5) << "joint " << i;
    EXPECT_LT((w.axis() * w.angle() / h - J.block<3, 1>(3, i)).norm(), 1e-5) << "joint " << i;
  }
}

TEST(LegKinematics, AnalyticSolutionIsExactForTheStandardLeg) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kRight);
  sc::LegJoints q;
  q << -0.3, -0.2, -0.6, 1.1, -0.5, 0.15;
  const Eigen::Isometry3d target = sc::legForwardKinematics(g, q);
  const sc::LegJoints analytic = sc::analyticLegIk(g, target);
  EXPECT_LT((analytic - q).cwiseAbs().maxCoeff(), 1e-9) << describe(analytic);
}

TEST(LegKinematics, RoundTripOverTheJointSpaceGrid) {
  for (sc::Leg side : {sc::Leg::kLeft, sc::Leg::kRight}) expectJointGridRoundTrips(sc::defaultLegGeometry(side));
}

TEST(LegKinematics, RoundTripOverTheCartesianWorkspace) {
  for (sc::Leg side : {sc::Leg::kLeft, sc::Leg::kRight})
    expectCartesianGridRoundTrips(sc::defaultLegGeometry(side), 0.54);
}

TEST(LegKinematics, SeedIsUsedWhenCloser) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kLeft);
  sc::LegJoints q;
  q << 0.1, 0.05, -0.4, 0.8, -0.4, -0.05;
  const sc::IkResult r = sc::solveLegIk(g, sc::legForwardKinematics(g, q), {}, &q);
  EXPECT_EQ(r.status, sc::IkStatus::kOk);
  EXPECT_LT((r.joints - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LegKinematics, UnreachableAndLimitViolatingPosesAreReportedNotClamped) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kLeft);
  struct Case { const char* name; Eigen::Isometry3d target; sc::IkStatus expected; int limit_joint; double min_miss; };
  const std::vector<Case> cases{
      {"too far below", pose(0.0, 0.08, -0.80), sc::IkStatus::kUnreachable, -1, 0.1},
      {"too far ahead", pose(0.7, 0.08, -0.3), sc::IkStatus::kUnreachable, -1, 0.05},
      {"too far sideways", pose(0.0, 0.75, -0.3), sc::IkStatus::kUnreachable, -1, 0.05},
      {"too high: knee beyond 2.5 rad", pose(0.0, 0.08, -0.15), sc::IkStatus::kJointLimit, 3, 0.0},
      {"above the waist", pose(0.0, 0.08, 0.3), sc::IkStatus::kJointLimit, -2, 0.0},
      {"hip yaw beyond 0.8 rad", pose(0.0, 0.08, -0.6, 0.0, 0.0, 1.0), sc::IkStatus::kJointLimit, 0, 0.0},
      {"ankle roll beyond 0.6 rad", pose(0.0, 0.08, -0.6, 0.8, 0.0, 0.0), sc::IkStatus::kJointLimit, 5, 0.0},
      {"reachable, nearly straight leg", pose(0.05, 0.08, -0.6, 0.0, 0.0, 0.0), sc::IkStatus::kOk, -1, 0.0},
  };
  for (const Case& c : cases) {
    const sc::IkResult r = sc::solveLegIk(g, c.target);
    EXPECT_EQ(r.status, c.expected) << c.name << ": " << sc::toString(r.status) << " " << r.message;
    EXPECT_TRUE(r.joints.allFinite()) << c.name;
    if (c.expected == sc::IkStatus::kUnreachable) {
      EXPECT_GT(r.position_error, c.min_miss) << c.name;
      EXPECT_FALSE(r.message.empty()) << c.name;
      // The reported residual is the true one of the returned joints (nothing hidden by clamping).
      EXPECT_NEAR(poseError(sc::legForwardKinematics(g, r.joints), c.target).position, r.position_error, 1e-12);
    }
    if (c.expected == sc::IkStatus::kJointLimit) {
      if (c.limit_joint >= 0) {
        EXPECT_EQ(r.limit_joint, c.limit_joint) << c.name << ": " << r.message;
      }
      ASSERT_GE(r.limit_joint, 0) << c.name;
      const int j = r.limit_joint;
      EXPECT_TRUE(r.joints(j) < g.lower(j) || r.joints(j) > g.upper(j)) << c.name << " (unclamped)";
      // The pose itself is reached: only the limit is the problem.
      EXPECT_LT(r.position_error, 1e-6) << c.name;
    }
  }
}

TEST(LegKinematics, InvalidInputIsRejected) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kLeft);
  Eigen::Isometry3d nan_pose = pose(0.0, 0.08, -0.6);
  nan_pose.translation().z() = std::nan("");
  Eigen::Isometry3d scaled = pose(0.0, 0.08, -0.6);
  scaled.linear() *= 1.1;
  sc::LegGeometry zero_thigh = g;
  zero_thigh.thigh.setZero();
  sc::LegGeometry crossed_limits = g;
  crossed_limits.lower(3) = 1.0;
  crossed_limits.upper(3) = 0.0;
  sc::LegJoints seed = sc::LegJoints::Zero();
  seed(2) = std::nan("");
  EXPECT_EQ(sc::solveLegIk(g, nan_pose).status, sc::IkStatus::kInvalidInput);
  EXPECT_EQ(sc::solveLegIk(g, scaled).status, sc::IkStatus::kInvalidInput);
  EXPECT_EQ(sc::solveLegIk(zero_thigh, pose(0.0, 0.08, -0.6)).status, sc::IkStatus::kInvalidInput);
  EXPECT_EQ(sc::solveLegIk(crossed_limits, pose(0.0, 0.08, -0.6)).status, sc::IkStatus::kInvalidInput);
  EXPECT_EQ(sc::solveLegIk(g, pose(0.0, 0.08, -0.6), {}, &seed).status, sc::IkStatus::kInvalidInput);
}

TEST(LegKinematics, WorldFrameConvenienceMatchesTheWaistFrame) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kRight);
  const Eigen::Isometry3d waist = pose(1.0, 2.0, 0.7, 0.0, 0.0, 0.7);
  const Eigen::Isometry3d sole_in_waist = pose(0.05, -0.1, -0.58, 0.0, 0.05, -0.1);
  const sc::IkResult world = sc::solveLegIkWorld(g, waist, waist * sole_in_waist);
  const sc::IkResult local = sc::solveLegIk(g, sole_in_waist);
  ASSERT_EQ(world.status, sc::IkStatus::kOk) << world.message;
  EXPECT_LT((world.joints - local.joints).cwiseAbs().maxCoeff(), 1e-9);
}

// The chain as it was computed before the unit-axis rotations: Eigen's AngleAxis turn at every joint.
sc::LegChainPose referenceChainPose(const sc::LegGeometry& g, const sc::LegJoints& q) {
  const std::array<Eigen::Vector3d, 7> offset{g.hip_offset, g.hip_yaw_to_roll, g.hip_roll_to_pitch, g.thigh,
                                              g.shank,      g.ankle_pitch_to_roll, g.ankle_to_sole};
  const std::array<Eigen::Vector3d, 6> axis{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  sc::LegChainPose pose;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < 6; ++i) {
    frame.translate(offset[i]);
    pose.joint_position[i] = frame.translation();
    pose.joint_axis[i] = frame.linear() * axis[i];
    frame.rotate(Eigen::AngleAxisd(q(static_cast<Eigen::Index>(i)), axis[i]));
  }
  frame.translate(offset[6]);
  pose.sole = frame;
  return pose;
}

TEST(LegKinematics, ChainPoseHasTheSameNumbersAsEigensAngleAxisTurns) {
  const sc::LegGeometry g = sc::defaultLegGeometry(sc::Leg::kRight);
  std::srand(3);
  for (int trial = 0; trial < 500; ++trial) {
    const sc::LegJoints q = 3.1 * sc::LegJoints::Random();  // cos < 0.5 too, where (1 - c) + c rounds
    const sc::LegChainPose expected = referenceChainPose(g, q);
    const sc::LegChainPose got = sc::legChainPose(g, q);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(got.sole.matrix()(r, c), expected.sole.matrix()(r, c)) << describe(q);
    for (std::size_t i = 0; i < 6; ++i) {
      ASSERT_EQ(got.joint_position[i], expected.joint_position[i]) << describe(q);
      ASSERT_EQ(got.joint_axis[i], expected.joint_axis[i]) << describe(q);
    }
  }
}

TEST(LegKinematics, RememberedSolesBelongToTheirLegAndJoints) {
  // Both legs, a leg with one offset changed by an ulp, and joints repeated, changed by an ulp and
  // asked again after more than the remembered number of others: every answer is the chain's.
  const sc::LegGeometry left = sc::defaultLegGeometry(sc::Leg::kLeft);
  const sc::LegGeometry right = sc::defaultLegGeometry(sc::Leg::kRight);
  sc::LegGeometry shifted = left;
  shifted.shank.z() = std::nextafter(shifted.shank.z(), 0.0);
  std::srand(5);
  std::vector<sc::LegJoints> asked;
  for (int trial = 0; trial < 300; ++trial) {
    sc::LegJoints q = 1.5 * sc::LegJoints::Random();
    if (trial % 3 == 1) q = asked.back();
    const std::size_t back = static_cast<std::size_t>(trial % 11);  // up to 10 questions ago
    if (trial % 7 == 2 && asked.size() > back) q = asked[asked.size() - 1 - back];
    if (trial % 5 == 3) q(4) = std::nextafter(asked.back()(4), 10.0);
    for (const sc::LegGeometry* g : std::array<const sc::LegGeometry*, 3>{&left, &right, &shifted}) {
      const Eigen::Isometry3d expected = sc::legChainPose(*g, q).sole;
      const Eigen::Isometry3d got = sc::legForwardKinematics(*g, q);
      ASSERT_TRUE((got.matrix().array() == expected.matrix().array()).all()) << trial << ": " << describe(q);
    }
    asked.push_back(q);
  }
}

TEST(LegKinematics, JointTrigIsStdSinAndCosOfTheAskedAngles) {
  // Angles repeated, changed by an ulp and asked again after more than the remembered number.
  std::srand(9);
  std::vector<sc::LegJoints> asked;
  for (int trial = 0; trial < 300; ++trial) {
    sc::LegJoints q = 3.2 * sc::LegJoints::Random();
    const std::size_t back = static_cast<std::size_t>(trial % 13);
    if (trial % 3 == 1 && asked.size() > back) q = asked[asked.size() - 1 - back];
    if (trial % 5 == 3) q(trial % 6) = std::nextafter(asked.back()(trial % 6), -10.0);
    const sc::LegJointTrig trig = sc::legJointTrig(q);
    for (int i = 0; i < sc::kLegJoints; ++i) {
      ASSERT_EQ(trig.sin[static_cast<std::size_t>(i)], std::sin(q(i))) << trial << ": " << describe(q);
      ASSERT_EQ(trig.cos[static_cast<std::size_t>(i)], std::cos(q(i))) << trial << ": " << describe(q);
    }
    asked.push_back(q);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
