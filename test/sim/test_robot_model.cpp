// urdf/chidori.urdf read with urdfdom: the paper's CHIDORI (1.3 m, 67 kg), two 6-DoF legs, the
// frames the other modules rely on, REP 103 camera frames; bad URDFs are rejected.
#include "safe_locomotion/sim/robot_model.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

namespace safe_locomotion::sim {
namespace {

const RobotModel& chidori() {
  static const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  return model;
}

TEST(RobotModel, MassAndHeightAreThePapers) {
  EXPECT_NEAR(chidori().totalMass(), 67.0, 0.5);
  EXPECT_NEAR(chidori().height(), 1.3, 0.05);
}

TEST(RobotModel, TwoSixDofLegs) {
  const std::vector<std::string> expected{"hip_yaw_joint", "hip_roll_joint", "hip_pitch_joint",
                                          "knee_joint", "ankle_pitch_joint", "ankle_roll_joint"};
  ASSERT_EQ(chidori().dofNames().size(), 12u);
  for (const char* side : {"l_", "r_"}) {
    for (const std::string& joint : expected) {
      const int j = chidori().jointIndex(side + joint);
      ASSERT_GE(j, 0) << side << joint;
      const JointInfo& info = chidori().joints()[j];
      EXPECT_EQ(info.type, JointInfo::Type::kRevolute) << info.name;
      EXPECT_LT(info.lower, info.upper) << info.name;
      EXPECT_GE(info.effort, 100.0) << info.name << ": a 67 kg robot needs strong joints [N m]";
      EXPECT_GT(info.velocity, 1.0) << info.name;
    }
  }
}

TEST(RobotModel, FramesOtherModulesUse) {
  for (const char* frame : {"base_link", "waist", "torso", "head", "imu_link", "l_ankle_ft", "r_ankle_ft", "l_sole",
                            "r_sole", "camera_down_link", "camera_down_optical_frame", "camera_front_link",
                            "camera_front_optical_frame"}) {
    EXPECT_GE(chidori().linkIndex(frame), 0) << frame;
  }
  EXPECT_EQ(chidori().links()[0].name, "base_link");
}

TEST(RobotModel, StraightLegGeometry) {
  const auto fk = chidori().forwardKinematics(Eigen::VectorXd::Zero(12));
  const auto at = [&](const char* link) { return fk[chidori().linkIndex(link)]; };
  // Soles flat, 0.78 m below the root, 0.2 m apart, sensors above the soles.
  for (const char* sole : {"l_sole", "r_sole"}) {
    EXPECT_NEAR(at(sole).translation().z(), -0.78, 1e-9) << sole;
    EXPECT_TRUE(at(sole).linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << sole;
  }
  EXPECT_NEAR(at("l_sole").translation().y() - at("r_sole").translation().y(), 0.2, 1e-9);
  EXPECT_NEAR(at("l_ankle_ft").translation().z() - at("l_sole").translation().z(), 0.06, 1e-9);
  // Thigh and shank 0.3 m each.
  EXPECT_NEAR(at("l_thigh_link").translation().z() - at("l_shank_link").translation().z(), 0.30, 1e-9);
  EXPECT_NEAR(at("l_shank_link").translation().z() - at("l_ankle_pitch_link").translation().z(), 0.30, 1e-9);
  // Knee flexion moves the ankle backward (-x) and up.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  q[chidori().dofIndex("l_knee_joint")] = 0.5;
  const auto bent = chidori().forwardKinematics(q);
  const Eigen::Vector3d ankle = bent[chidori().linkIndex("l_ankle_pitch_link")].translation();
  EXPECT_LT(ankle.x(), -0.1);
  EXPECT_GT(ankle.z(), at("l_ankle_pitch_link").translation().z());
}

// REP 103: optical z = camera x (forward), optical x = -camera y (right), optical y = -camera z.
TEST(RobotModel, CameraOpticalFramesFollowRep103) {
  const auto fk = chidori().forwardKinematics(Eigen::VectorXd::Zero(12));
  for (const char* camera : {"camera_down", "camera_front"}) {
    const Eigen::Matrix3d body = fk[chidori().linkIndex(std::string(camera) + "_link")].linear();
    const Eigen::Matrix3d optical = fk[chidori().linkIndex(std::string(camera) + "_optical_frame")].linear();
    EXPECT_TRUE(optical.col(2).isApprox(body.col(0), 1e-6)) << camera;
    EXPECT_TRUE(optical.col(0).isApprox(-body.col(1), 1e-6)) << camera;
    EXPECT_TRUE(optical.col(1).isApprox(-body.col(2), 1e-6)) << camera;
  }
  // One looks down, the other forward-diagonally (both down the front, the front one shallower).
  const Eigen::Vector3d down = fk[chidori().linkIndex("camera_down_optical_frame")].linear().col(2);
  const Eigen::Vector3d front = fk[chidori().linkIndex("camera_front_optical_frame")].linear().col(2);
  EXPECT_LT(down.z(), -0.8);
  EXPECT_GT(front.x(), 0.7);
  EXPECT_LT(front.z(), -0.3);
}

TEST(RobotModel, BadUrdfIsRejected) {
  EXPECT_THROW(RobotModel::fromFile("no/such/robot.urdf"), RobotModelError);
  EXPECT_THROW(RobotModel::fromString("<robot name='x'><link name='a'/>"), RobotModelError);
  const std::string continuous =
      "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='continuous'><parent link='a'/>"
      "<child link='b'/><axis xyz='0 0 1'/></joint></robot>";
  EXPECT_THROW(RobotModel::fromString(continuous), RobotModelError);
  const std::string no_effort =
      "<robot name='x'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
      "<child link='b'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='0' velocity='1'/></joint></robot>";
  EXPECT_THROW(RobotModel::fromString(no_effort), RobotModelError);
  EXPECT_THROW(chidori().forwardKinematics(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
