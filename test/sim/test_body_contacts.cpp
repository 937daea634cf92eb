// Whole-body contact: every link with a URDF collision primitive touches the world's objects and the
// two legs touch each other; contacts other than the soles are reported per (link, object) with the
// force on the link. Standing on the floor touches nothing but the soles.
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace safe_locomotion::sim {
namespace {

const BodyContact* find(const std::vector<BodyContact>& contacts, const std::string& link, const std::string& object) {
  for (const BodyContact& c : contacts)
    if (c.link == link && c.object == object) return &c;
  return nullptr;
}

TEST(BodyContacts, EveryLinkWithCollisionGeometryCanTouch) {
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  std::size_t with_geometry = 0;
  for (const LinkInfo& link : model.links()) with_geometry += link.collisions.empty() ? 0 : 1;
  Simulator sim(model, test::quietConfig(), test::flatScenario());
  EXPECT_EQ(sim.collidingLinks(), with_geometry);
  EXPECT_EQ(with_geometry, 21u) << "urdf/chidori.urdf: waist, torso, head, 4 arm links, 7 per leg";
  SimConfig soles_only = test::quietConfig();
  soles_only.body_contacts = false;
  Simulator old(model, soles_only, test::flatScenario());
  EXPECT_EQ(old.collidingLinks(), 2u) << "only the two feet (their sole points)";
}

TEST(BodyContacts, StandingTouchesNothingButTheSoles) {
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), test::flatScenario());
  for (int i = 0; i < 30; ++i) {
    sim.run(0.1);
    ASSERT_TRUE(sim.bodyContacts().empty()) << sim.bodyContacts().front().link << " touches "
                                            << sim.bodyContacts().front().object << " at t=" << sim.time();
  }
  EXPECT_EQ(sim.bodyContactOnsets(), 0u);
}

TEST(BodyContacts, ABoxAgainstTheShinPushesItBack) {
  // A fixed box whose rear face sits 1 cm behind the left shin's front face, at mid-shin height.
  scenario::Scenario scene = test::flatScenario();
  Simulator probe(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), scene);
  const Eigen::Vector3d shin = probe.linkPose("l_shank_link") * Eigen::Vector3d(0.0, 0.0, -0.15);
  const double front = shin.x() + 0.05;  // shank box 0.1 m deep
  scene.objects.push_back(test::box("shin_box", "floor", {0.1, 0.1, 0.1}, {front - 0.01 + 0.05, 0.1, shin.z()}));
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), scene);
  sim.step();
  const BodyContact* c = find(sim.bodyContacts(), "l_shank_link", "shin_box");
  ASSERT_NE(c, nullptr) << "the shin's contact with the box is not reported";
  EXPECT_GT(c->points, 0);
  // The box pushes the shin backwards (-x), harder than a brush (1 cm into a 1e5 N/m cover).
  EXPECT_LT(c->force.x(), -100.0) << "force on the shin " << c->force.transpose();
  EXPECT_NEAR(c->position.y(), 0.1, 0.06);
  EXPECT_NEAR(c->position.x(), front - 0.01, 0.03) << "at the box's rear face";
  EXPECT_EQ(sim.bodyContactOnsets(), 1u);
  EXPECT_EQ(find(sim.bodyContacts(), "r_shank_link", "shin_box"), nullptr) << "the right leg is clear of it";
  // Pushed back, the shin leaves the box: the contact ends.
  for (int i = 0; i < 500 && !sim.bodyContacts().empty(); ++i) sim.step();
  EXPECT_TRUE(sim.bodyContacts().empty()) << "the shin stays stuck in the box";

  SimConfig soles_only = test::quietConfig();
  soles_only.body_contacts = false;
  Simulator old(RobotModel::fromFile(test::kUrdfPath), soles_only, scene);
  old.step();
  EXPECT_TRUE(old.bodyContacts().empty()) << "with body_contacts off the shin passes through";
}

TEST(BodyContacts, TheLegsTouchEachOther) {
  // Base welded with the feet in the air; both hips rolled inwards: the feet meet between the legs.
  SimConfig config = test::quietConfig();
  config.start_clearance = 0.2;
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
  sim.setBaseFixed(true);
  sim.setJointReference("l_hip_roll_joint", -0.25);
  sim.setJointReference("r_hip_roll_joint", 0.25);
  bool legs = false;
  for (int i = 0; i < 1000 && !legs; ++i) {
    sim.step();
    for (const BodyContact& c : sim.bodyContacts()) legs = legs || (c.link.rfind("l_", 0) == 0 && c.object.rfind("r_", 0) == 0);
  }
  ASSERT_TRUE(legs) << "no contact between the legs";
  // The legs stop each other: the feet never pass through (left sole stays left of the right one).
  sim.run(0.5);
  EXPECT_GT(sim.linkPose("l_sole").translation().y() - sim.linkPose("r_sole").translation().y(), 0.1)
      << "the foot plates (0.13 m wide) interpenetrate";
  SimConfig no_self = config;
  no_self.self_collision = false;
  Simulator through(RobotModel::fromFile(test::kUrdfPath), no_self, test::flatScenario());
  through.setBaseFixed(true);
  through.setJointReference("l_hip_roll_joint", -0.25);
  through.setJointReference("r_hip_roll_joint", 0.25);
  through.run(1.0);
  EXPECT_LT(through.linkPose("l_sole").translation().y() - through.linkPose("r_sole").translation().y(), 0.1)
      << "without self-collision the feet overlap (the reference)";
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
