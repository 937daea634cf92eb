// Footstep timeline, swing trajectory and the online gait generator.
#include "safe_locomotion/control/gait_generator.hpp"
#include "safe_locomotion/control/gait_plan.hpp"
#include "safe_locomotion/control/swing_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sc = safe_locomotion::control;

namespace {

Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, z;
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return pose;
}

double poseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() +
         Eigen::Quaterniond(a.linear()).angularDistance(Eigen::Quaterniond(b.linear()));
}

}  // namespace

TEST(SwingTrajectory, ApexIsSwingHeightAboveTheHigherFootholdAndEndsAreAtRest) {
  struct Case { const char* name; double z0, z1, height, yaw1; };
  const std::vector<Case> cases{{"flat", 0.0, 0.0, 0.05, 0.0},     {"step up 0.08", 0.0, 0.08, 0.05, 0.0},
                                {"step up 0.10", 0.0, 0.10, 0.04, 0.3}, {"step down 0.10", 0.10, 0.0, 0.05, -0.3},
                                {"step down 0.08", 0.08, 0.0, 0.06, 0.0}, {"no lift", 0.0, 0.0, 0.0, 0.2}};
  for (const Case& c : cases) {
    const Eigen::Isometry3d from = sole(0.0, -0.1, c.z0);
    const Eigen::Isometry3d to = sole(0.25, -0.12, c.z1, c.yaw1);
    const sc::SwingShape shape{c.height, 0.15};
    double highest = -1.0;
    double previous_yaw = 0.0;
    const int samples = 2000;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Isometry3d pose = sc::swingSolePose(from, to, shape, static_cast<double>(i) / samples);
      highest = std::max(highest, pose.translation().z());
      const double yaw = sc::yawOf(pose);
      // Yaw moves monotonically from 0 to yaw1.
      EXPECT_GE((yaw - previous_yaw) * (c.yaw1 >= 0 ? 1.0 : -1.0), -1e-12) << c.name << " i=" << i;
      previous_yaw = yaw;
    }
    EXPECT_NEAR(highest, std::max(c.z0, c.z1) + c.height, 1e-9) << c.name;
    EXPECT_LT(poseDistance(sc::swingSolePose(from, to, shape, 0.0), from), 1e-12) << c.name;
    EXPECT_LT(poseDistance(sc::swingSolePose(from, to, shape, 1.0), to), 1e-12) << c.name;
    // Zero velocity at lift-off and touch-down: over the first / last 0.1 % of the swing the sole moves
    // (quintic, ~tau^3) by well under a micrometre.
    EXPECT_LT(poseDistance(sc::swingSolePose(from, to, shape, 0.001), from), 1e-6) << c.name;
    EXPECT_LT(poseDistance(sc::swingSolePose(from, to, shape, 0.999), to), 1e-6) << c.name;
    // Vertical only near the ground: no horizontal motion before 15 % of the swing.
    const Eigen::Vector3d early = sc::swingSolePose(from, to, shape, 0.14).translation();
    EXPECT_LT((early - from.translation()).head<2>().norm(), 1e-12) << c.name;
  }
}

