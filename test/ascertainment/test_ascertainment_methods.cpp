// Paper section III-B (the three balance methods on metal frame, board and sponge) and Table IV (the
// safety costs of the Fig. 9 experiment, Table II's parameters) in simulation.
//   - position_and_force (the paper's method) succeeds on all three, the robot never falls and the
//     support foot's ZMP stays inside its sole;
//   - position_only on the hard metal frame drives the support foot's ZMP out of its sole (or falls):
//     the sole is pressed to the reference position whatever the force;
//   - force_only on the soft sponge fails: the sole cannot find its reference force within the
//     stepping amount;
//   - Table IV: the sponge's c_s within 1.0 of 8.59 and the metal frame's within 1.0 of 2.35, from the
//     Fig. 9 world's materials.
#include "ascertainment_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace safe_locomotion::walking_test {
namespace {

AscertainmentRun press(const std::string& material, sc::BalanceMethod method, const std::string& world) {
  double surface = 0.0, k_true = 0.0;
  AscertainmentRig rig(pressScene(material, ContactArea::kWhole, &surface, &k_true, world));
  EXPECT_TRUE(rig.standUp());
  AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), method);
  std::printf("%-18s %-12s %-26s k %9.4g N/m  c_s %5.2f  f_ref max %6.1f N  support ZMP margin %6.1f mm  fallen %d\n",
              sc::toString(method), material.c_str(), statusName(run.outcome.status.code), run.outcome.estimate.stiffness,
              run.outcome.safety_cost, run.outcome.max_reference_force, run.min_support_margin * 1e3, run.fallen);
  if (!run.outcome.status.isOk()) std::printf("    %s\n", run.outcome.status.message.c_str());
  return run;
}

TEST(SectionIIIB, OnlyTheCombinedMethodHandlesHardAndSoftFootholds) {
  const char* world = "config/worlds/table3_bench.yaml";
  for (const char* material : {"metal_frame", "board", "sponge"}) {
    const AscertainmentRun run = press(material, sc::BalanceMethod::kPositionAndForce, world);
    EXPECT_TRUE(run.outcome.status.isOk()) << material << ": " << run.outcome.status.message;
    EXPECT_FALSE(run.fallen) << material;
    EXPECT_GT(run.min_support_margin, 0.0) << material;
  }
  const AscertainmentRun hard = press("metal_frame", sc::BalanceMethod::kPositionOnly, world);
  EXPECT_TRUE(hard.fallen || hard.min_support_margin <= 0.0)
      << "position only on the metal frame: the support foot's ZMP stayed " << hard.min_support_margin * 1e3
      << " mm inside its sole";
  const AscertainmentRun soft = press("sponge", sc::BalanceMethod::kForceOnly, world);
  EXPECT_TRUE(soft.fallen || !soft.outcome.status.isOk()) << "force only on the sponge succeeded";
  // The other cells of the table (docs/ascertainment.md), printed, not asserted: the paper makes no
  // claim about them.
  press("sponge", sc::BalanceMethod::kPositionOnly, world);
  press("metal_frame", sc::BalanceMethod::kForceOnly, world);
  press("board", sc::BalanceMethod::kPositionOnly, world);
  press("board", sc::BalanceMethod::kForceOnly, world);
}

TEST(TableIV, SafetyCostsOfTheFig9Footholds) {
  const char* world = "config/worlds/fig9.yaml";
  const AscertainmentRun sponge = press("sponge", sc::BalanceMethod::kPositionAndForce, world);
  ASSERT_TRUE(sponge.outcome.status.isOk()) << sponge.outcome.status.message;
  EXPECT_NEAR(sponge.outcome.safety_cost, 8.59, 1.0) << "k " << sponge.outcome.estimate.stiffness;
  const AscertainmentRun metal = press("metal_frame", sc::BalanceMethod::kPositionAndForce, world);
  ASSERT_TRUE(metal.outcome.status.isOk()) << metal.outcome.status.message;
  EXPECT_NEAR(metal.outcome.safety_cost, 2.35, 1.0) << "k " << metal.outcome.estimate.stiffness;
  EXPECT_GT(sponge.outcome.safety_cost, metal.outcome.safety_cost);
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
