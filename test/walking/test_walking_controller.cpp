// WalkingController without a simulator: mode transitions, refused commands with their reasons,
// bad input that changes nothing, the planned load split, the mass model. Runs in the package root.
#include "safe_locomotion/control/walking_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sc = safe_locomotion::control;

namespace {

Eigen::Isometry3d sole(double x, double y, double z = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  return p;
}

struct Fixture {
  sc::BodyModel body;
  sc::WalkingControllerConfig config;
  Fixture() {
    body.legs = {sc::legGeometryFromUrdf("urdf/chidori.urdf", sc::Leg::kLeft),
                 sc::legGeometryFromUrdf("urdf/chidori.urdf", sc::Leg::kRight)};
    config = sc::loadWalkingControllerConfig("config/walking_controller.yaml");
  }
  // Standing on flat ground, knees bent as the simulator starts, both feet loaded.
  sc::MeasuredState standing() const {
    sc::MeasuredState m;
    for (std::size_t j = 0; j < 2; ++j) {
      m.joints[j] << 0.0, 0.0, -0.3, 0.6, -0.3, 0.0;
      m.feet[j].sole_pose = sole(0.0, j == 0 ? 0.1 : -0.1);
      m.feet[j].sensor_pose = sole(0.0, j == 0 ? 0.1 : -0.1, 0.1);
      m.feet[j].force = Eigen::Vector3d(0, 0, 330);
    }
    return m;
  }
};

void runUntilRest(sc::WalkingController& c, const sc::MeasuredState& m, int max_ticks = 20000) {
  for (int i = 0; i < max_ticks && !c.atRest(); ++i) c.update(m);
}

}  // namespace

TEST(WalkingController, RefusesCommandsInTheWrongMode) {
  Fixture f;
  sc::WalkingController c(f.config, f.body);
  EXPECT_EQ(c.mode(), sc::ControllerMode::kUninitialized);
  EXPECT_NE(c.walk({{sc::Leg::kRight, sole(0.1, -0.1)}}), "");
  EXPECT_NE(c.stance(sc::StanceTarget{}), "");
  EXPECT_NE(c.endStance(), "");
  // Before initialize() the measured joints come back unchanged.
  const sc::MeasuredState m = f.standing();
  EXPECT_LT((c.update(m).joints[0] - m.joints[0]).norm(), 1e-12);
}

TEST(WalkingController, BadMeasurementsAndFootstepsAreRejectedAndChangeNothing) {
  Fixture f;
  sc::WalkingController c(f.config, f.body);
  sc::MeasuredState bad = f.standing();
  bad.joints[1][3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.initialize(bad), "");
  EXPECT_EQ(c.mode(), sc::ControllerMode::kUninitialized);
  ASSERT_EQ(c.initialize(f.standing()), "");
  runUntilRest(c, f.standing());
  ASSERT_TRUE(c.atRest());
  const sc::ControllerOutput before = c.output();
  // A NaN tick is ignored: the references stay.
  EXPECT_LT((c.update(bad).joints[0] - before.joints[0]).norm(), 1e-12);
  // A footstep with a 20 s step time and a NaN footstep are refused; the controller keeps standing
  // (how far a step may go is the step envelope's, checked by the controller host).
  struct Case { const char* name; sc::Footstep step; };
  Eigen::Isometry3d nan_pose = sole(0.1, -0.1);
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  for (const Case& k : {Case{"20 s step", {sc::Leg::kRight, sole(0.1, -0.1), 20.0}}, Case{"NaN", {sc::Leg::kRight, nan_pose}}}) {
    EXPECT_NE(c.walk({k.step}), "") << k.name;
    EXPECT_EQ(c.mode(), sc::ControllerMode::kStanding) << k.name;
  }
}

TEST(WalkingController, LiftingAFootNeedsTheCogOverTheOtherOne) {
  Fixture f;
  sc::WalkingController c(f.config, f.body);
  ASSERT_EQ(c.initialize(f.standing()), "");
  runUntilRest(c, f.standing());
  sc::StanceTarget lift;
  lift.cog = c.output().target.cog;
  lift.swing_leg = sc::Leg::kRight;
  lift.swing_sole = sole(0.0, -0.1, 0.05);
  EXPECT_NE(c.stance(lift), "") << "COG between the feet";
  sc::StanceTarget over_left;
  over_left.cog = Eigen::Vector3d(0.0, 0.1, lift.cog.z());
  ASSERT_EQ(c.stance(over_left), "");
  runUntilRest(c, f.standing());
  lift.cog = over_left.cog;
  EXPECT_EQ(c.stance(lift), "");
  EXPECT_NE(c.endStance(), "") << "a foot is (being) lifted";
}

