// The planner makes the paper's choices (Fig. 9) on the terrain the robot perceives from its start
// stance (first_look.hpp: simulated cameras -> segmentation -> labelled clouds -> semantic OctoMap
// -> 2.5D terrain, its short gaps filled as semantic_mapping does) as on the scenario's ground truth, with the real planner and its default
// parameters (config/footstep_planner.yaml):
//   1. sponge and metal frame unknown: the plan's first unknown foothold is on the sponge, and the
//      plan is cut right before it;
//   2. the sponge measured (Table IV, 8.59), the metal frame unknown: it goes for the metal frame
//      and is cut before it;
//   3. both measured (Table IV, 8.59 and 2.35): it crosses on the metal frame only to the goal.
// Each planned foothold's material is read on the ground truth too, so a perceived plan that
// steps on a mislabelled cell is caught. 2 and 3 need the floor in front of the metal frame, which
// the start stance does not show: they plan on the start look plus one with the robot turned in
// place towards the frame; on the start look alone the plan is held against the ground truth of
// the same view.
#include "first_look.hpp"
#include "safe_locomotion/mapping/terrain_gap_fill.hpp"
#include "safe_locomotion/planner/footstep_model.hpp"
#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/planner/planner_parameters.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace safe_locomotion {
namespace {

namespace pl = planner;

// Ground-truth material under a planned sole centre.
std::string truthAt(const terrain::TerrainMap& truth, const pl::PlannedFootstep& step) {
  int ix, iy;
  if (!truth.cellAt(step.pose.x, step.pose.y, &ix, &iy)) return "off the map";
  return truth.labelName(truth.label()[truth.index(ix, iy)]);
}

// Number of steps of `plan` whose ground-truth material is `material`.
int stepsOn(const terrain::TerrainMap& truth, const std::vector<pl::PlannedFootstep>& plan, const std::string& material) {
  int n = 0;
  for (const pl::PlannedFootstep& s : plan) n += truthAt(truth, s) == material;
  return n;
}

// A look with the robot turned in place towards the metal frame (its heading from the start).
constexpr double kTurn = -0.55;  // [rad]

struct Fig9Perceived : ::testing::Test {
  static void SetUpTestSuite() {
    scene = new scenario::Scenario(scenario::loadScenario("config/worlds/fig9.yaml"));
    truth = new terrain::TerrainMap(terrain::rasterizeScenario(*scene));
    mapping_test::FirstLook look = mapping_test::lookFromStart(*scene);
    soles = look.soles;
    seen = terrainOf(look);
    mapping_test::lookTurned(*scene, kTurn, look);
    seen_turned = terrainOf(look);
    // The ground truth of what the cameras saw: the truth where the perceived terrain has a cell.
    truth_seen = new terrain::TerrainMap(*truth);
    for (std::size_t i = 0; i < seen->cellCount(); ++i) {
      if (std::isnan(seen->height()[i])) truth_seen->height()[i] = std::numeric_limits<float>::quiet_NaN();
    }
    truth_seen->touch();
    if (std::getenv("FIG9_PERCEIVED_VERBOSE")) {  // 0.1 m blocks, x down, y left to right: '#' all observed
      for (double x = -0.2; x < 3.4; x += 0.1) {
        std::string row;
        for (double y = 1.55; y > -1.6; y -= 0.1) {
          int n = 0, o = 0;
          for (double dx = 0.01; dx < 0.1; dx += 0.02) {
            for (double dy = -0.01; dy > -0.1; dy -= 0.02) {
              int ix, iy;
              if (!seen->cellAt(x + dx, y + dy, &ix, &iy)) continue;
              ++n;
              o += !std::isnan(seen->height()[seen->index(ix, iy)]);
            }
          }
          row += o == n ? '#' : o == 0 ? '.' : '+';
        }
        std::printf("  %5.1f %s\n", x, row.c_str());
      }
    }
    // Observed share along the straight line to the goal (|y| <= 0.15 m), per 0.2 m of x.
    for (double x0 = 0.0; x0 < 3.4; x0 += 0.2) {
      int n = 0, observed = 0;
      for (double x = x0 + 0.01; x < x0 + 0.2; x += 0.02) {
        for (double y = -0.15; y <= 0.15; y += 0.02) {
          int ix, iy;
          if (!seen->cellAt(x, y, &ix, &iy)) continue;
          ++n;
          observed += !std::isnan(seen->height()[seen->index(ix, iy)]);
        }
      }
      std::printf("  x %.1f-%.1f m: %.2f observed\n", x0, x0 + 0.2, n ? static_cast<double>(observed) / n : 0.0);
    }
  }
  // The terrain of what `look` saw over the region the planner node's map covers for this world
  // (the floor, at the same cells), its short gaps filled with semantic_mapping's defaults (the
  // shadows of the low footholds, the skipped rows of far floor).
  static terrain::TerrainMap* terrainOf(const mapping_test::FirstLook& look) {
    auto* map = new terrain::TerrainMap(truth->geometry());
    const std::size_t cells = look.map->extractTerrain(*map, -0.1, 0.6);
    const std::size_t filled = mapping::fillShortGaps(*map, 10, 0.1);  // max_gap 0.2 m, max_gap_step 0.1 m
    std::printf("perceived terrain: %zu of %zu cells observed, %zu short gaps filled\n", cells, map->cellCount(),
                filled);
    return map;
  }

