// Safety of the ascertainment in simulation: the robot never falls, and each abort of the issue ends
// in a safe stance (the ZMP inside the support sole, the swing foot back at its start) with its own
// status: a foothold that gives way (scenario key collapse_force), the F/T stream of the pressing
// foot stopping, a target out of reach, a robot that is not standing, and a foothold lower than the
// target said (no contact). Also: the three stepping directions on the metal frame, and the result
// does not depend on the rate at which the motion generator is updated (the node's rate).
#include "ascertainment_rig.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace safe_locomotion::walking_test {
namespace {

void expectSafeEnd(const AscertainmentRun& run, const char* what) {
  EXPECT_FALSE(run.fallen) << what;
  EXPECT_GT(run.min_support_margin, 0.0) << what << ": the support foot's ZMP left its sole";
  EXPECT_LT(run.end_sole_error, 0.01) << what << ": the swing foot is not back at its start";
  EXPECT_TRUE(run.ended_standing) << what << ": not standing in double support at the end";
}

TEST(AscertainmentSafety, CollapsingFootholdAborts) {
  double surface = 0.0, k = 0.0;
  scenario::Scenario scene = pressScene("board", ContactArea::kWhole, &surface, &k);
  scene.materials.at("board").collapse_force = 60.0;
  AscertainmentRig rig(scene);
  ASSERT_TRUE(rig.standUp());
  const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce);
  ASSERT_TRUE(run.start.isOk()) << run.start.message;
  EXPECT_EQ(run.outcome.status.code, StatusCode::kFootholdCollapsed) << run.outcome.status.message;
  EXPECT_TRUE(run.outcome.aborted);
  expectSafeEnd(run, "collapse");
  std::printf("collapse: %s; worst support ZMP margin %.1f mm\n", run.outcome.status.message.c_str(), run.min_support_margin * 1e3);
}

TEST(AscertainmentSafety, ForceSensorDropoutAborts) {
  double surface = 0.0, k = 0.0;
  AscertainmentRig rig(pressScene("board", ContactArea::kWhole, &surface, &k));
  ASSERT_TRUE(rig.standUp());
  bool injected = false;
  const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce, 0.01, [&] {
    if (!injected && rig.host().press().phase == sc::BalancerPhase::kPress && rig.host().press().force > 50.0) {
      injected = true;
      const double now = rig.sim().time();
      rig.walking().robot().setForceSensorDropout(1, now, now + 2.0);  // the right foot's sensor
    }
  });
  ASSERT_TRUE(injected);
  EXPECT_EQ(run.outcome.status.code, StatusCode::kSensorTimeout) << run.outcome.status.message;
  EXPECT_TRUE(run.outcome.aborted);
  expectSafeEnd(run, "F/T dropout");
}

// The motion generator's own abort (the node sees the F/T stream stop, or the goal is cancelled)
// while the sole carries load: the balancer releases, the sole holds, then retracts.
TEST(AscertainmentSafety, GeneratorAbortWhilePressingIsSafe) {
  for (double after : {2.5, 7.0}) {  // stepping on, waiting
    double surface = 0.0, k = 0.0;
    AscertainmentRig rig(pressScene("board", ContactArea::kWhole, &surface, &k));
    ASSERT_TRUE(rig.standUp());
    rig.abortAfterStepOn(after, {StatusCode::kSensorTimeout, "no F/T sample"});
    const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce);
    EXPECT_EQ(run.outcome.status.code, StatusCode::kSensorTimeout) << run.outcome.status.message;
    expectSafeEnd(run, after < 5.0 ? "abort while stepping on" : "abort while waiting");
  }
}

// The press carries the generator's balancer parameters to the host (here f_ref^max 60 N where the
// host was configured with 100 N): stepping on stops at 60 N.
TEST(AscertainmentSafety, ThePressCarriesTheGeneratorsParameters) {
  double surface = 0.0, k = 0.0;
  sc::AscertainmentConfig config;
  sc::loadAscertainmentConfig(kAscertainmentConfig, config);
  config.balancer.force.max_force = 60.0;
  config.balancer.zmp.forward.rear_margin = 0.09;
  AscertainmentRig rig(pressScene("board", ContactArea::kWhole, &surface, &k), &config);
  ASSERT_TRUE(rig.host().setBalancerParameters(sc::BalancerParameters{}).isOk());
  ASSERT_TRUE(rig.standUp());
  const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce);
  ASSERT_TRUE(run.outcome.status.isOk()) << run.outcome.status.message;
  EXPECT_NEAR(run.outcome.estimate.force_converged, 60.0, 5.0);
  EXPECT_NEAR(rig.host().balancer().parameters().force.max_force, 60.0, 1e-12);
}

TEST(AscertainmentSafety, UnreachableTargetAndNotStandingAreRefused) {
  double surface = 0.0, k = 0.0;
  AscertainmentRig rig(pressScene("board", ContactArea::kWhole, &surface, &k));
  ASSERT_TRUE(rig.standUp());
  const Eigen::Vector3d before = rig.sim().linkPose("r_sole").translation();
  AscertainmentRun far = rig.ascertain(Leg::kRight, sole(0.65, -0.1, surface), sc::BalanceMethod::kPositionAndForce);
  EXPECT_EQ(far.start.code, StatusCode::kUnreachableStep) << far.start.message;
  AscertainmentRun across = rig.ascertain(Leg::kRight, sole(0.1, 0.3, 0.0), sc::BalanceMethod::kPositionAndForce);
  EXPECT_EQ(across.start.code, StatusCode::kUnreachableStep) << across.start.message;
  // While walking: not standing.
  Outcome queued;
  ASSERT_NE(rig.host().walk({sc::Footstep{Leg::kRight, sole(0.1, -0.1)}}, std::nullopt, &queued), 0u) << queued.message;
  rig.sim().run(0.05);
  AscertainmentRun walking = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce);
  EXPECT_EQ(walking.start.code, StatusCode::kRobotNotReady) << walking.start.message;
  EXPECT_LT((rig.sim().linkPose("r_sole").translation() - before).norm(), 0.2);
  EXPECT_FALSE(rig.sim().fallen());
}