TEST(GaitPlan, ReferenceZmpStartsAndEndsBetweenTheFeetAndSitsOnTheSupportSole) {
  const std::vector<sc::Footstep> steps{{sc::Leg::kRight, sole(0.2, -0.1)},
                                        {sc::Leg::kLeft, sole(0.4, 0.1, 0.08)},
                                        {sc::Leg::kRight, sole(0.4, -0.1, 0.08)}};
  sc::GaitParameters p;
  sc::GaitPlan plan;
  ASSERT_EQ(sc::GaitPlan::build(sole(0, 0.1), sole(0, -0.1), steps, p, plan), "");
  const double ds = p.step_time * p.double_support_ratio;
  EXPECT_NEAR(plan.duration(), p.start_hold_time + p.initial_double_support_time + 3 * p.step_time - ds +
                                   p.final_double_support_time + p.settle_time, 1e-12);
  EXPECT_LT((plan.sample(0.0).zmp - Eigen::Vector3d(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((plan.sample(plan.duration()).zmp - Eigen::Vector3d(0.4, 0, 0.08)).norm(), 1e-12);
  // Table: every single-support phase has its ZMP on the support sole, swing leg not in support.
  for (const sc::GaitPlan::Phase& phase : plan.phases()) {
    if (phase.type != sc::GaitPlan::PhaseType::kSingleSupport) continue;
    const std::size_t support = sc::index(sc::otherLeg(phase.swing_leg));
    for (double f : {0.0, 0.3, 0.7, 0.999}) {
      const sc::GaitPlanSample s = plan.sample(phase.begin + f * (phase.end - phase.begin));
      EXPECT_LT((s.zmp - phase.sole_begin[support].translation()).norm(), 1e-12) << "step " << phase.step_index;
      EXPECT_FALSE(s.support[sc::index(phase.swing_leg)]) << "step " << phase.step_index;
      EXPECT_TRUE(s.support[support]) << "step " << phase.step_index;
    }
  }
  // Landed soles are exactly the footsteps.
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const sc::GaitPlanSample s = plan.sample(plan.landingTime(i));
    EXPECT_LT(poseDistance(s.sole[sc::index(steps[i].leg)], steps[i].sole), 1e-12) << "step " << i;
  }
  // Double support between steps 0 and 1: the ZMP moves linearly from the right to the left sole.
  const sc::GaitPlan::Phase& between = plan.phases()[3];
  ASSERT_EQ(between.type, sc::GaitPlan::PhaseType::kDoubleSupport);
  const sc::GaitPlanSample mid = plan.sample(0.5 * (between.begin + between.end));
  EXPECT_LT((mid.zmp - Eigen::Vector3d(0.1, 0.0, 0.0)).norm(), 1e-12);
}

TEST(GaitPlan, LargeStepsGetMoreTimeAndFarApartSolesALowerCog) {
  sc::GaitParameters p;
  p.max_swing_speed = 0.625;
  p.max_swing_yaw_rate = 0.6;
  p.reach_drop_start = 0.36;
  p.reach_drop_gain = 0.8;
  // A short step (default time), a 0.60 m travel (0.30 m stride), a 40 deg turn of the swing sole.
  const std::vector<sc::Footstep> steps{{sc::Leg::kRight, sole(0.1, -0.1)},
                                        {sc::Leg::kLeft, sole(0.6, 0.1)},
                                        {sc::Leg::kRight, sole(0.4, -0.1, 0.0, 40 * M_PI / 180)}};
  EXPECT_DOUBLE_EQ(sc::minimumStepTime(sole(0, 0.1), sole(0.6, 0.1), p), 0.6 / 0.625 / 0.8);
  sc::GaitPlan plan;
  ASSERT_EQ(sc::GaitPlan::build(sole(0, 0.1), sole(0, -0.1), steps, p, plan), "");
  std::vector<double> swings;
  for (const sc::GaitPlan::Phase& phase : plan.phases())
    if (phase.type == sc::GaitPlan::PhaseType::kSingleSupport) swings.push_back(phase.end - phase.begin);
  ASSERT_EQ(swings.size(), 3u);
  EXPECT_NEAR(swings[0], p.step_time * (1 - p.double_support_ratio), 1e-12);
  EXPECT_NEAR(swings[1], 0.6 / 0.625, 1e-12);  // the left sole travels 0.6 m
  EXPECT_NEAR(swings[2], 40 * M_PI / 180 / 0.6, 1e-12);
  // Soles 0.41 m apart: the single support reaching there and the double support after it are
  // 0.04 m lower; soles 0.2 m apart keep the nominal height.
  sc::GaitPlan wide;
  ASSERT_EQ(sc::GaitPlan::build(sole(0, 0.1), sole(0, -0.1), {{sc::Leg::kRight, sole(0.3, -0.18)}}, p, wide), "");
  const double drop = 0.8 * (std::hypot(0.3, 0.28) - 0.36);
  EXPECT_NEAR(wide.groundHeight(0.0), 0.0, 1e-12);
  EXPECT_NEAR(wide.groundHeight(wide.landingTime(0)), -drop, 1e-12);
  p.reach_drop_gain = 1.5;
  EXPECT_NE(sc::validate(p), "");
}

TEST(GaitPlan, BadInputIsRejectedAndLeavesThePlanUnchanged) {
  sc::GaitPlan plan;
  ASSERT_EQ(sc::GaitPlan::build(sole(0, 0.1), sole(0, -0.1), {{sc::Leg::kRight, sole(0.2, -0.1)}}, {}, plan), "");
  const double duration = plan.duration();
  Eigen::Isometry3d nan_pose = sole(0.2, -0.1);
  nan_pose.translation().x() = std::nan("");
  Eigen::Isometry3d flipped = sole(0.2, -0.1);
  flipped.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  Eigen::Isometry3d sheared = sole(0.2, -0.1);
  sheared.linear()(0, 1) = 0.3;
  sc::GaitParameters bad_ratio;
  bad_ratio.double_support_ratio = 1.0;
  sc::GaitParameters bad_time;
  bad_time.step_time = -1.0;
  struct Case { const char* name; std::vector<sc::Footstep> steps; sc::GaitParameters parameters; };
  const std::vector<Case> cases{
      {"NaN pose", {{sc::Leg::kRight, nan_pose}}, {}},
      {"upside-down sole", {{sc::Leg::kRight, flipped}}, {}},
      {"non-rigid rotation", {{sc::Leg::kRight, sheared}}, {}},
      // How far a step may go is the step envelope's (robot/step_envelope.hpp), checked by the host;
      // the plan refuses what no step can be.
      {"step time 11 s", {{sc::Leg::kRight, sole(0.2, -0.1), 11.0}}, {}},
      {"swing 2 m high", {{sc::Leg::kRight, sole(0.2, -0.1), 0.0, 2.0}}, {}},
      {"negative swing", {{sc::Leg::kRight, sole(0.2, -0.1), 0.0, -0.1}}, {}},
      {"double support ratio 1", {{sc::Leg::kRight, sole(0.2, -0.1)}}, bad_ratio},
      {"negative step time", {{sc::Leg::kRight, sole(0.2, -0.1)}}, bad_time},
  };
  for (const Case& c : cases) {
    EXPECT_NE(sc::GaitPlan::build(sole(0, 0.1), sole(0, -0.1), c.steps, c.parameters, plan), "") << c.name;
    EXPECT_EQ(plan.duration(), duration) << c.name;
  }
}

TEST(GaitGenerator, WalkLandsOnEveryFootstepWithZeroVelocity) {
  sc::PreviewControlParameters preview;
  preview.dt = 0.002;
  sc::GaitParameters gait;
  gait.step_time = 0.8;
  gait.swing_height = 0.05;
  sc::GaitGenerator generator(preview, gait);
  // Up a 0.08 m block and down 0.10 m, turning on the way.
  const std::vector<sc::Footstep> steps{{sc::Leg::kLeft, sole(0.25, 0.1, 0.08)},
                                        {sc::Leg::kRight, sole(0.25, -0.1, 0.08)},
                                        {sc::Leg::kLeft, sole(0.5, 0.1, -0.02, 0.3)},
                                        {sc::Leg::kRight, sole(0.55, -0.08, -0.02, 0.3)}};
  ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), steps), "");
  std::vector<sc::BodyTarget> t{generator.current()};
  while (generator.active()) t.push_back(generator.step());
  EXPECT_EQ(generator.stepsCompleted(), steps.size());
  const double dt = preview.dt;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::size_t leg = sc::index(steps[i].leg);
    const auto landing = static_cast<std::size_t>(std::lround(generator.plan().landingTime(i) / dt));
    ASSERT_LT(landing + 1, t.size());
    EXPECT_LT(poseDistance(t[landing].sole[leg], steps[i].sole), 1e-9) << "step " << i;
    // Touch-down velocity: the last tick before landing moves the sole by < 1 um (i.e. < 0.5 mm/s).
    EXPECT_LT((t[landing].sole[leg].translation() - t[landing - 1].sole[leg].translation()).norm(), 1e-6)
        << "step " << i;
    // The apex: swing_height above the higher foothold.
    double apex = -1.0;
    for (const sc::BodyTarget& b : t)
      if (b.step_index == static_cast<int>(i) && !b.support[leg]) apex = std::max(apex, b.sole[leg].translation().z());
    const double previous_z = i >= 2 ? steps[i - 2].sole.translation().z() : 0.0;
    EXPECT_NEAR(apex, std::max(previous_z, steps[i].sole.translation().z()) + gait.swing_height, 1e-4) << "step " << i;
  }
  // COG height follows the ground; waist yaw is the mean foot yaw.
  EXPECT_NEAR(t.back().cog.z(), -0.02 + preview.cog_height, 1e-12);
  EXPECT_NEAR(t.back().waist_yaw, 0.3, 1e-12);
  // COG never jumps: bounded horizontal and vertical velocity.
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    EXPECT_LT((t[k].cog - t[k - 1].cog).norm() / dt, 1.0) << "tick " << k;
    // Height changes are gentle: vertical acceleration well under g.
    EXPECT_LT(std::abs(t[k + 1].cog.z() - 2.0 * t[k].cog.z() + t[k - 1].cog.z()) / (dt * dt), 2.0) << "tick " << k;
  }
}

