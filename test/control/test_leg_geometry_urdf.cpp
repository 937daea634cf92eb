// LegGeometry from a URDF (urdfdom): the robot's own urdf/chidori.urdf and malformed variants.
// Runs in the package root (urdf/chidori.urdf relative).
#include "safe_locomotion/control/leg_geometry.hpp"
#include "safe_locomotion/control/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

const char* const kRobotUrdf = "urdf/chidori.urdf";

// A minimal leg: waist -> six joints -> sole, with fixed joints folded in.
std::string legUrdf(const std::string& knee_axis = "0 1 0", const std::string& knee_rpy = "0 0 0",
                    const std::string& knee_type = "revolute") {
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& xyz, const std::string& axis,
                  const std::string& rpy = "0 0 0") {
    std::string s = "<joint name='" + name + "' type='" + type + "'><parent link='" + parent + "'/><child link='" +
                    child + "'/><origin xyz='" + xyz + "' rpy='" + rpy + "'/>";
    if (type != "fixed") s += "<axis xyz='" + axis + "'/><limit lower='-1' upper='2' effort='10' velocity='1'/>";
    return s + "</joint>";
  };
  std::string s = "<robot name='leg'>";
  for (const char* link : {"waist", "a", "b", "c", "d", "e", "f", "ft", "l_sole"}) s += std::string("<link name='") + link + "'/>";
  s += joint("l_hip_yaw_joint", "revolute", "waist", "a", "0.01 0.09 -0.05", "0 0 1");
  s += joint("l_hip_roll_joint", "revolute", "a", "b", "0 0 -0.03", "1 0 0");
  s += joint("l_hip_pitch_joint", "revolute", "b", "c", "0 0 0", "0 1 0");
  s += joint("l_knee_joint", knee_type, "c", "d", "0 0 -0.32", knee_axis, knee_rpy);
  s += joint("l_ankle_pitch_joint", "revolute", "d", "e", "0 0 -0.31", "0 1 0");
  s += joint("l_ankle_roll_joint", "revolute", "e", "f", "0 0 0", "1 0 0");
  s += joint("l_ft_joint", "fixed", "f", "ft", "0 0 -0.04", "");
  s += joint("l_sole_joint", "fixed", "ft", "l_sole", "0.02 0 -0.05", "");
  return s + "</robot>";
}

}  // namespace

TEST(LegGeometryUrdf, ReadsOffsetsAxesAndLimitsOfAHandWrittenLeg) {
  const sc::LegGeometry g = sc::legGeometryFromUrdfString(legUrdf(), sc::Leg::kLeft);
  EXPECT_LT((g.hip_offset - Eigen::Vector3d(0.01, 0.09, -0.05)).norm(), 1e-12);
  EXPECT_LT((g.hip_yaw_to_roll - Eigen::Vector3d(0, 0, -0.03)).norm(), 1e-12);
  EXPECT_LT((g.thigh - Eigen::Vector3d(0, 0, -0.32)).norm(), 1e-12);
  EXPECT_LT((g.shank - Eigen::Vector3d(0, 0, -0.31)).norm(), 1e-12);
  EXPECT_LT((g.ankle_to_sole - Eigen::Vector3d(0.02, 0, -0.09)).norm(), 1e-12);  // two fixed joints folded
  EXPECT_EQ(g.joint_names[3], "l_knee_joint");
  for (int i = 0; i < sc::kLegJoints; ++i) {
    EXPECT_EQ(g.lower(i), -1.0) << i;
    EXPECT_EQ(g.upper(i), 2.0) << i;
  }
}

TEST(LegGeometryUrdf, MalformedLegsAreRejectedWithAReason) {
  struct Case { const char* name; std::string xml; sc::Leg side; };
  const std::vector<Case> cases{
      {"not XML", "<robot", sc::Leg::kLeft},
      {"no right sole", legUrdf(), sc::Leg::kRight},
      {"knee axis x", legUrdf("1 0 0"), sc::Leg::kLeft},
      {"rotated knee origin", legUrdf("0 1 0", "0 0.3 0"), sc::Leg::kLeft},
      {"continuous knee", legUrdf("0 1 0", "0 0 0", "continuous"), sc::Leg::kLeft},
      {"prismatic knee", legUrdf("0 1 0", "0 0 0", "prismatic"), sc::Leg::kLeft},
  };
  for (const Case& c : cases) {
    try {
      sc::legGeometryFromUrdfString(c.xml, c.side);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const sc::LegGeometryError& e) {
      EXPECT_NE(std::string(e.what()).find("legGeometryFromUrdf"), std::string::npos) << c.name;
    }
  }
  EXPECT_THROW(sc::legGeometryFromUrdf("no/such/file.urdf", sc::Leg::kLeft), sc::LegGeometryError);
}

TEST(LegGeometryUrdf, RobotUrdfGivesMirroredLegsThatRoundTrip) {
  const sc::LegGeometry left = sc::legGeometryFromUrdf(kRobotUrdf, sc::Leg::kLeft);
  const sc::LegGeometry right = sc::legGeometryFromUrdf(kRobotUrdf, sc::Leg::kRight);
  EXPECT_GT(left.hip_offset.y(), 0.0);
  EXPECT_NEAR(left.hip_offset.y(), -right.hip_offset.y(), 1e-9);
  EXPECT_NEAR(left.thigh.norm(), right.thigh.norm(), 1e-9);
  EXPECT_NEAR(left.shank.norm(), right.shank.norm(), 1e-9);
  EXPECT_EQ(left.joint_names[0].substr(0, 2), "l_");
  EXPECT_EQ(right.joint_names[0].substr(0, 2), "r_");
  for (const sc::LegGeometry* g : {&left, &right}) {
    // Straight leg: the sole hangs below the hip by the sum of the link lengths.
    const Eigen::Isometry3d straight = sc::legForwardKinematics(*g, sc::LegJoints::Zero());
    const double length = -(g->hip_offset + g->hip_yaw_to_roll + g->hip_roll_to_pitch + g->thigh + g->shank +
                            g->ankle_pitch_to_roll + g->ankle_to_sole).z();
    EXPECT_NEAR(-straight.translation().z(), length, 1e-12);
    EXPECT_GT(length, 0.4);
    // IK round trip on a grid of knee-bent poses within the limits.
    int checked = 0;
    for (double knee : {0.3, 0.8, 1.4})
    for (double hip_pitch_share : {0.3, 0.5, 0.7})
    for (double yaw : {-0.3, 0.0, 0.3})
    for (double roll : {-0.1, 0.0, 0.1}) {
      sc::LegJoints q;
      q << yaw, roll, -hip_pitch_share * knee, knee, -(1.0 - hip_pitch_share) * knee, -roll;
      bool inside = true;
      for (int i = 0; i < sc::kLegJoints; ++i) inside = inside && q(i) >= g->lower(i) && q(i) <= g->upper(i);
      if (!inside) continue;
      const Eigen::Isometry3d target = sc::legForwardKinematics(*g, q);
      const sc::IkResult r = sc::solveLegIk(*g, target);
      ASSERT_EQ(r.status, sc::IkStatus::kOk) << r.message;
      const Eigen::Isometry3d reached = sc::legForwardKinematics(*g, r.joints);
      EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-4);
      EXPECT_LT(Eigen::Quaterniond(reached.linear()).angularDistance(Eigen::Quaterniond(target.linear())),
                0.01 * M_PI / 180.0);
      ++checked;
    }
    EXPECT_GT(checked, 40);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