  static void TearDownTestSuite() {
    delete seen_turned;
    delete seen;
    delete truth_seen;
    delete truth;
    delete scene;
  }

  // Plans from the true stance soles to the scene's goal with the node's default parameters.
  static pl::PlanResult plan(const terrain::TerrainMap& map, const terrain::SafetyCostTable& costs) {
    pl::FootstepPlanner planner(pl::loadFootstepModel("config/chidori_footsteps.yaml"),
                                pl::loadPlannerParameters("config/footstep_planner.yaml"));
    pl::PlanRequest request;
    for (int leg = 0; leg < 2; ++leg) {
      const Eigen::Isometry3d& s = soles[leg];
      const pl::FootPose2D foot{s.translation().x(), s.translation().y(),
                                std::atan2(s.linear()(1, 0), s.linear()(0, 0))};
      (leg == 0 ? request.start_left : request.start_right) = foot;
    }
    request.goal = {scene->goal->x, scene->goal->y, scene->goal->yaw};
    request.time_limit = pl::kMaxRequestTimeLimit;  // the choice, not the time: the VM may be loaded
    return planner.plan(map, costs, request);
  }

  // Floor, debris and board measured safe; the rest as given.
  static terrain::SafetyCostTable costs(double sponge, double metal_frame) {
    terrain::SafetyCostTable t;
    for (const char* safe : {"floor", "debris", "board"}) t.set(safe, 0.0);
    if (sponge >= 0.0) t.set("sponge", sponge);
    if (metal_frame >= 0.0) t.set("metal_frame", metal_frame);
    return t;
  }

  static void print(const char* what, const pl::PlanResult& r) {
    std::printf("%s: %s, %zu steps (%zu in full), first unknown %d (%s), %s, %.2f s\n", what, pl::statusName(r.status),
                r.steps.size(), r.full_plan.size(), r.first_unknown_index,
                r.first_unknown_index >= 0 ? r.full_plan[r.first_unknown_index].material.c_str() : "-",
                r.message.c_str(), r.statistics.time_total);
    if (std::getenv("FIG9_PERCEIVED_VERBOSE")) {
      for (const pl::PlannedFootstep& s : r.full_plan) {
        std::printf("  %s (%.3f, %.3f) z %.3f: %s%s, truth %s\n", s.leg == pl::Leg::kLeft ? "L" : "R", s.pose.x,
                    s.pose.y, s.z, s.material.c_str(), s.known ? "" : " (unknown)", truthAt(*truth, s).c_str());
      }
    }
  }

  // Every step of `steps` is on the material the map says (its perceived label is the true one
  // under the sole's centre) and, when `known`, of known cost.
  static void expectTrueMaterials(const std::vector<pl::PlannedFootstep>& steps, bool known, const char* what) {
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (known) {
        EXPECT_TRUE(steps[i].known) << what << " step " << i;
      }
      EXPECT_EQ(steps[i].material, truthAt(*truth, steps[i])) << what << " step " << i << " is on a mislabelled cell";
    }
  }

  // The plan is cut right before its first unknown foothold, which is on `material` (perceived and
  // true), and every step before the cut is on known ground of its true material.
  static void expectCutBefore(const pl::PlanResult& r, const std::string& material, const char* what) {
    ASSERT_EQ(r.status, pl::PlanStatus::kOk) << what << ": " << r.message;
    ASSERT_GE(r.first_unknown_index, 0) << what;
    const pl::PlannedFootstep& first = r.full_plan[r.first_unknown_index];
    EXPECT_EQ(first.material, material) << what;
    EXPECT_EQ(truthAt(*truth, first), material) << what << ": the perceived foothold is not " << material;
    EXPECT_EQ(r.steps.size(), static_cast<std::size_t>(r.first_unknown_index)) << what << ": cut right before it";
    expectTrueMaterials(r.steps, true, what);
  }

  static scenario::Scenario* scene;
  static terrain::TerrainMap* truth;
  static terrain::TerrainMap* seen;
  static terrain::TerrainMap* seen_turned;
  static terrain::TerrainMap* truth_seen;
  static std::array<Eigen::Isometry3d, 2> soles;
};

scenario::Scenario* Fig9Perceived::scene = nullptr;
terrain::TerrainMap* Fig9Perceived::truth = nullptr;
terrain::TerrainMap* Fig9Perceived::seen = nullptr;
terrain::TerrainMap* Fig9Perceived::seen_turned = nullptr;
terrain::TerrainMap* Fig9Perceived::truth_seen = nullptr;
std::array<Eigen::Isometry3d, 2> Fig9Perceived::soles;