TEST(GaitGenerator, StopFinishesTheStepInProgressAndEndsCentred) {
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < 8; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    steps.push_back({leg, sole(0.2 * (i + 1), leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  struct Case { int extra_steps; std::size_t expected_steps; double zmp_error_bound; };
  // With one extra step the reference changes >= 1 s ahead and stays tracked within 20 mm; with none
  // the change is within the preview's reach and the model ZMP is briefly off by up to ~0.25 m.
  const std::vector<Case> cases{{1, 4, 0.020}, {0, 3, 0.30}, {10, 8, 0.020}};
  for (const Case& c : cases) {
    sc::GaitGenerator generator(sc::PreviewControlParameters{}, sc::GaitParameters{});
    ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), steps), "");
    // Run into the swing of step 2, then preempt.
    while (generator.current().step_index < 2 || generator.current().support[sc::index(steps[2].leg)])
      generator.step();
    EXPECT_EQ(generator.current().step_index, 2);
    generator.stop(c.extra_steps);
    double worst = 0.0;
    while (generator.active()) {
      const sc::BodyTarget& b = generator.step();
      worst = std::max(worst, (b.model_zmp - b.zmp_reference).head<2>().norm());
    }
    const std::size_t n = c.expected_steps;
    EXPECT_EQ(generator.stepsCompleted(), n) << "extra " << c.extra_steps;
    EXPECT_EQ(generator.plan().steps().size(), n) << "extra " << c.extra_steps;
    EXPECT_LT(poseDistance(generator.current().sole[sc::index(steps[n - 1].leg)], steps[n - 1].sole), 1e-12);
    EXPECT_LT(poseDistance(generator.current().sole[sc::index(steps[n - 2].leg)], steps[n - 2].sole), 1e-12);
    const Eigen::Vector3d centre = 0.5 * (steps[n - 1].sole.translation() + steps[n - 2].sole.translation());
    EXPECT_NEAR(generator.current().cog.x(), centre.x(), 2e-3) << "extra " << c.extra_steps;
    EXPECT_NEAR(generator.current().cog.y(), centre.y(), 2e-3) << "extra " << c.extra_steps;
    EXPECT_LT(worst, c.zmp_error_bound) << "extra " << c.extra_steps;
    EXPECT_TRUE(generator.current().support[0] && generator.current().support[1]);
  }
}

TEST(GaitGenerator, BadStartChangesNothing) {
  sc::GaitGenerator generator(sc::PreviewControlParameters{}, sc::GaitParameters{});
  ASSERT_EQ(generator.start(sole(0, 0.1), sole(0, -0.1), {{sc::Leg::kRight, sole(0.2, -0.1)}}), "");
  for (int k = 0; k < 50; ++k) generator.step();
  const sc::BodyTarget before = generator.current();
  EXPECT_NE(generator.start(sole(0, 0.1), sole(0, -0.1), {{sc::Leg::kRight, sole(0.2, -0.1), 1e300}}), "");
  EXPECT_NE(generator.start(sole(0, 0.1), sole(0, -0.1), {}, Eigen::Vector2d(std::nan(""), 0.0)), "");
  EXPECT_EQ(generator.current().time, before.time);
  EXPECT_EQ(generator.plan().steps().size(), 1u);
  EXPECT_TRUE(generator.active());
  sc::GaitParameters bad;
  bad.swing_height = -0.1;
  EXPECT_THROW(sc::GaitGenerator(sc::PreviewControlParameters{}, bad), std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
