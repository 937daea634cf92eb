// BodyMassModel against the straightforward formula it replaced (every frame posed from the root on
// every call): the precomputed fixed frames must give the same numbers, bit for bit.
// Runs in the package root (urdf/chidori.urdf relative).
#include "safe_locomotion/control/body_mass_model.hpp"
#include "safe_locomotion/robot/robot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sc = safe_locomotion::control;
namespace sr = safe_locomotion::robot;

namespace {

const char* const kRobotUrdf = "urdf/chidori.urdf";

// The formula as it was: pose every link from the root, sum mass x COM, express it in the waist.
Eigen::Vector3d referenceCog(const sr::RobotModel& model, const std::array<sc::LegGeometry, 2>& legs,
                             const std::array<sc::LegJoints, 2>& q, const std::string& waist_link = "waist") {
  std::vector<Eigen::Isometry3d> pose(model.links().size());
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    const sr::LinkInfo& link = model.links()[i];
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (link.parent_joint >= 0) {
      const sr::JointInfo& joint = model.joints()[static_cast<std::size_t>(link.parent_joint)];
      t = pose[static_cast<std::size_t>(joint.parent_link)] * joint.origin;
      for (int leg = 0; leg < 2; ++leg)
        for (int j = 0; j < sc::kLegJoints; ++j)
          if (legs[leg].joint_names[j] == joint.name && joint.type == sr::JointInfo::Type::kRevolute)
            t.rotate(Eigen::AngleAxisd(q[leg][j], joint.axis));
    }
    pose[i] = t;
    weighted += link.mass * (t * link.com);
    total += link.mass;
  }
  return pose[static_cast<std::size_t>(model.linkIndex(waist_link))].inverse() * (weighted / total);
}

struct Fixture {
  sr::RobotModel model = sr::RobotModel::fromFile(kRobotUrdf);
  std::array<sc::LegGeometry, 2> legs{sc::legGeometryFromModel(model, sc::Leg::kLeft),
                                      sc::legGeometryFromModel(model, sc::Leg::kRight)};
};

std::array<sc::LegJoints, 2> randomJoints(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.1, 3.1);  // cos < 0.5 too, where (1 - c) + c rounds
  std::array<sc::LegJoints, 2> q;
  for (sc::LegJoints& leg : q)
    for (int j = 0; j < sc::kLegJoints; ++j) leg(j) = angle(rng);
  return q;
}

}  // namespace

TEST(BodyMassModel, SameNumbersAsPosingEveryFrame) {
  Fixture f;
  const sc::BodyMassModel mass = sc::BodyMassModel::fromModel(f.model, f.legs);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const std::array<sc::LegJoints, 2> q = randomJoints(rng);
    const Eigen::Vector3d expected = referenceCog(f.model, f.legs, q);
    const Eigen::Vector3d got = mass.cogInWaist(q);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(got(k), expected(k)) << "trial " << trial << " axis " << k;
  }
}

TEST(BodyMassModel, AnotherReferenceLinkMovesTheResult) {
  // A frame below the hips as the reference: its pose is computed per call, not precomputed.
  Fixture f;
  const std::string link = f.model.links()[static_cast<std::size_t>(
      f.model.joints()[static_cast<std::size_t>(f.model.jointIndex("l_knee_joint"))].child_link)].name;
  const sc::BodyMassModel mass = sc::BodyMassModel::fromModel(f.model, f.legs, link);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const std::array<sc::LegJoints, 2> q = randomJoints(rng);
    const Eigen::Vector3d expected = referenceCog(f.model, f.legs, q, link);
    const Eigen::Vector3d got = mass.cogInWaist(q);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(got(k), expected(k)) << "trial " << trial << " axis " << k;
  }
  std::array<sc::LegJoints, 2> bent{sc::LegJoints::Zero(), sc::LegJoints::Zero()};
  const Eigen::Vector3d straight = mass.cogInWaist(bent);
  bent[0](3) = 1.0;  // the knee: the COG seen from the shank turns with it
  EXPECT_GT((mass.cogInWaist(bent) - straight).norm(), 0.05);
}

TEST(BodyMassModel, RememberedAnswersBelongToTheirModelAndJoints) {
  // Two models and a copy asked in turns, with repeated and changed joints: each answer is the
  // formula's for that model and those joints.
  Fixture f;
  const std::string shank = "l_shank_link";
  const sc::BodyMassModel waist = sc::BodyMassModel::fromModel(f.model, f.legs);
  const sc::BodyMassModel other = sc::BodyMassModel::fromModel(f.model, f.legs, shank);
  const sc::BodyMassModel copy = waist;
  std::mt19937 rng(13);
  std::array<sc::LegJoints, 2> q = randomJoints(rng);
  for (int trial = 0; trial < 50; ++trial) {
    if (trial % 3 == 0) q = randomJoints(rng);
    if (trial % 5 == 0) q[1](2) = std::nextafter(q[1](2), 10.0);  // one ulp: a different question
    const Eigen::Vector3d in_waist = referenceCog(f.model, f.legs, q);
    const Eigen::Vector3d in_shank = referenceCog(f.model, f.legs, q, shank);
    ASSERT_EQ(waist.cogInWaist(q), in_waist) << trial;
    ASSERT_EQ(other.cogInWaist(q), in_shank) << trial;
    ASSERT_EQ(copy.cogInWaist(q), in_waist) << trial;
    ASSERT_EQ(other.cogInWaist(q), in_shank) << trial;
  }
}

TEST(BodyMassModel, EmptyAndTotalMass) {
  Fixture f;
  EXPECT_TRUE(sc::BodyMassModel().empty());
  EXPECT_EQ(sc::BodyMassModel().cogInWaist({sc::LegJoints::Zero(), sc::LegJoints::Zero()}), Eigen::Vector3d::Zero());
  const sc::BodyMassModel mass = sc::BodyMassModel::fromModel(f.model, f.legs);
  EXPECT_FALSE(mass.empty());
  EXPECT_NEAR(mass.totalMass(), f.model.totalMass(), 1e-9);
  EXPECT_THROW(sc::BodyMassModel::fromModel(f.model, f.legs, "no_such_link"), sc::LegGeometryError);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