TEST_F(Fig9Perceived, BothUnknownGoesForTheSpongeAndIsCutBeforeIt) {
  const pl::PlanResult on_truth = plan(*truth, costs(-1, -1));
  const pl::PlanResult on_seen = plan(*seen, costs(-1, -1));
  print("truth, both unknown", on_truth);
  print("perceived, both unknown", on_seen);
  expectCutBefore(on_truth, "sponge", "ground truth");
  expectCutBefore(on_seen, "sponge", "perceived");
  EXPECT_EQ(stepsOn(*truth, on_seen.steps, "floor"), static_cast<int>(on_seen.steps.size())) << "to the sponge on the floor";
}

// The start stance alone does not show the floor in front of the metal frame (x 0.9-1.2 m,
// y < -0.6 m: outside both fields of view), and a plan on what it shows crosses elsewhere, as one
// on the ground truth of the same view does (same Eq. 9 cost, same sponge steps). With one more
// look, the robot turned in place towards the frame, the perceived plans are the ground truth's.
void expectSameChoiceAsTheTruthOfTheView(const pl::PlanResult& on_seen, const pl::PlanResult& on_truth_seen,
                                         const terrain::TerrainMap& truth) {
  ASSERT_EQ(on_seen.status, pl::PlanStatus::kOk) << on_seen.message;
  ASSERT_EQ(on_truth_seen.status, pl::PlanStatus::kOk) << on_truth_seen.message;
  EXPECT_EQ(on_seen.first_unknown_index >= 0 ? on_seen.full_plan[on_seen.first_unknown_index].material : "",
            on_truth_seen.first_unknown_index >= 0 ? on_truth_seen.full_plan[on_truth_seen.first_unknown_index].material
                                                   : "");
  EXPECT_EQ(stepsOn(truth, on_seen.full_plan, "sponge"), stepsOn(truth, on_truth_seen.full_plan, "sponge"));
  EXPECT_NEAR(on_seen.statistics.path_cost, on_truth_seen.statistics.path_cost, 1e-6) << "Eq. 9 cost";
}

TEST_F(Fig9Perceived, SpongeMeasuredGoesForTheMetalFrameAndIsCutBeforeIt) {
  const terrain::SafetyCostTable table = costs(8.59, -1);
  const pl::PlanResult on_truth = plan(*truth, table);
  const pl::PlanResult on_turned = plan(*seen_turned, table);
  print("truth, sponge 8.59", on_truth);
  print("perceived with the turned look, sponge 8.59", on_turned);
  expectCutBefore(on_truth, "metal_frame", "ground truth");
  expectCutBefore(on_turned, "metal_frame", "perceived with the turned look");
  EXPECT_EQ(stepsOn(*truth, on_truth.full_plan, "sponge"), 0);
  EXPECT_EQ(stepsOn(*truth, on_turned.full_plan, "sponge"), 0);
  const pl::PlanResult on_seen = plan(*seen, table);
  const pl::PlanResult on_truth_seen = plan(*truth_seen, table);
  print("perceived from the start stance, sponge 8.59", on_seen);
  print("truth where the start stance saw, sponge 8.59", on_truth_seen);
  expectSameChoiceAsTheTruthOfTheView(on_seen, on_truth_seen, *truth);
}

TEST_F(Fig9Perceived, BothMeasuredCrossesOnTheMetalFrame) {
  const terrain::SafetyCostTable table_iv = costs(8.59, 2.35);
  const pl::PlanResult on_truth = plan(*truth, table_iv);
  const pl::PlanResult on_turned = plan(*seen_turned, table_iv);
  print("truth, Table IV", on_truth);
  print("perceived with the turned look, Table IV", on_turned);
  for (const pl::PlanResult* r : {&on_truth, &on_turned}) {
    const char* what = r == &on_truth ? "ground truth" : "perceived with the turned look";
    ASSERT_EQ(r->status, pl::PlanStatus::kOk) << what << ": " << r->message;
    EXPECT_TRUE(r->reaches_goal) << what;
    EXPECT_EQ(r->first_unknown_index, -1) << what;
    EXPECT_GE(stepsOn(*truth, r->full_plan, "metal_frame"), 2) << what << ": the crossing is on the metal frame";
    EXPECT_EQ(stepsOn(*truth, r->full_plan, "sponge"), 0) << what << ": the metal frame only";
    EXPECT_EQ(stepsOn(*truth, r->full_plan, "debris"), 0) << what;
    // A perceived foothold may look worse than it is (a label bleeding past an edge), never safer.
    for (std::size_t i = 0; i < r->full_plan.size(); ++i) {
      const auto true_cost = table_iv.find(truthAt(*truth, r->full_plan[i]));
      ASSERT_TRUE(true_cost.has_value()) << what << " step " << i;
      EXPECT_LE(*true_cost, r->full_plan[i].safety_cost + 1e-5) << what << " step " << i;  // float costs
    }
  }
  const pl::PlanResult on_seen = plan(*seen, table_iv);
  const pl::PlanResult on_truth_seen = plan(*truth_seen, table_iv);
  print("perceived from the start stance, Table IV", on_seen);
  print("truth where the start stance saw, Table IV", on_truth_seen);
  expectSameChoiceAsTheTruthOfTheView(on_seen, on_truth_seen, *truth);
}

}  // namespace
}  // namespace safe_locomotion

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