TEST(WalkingController, WalksAPlanToTheEndAndReportsEveryStep) {
  Fixture f;
  sc::WalkingController c(f.config, f.body);
  ASSERT_EQ(c.initialize(f.standing()), "");
  runUntilRest(c, f.standing());
  const std::vector<sc::Footstep> steps{{sc::Leg::kRight, sole(0.1, -0.1)}, {sc::Leg::kLeft, sole(0.1, 0.1)}};
  ASSERT_EQ(c.walk(steps), "");
  EXPECT_EQ(c.mode(), sc::ControllerMode::kWalking);
  EXPECT_NE(c.walk(steps), "") << "already walking";
  int ticks = 0;
  while (c.mode() == sc::ControllerMode::kWalking && ticks < 100000) {
    const sc::ControllerOutput& out = c.update(f.standing());
    EXPECT_TRUE(out.ik_ok) << "t=" << out.target.time;
    ++ticks;
  }
  EXPECT_EQ(c.mode(), sc::ControllerMode::kStanding);
  ASSERT_EQ(c.stepResults().size(), 2u);
  // The measured soles never moved (no robot here): the errors are the step lengths.
  EXPECT_NEAR(c.stepResults()[0].position_error, 0.1, 1e-9);
  EXPECT_NEAR(c.stepResults()[1].position_error, 0.1, 1e-9);
  EXPECT_FALSE(c.preempted());
}

TEST(WalkingController, PreemptEndsTheWalkEarlyInDoubleSupport) {
  Fixture f;
  sc::WalkingController c(f.config, f.body);
  ASSERT_EQ(c.initialize(f.standing()), "");
  runUntilRest(c, f.standing());
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < 8; ++i)
    steps.push_back({i % 2 ? sc::Leg::kLeft : sc::Leg::kRight, sole(0.1 * (i + 1), i % 2 ? 0.1 : -0.1)});
  ASSERT_EQ(c.walk(steps), "");
  for (int i = 0; i < 3000; ++i) c.update(f.standing());  // into the first step
  c.preempt();
  int ticks = 0;
  while (c.mode() == sc::ControllerMode::kWalking && ticks++ < 100000) c.update(f.standing());
  EXPECT_TRUE(c.preempted());
  EXPECT_LT(c.stepResults().size(), steps.size());
  EXPECT_TRUE(c.output().target.support[0] && c.output().target.support[1]);
}

TEST(WalkingController, PlannedLoadFollowsSupportAndZmp) {
  sc::BodyTarget t;
  t.sole = {sole(0.0, 0.1), sole(0.0, -0.1)};
  struct Case { const char* name; std::array<bool, 2> support; double zmp_y; double left; };
  for (const Case& k : {Case{"left single support", {true, false}, 0.0, 1.0},
                        Case{"right single support", {false, true}, 0.0, 0.0},
                        Case{"between the feet", {true, true}, 0.0, 0.5},
                        Case{"on the left foot", {true, true}, 0.1, 1.0},
                        Case{"a quarter", {true, true}, -0.05, 0.25}}) {
    t.support = k.support;
    t.zmp_reference = Eigen::Vector3d(0.0, k.zmp_y, 0.0);
    const std::array<double, 2> share = sc::plannedLoadShare(t, true);
    EXPECT_NEAR(share[0], k.left, 1e-12) << k.name;
    EXPECT_NEAR(share[0] + share[1], 1.0, 1e-12) << k.name;
  }
}

TEST(WalkingController, MassModelHasTheUrdfMassAndMovesWithTheLegs) {
  Fixture f;
  const sc::BodyMassModel mass = sc::BodyMassModel::fromUrdf("urdf/chidori.urdf", f.body.legs);
  EXPECT_NEAR(mass.totalMass(), 67.0, 0.5);
  std::array<sc::LegJoints, 2> q{sc::LegJoints::Zero(), sc::LegJoints::Zero()};
  const Eigen::Vector3d straight = mass.cogInWaist(q);
  EXPECT_NEAR(straight.y(), 0.0, 1e-9) << "symmetric robot";
  q[0][2] = -0.6;  // left hip pitch forward: the COG moves forward and left
  const Eigen::Vector3d swung = mass.cogInWaist(q);
  EXPECT_GT(swung.x(), straight.x() + 0.005);
  EXPECT_THROW(sc::BodyMassModel::fromUrdf("no/such.urdf", f.body.legs), sc::LegGeometryError);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