TEST(AscertainmentSafety, FootholdLowerThanTheTargetSaysGivesNoContact) {
  double surface = 0.0, k = 0.0;
  AscertainmentRig rig(pressScene("board", ContactArea::kWhole, &surface, &k));
  ASSERT_TRUE(rig.standUp());
  const AscertainmentRun run =
      rig.ascertain(Leg::kRight, pressTarget(surface + 0.03), sc::BalanceMethod::kPositionAndForce);
  EXPECT_EQ(run.outcome.status.code, StatusCode::kNoContact) << run.outcome.status.message;
  expectSafeEnd(run, "no contact");
}

// The three stepping directions on the metal frame, each from the stance the walking controller
// leaves the feet in (the feet are not aligned on the way to a goal). The block must not be where
// a foot stands at the start, so the robot walks there first: beside, the left foot one step ahead;
// behind, three steps, the right foot over the block with a high swing.
TEST(AscertainmentDirections, AheadBesideAndBehindOnTheMetalFrame) {
  struct Case {
    const char* name;
    std::vector<sc::Footstep> pre_steps;
    Eigen::Vector2d target, block;
    sc::SteppingDirection direction;
  };
  const Case cases[3] = {
      {"ahead", {}, {0.28, -0.1}, {0.30, 0.26}, sc::SteppingDirection::kForward},
      {"beside", {{Leg::kLeft, sole(0.28, 0.1)}}, {0.28, -0.2}, {0.25, 0.18}, sc::SteppingDirection::kSideways},
      {"behind",
       {{Leg::kLeft, sole(0.25, 0.1)}, {Leg::kRight, sole(0.52, -0.1), 0.0, 0.12}, {Leg::kLeft, sole(0.38, 0.1)}},
       {0.26, -0.12},
       {0.25, 0.22},
       sc::SteppingDirection::kBackward},
  };
  for (const Case& c : cases) {
    double surface = 0.0, k_true = 0.0;
    AscertainmentRig rig(blockScene("metal_frame", c.target, c.block, &surface, &k_true));
    ASSERT_TRUE(rig.standUp()) << c.name;
    if (!c.pre_steps.empty()) {
      ASSERT_TRUE(rig.walking().walk(c.pre_steps)) << c.name << ": " << rig.walking().lastOutcome().status.message;
      ASSERT_TRUE(rig.standUp()) << c.name;
    }
    const AscertainmentRun run =
        rig.ascertain(Leg::kRight, sole(c.target.x(), c.target.y(), surface), sc::BalanceMethod::kPositionAndForce);
    ASSERT_TRUE(run.start.isOk()) << c.name << ": " << run.start.message;
    EXPECT_TRUE(run.outcome.status.isOk()) << c.name << ": " << run.outcome.status.message;
    EXPECT_EQ(run.outcome.direction, c.direction) << c.name;
    expectSafeEnd(run, c.name);
    const double series = 1.0 / (1.0 / k_true + 1.0 / rig.sim().robotStiffness());
    EXPECT_NEAR(run.outcome.estimate.stiffness / series, 1.0, 0.08) << c.name;
    std::printf("%-6s k %.4g N/m (series %.4g, %+.1f %%), worst support ZMP margin %.1f mm, support slid %.1f mm\n", c.name,
                run.outcome.estimate.stiffness, series, 100.0 * (run.outcome.estimate.stiffness / series - 1.0),
                run.min_support_margin * 1e3, run.support_slip * 1e3);
  }
}

// The motion generator's update rate (the node's; a slow or loaded node) does not change k: the
// balancer ticks with the robot.
TEST(AscertainmentTiming, SameStiffnessAtAnyGeneratorRate) {
  double k[3];
  const double periods[3] = {0.001, 0.01, 0.1};
  for (int i = 0; i < 3; ++i) {
    double surface = 0.0, k_true = 0.0;
    AscertainmentRig rig(pressScene("sponge", ContactArea::kWhole, &surface, &k_true));
    ASSERT_TRUE(rig.standUp());
    const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce, periods[i]);
    ASSERT_TRUE(run.outcome.status.isOk()) << periods[i] << ": " << run.outcome.status.message;
    k[i] = run.outcome.estimate.stiffness;
    if (const char* dump = std::getenv("ASCERTAINMENT_DUMP")) {
      if (FILE* f = std::fopen((std::string(dump) + "timing_" + std::to_string(i) + ".csv").c_str(), "w")) {
        for (const sc::AscertainmentSample& s : run.samples)
          std::fprintf(f, "%.4f,%d,%.4f,%.6f,%.4f\n", s.time, static_cast<int>(s.stage), s.force, s.position, s.reference_force);
        std::fclose(f);
      }
    }
    const safety::StiffnessEstimate& e = run.outcome.estimate;
    std::printf("update period %.3f s: k %.5g N/m (F_m %.3f, P_b %.4f, P_e %.4f, P_m %.4f mm; window %.3f-%.3f)\n", periods[i],
                k[i], e.force_converged, e.position_begin * 1e3, e.position_end * 1e3, e.position_converged * 1e3, e.time_begin, e.time_end);
  }
  EXPECT_NEAR(k[1] / k[0], 1.0, 0.005);
  EXPECT_NEAR(k[2] / k[0], 1.0, 0.005);
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
