// The footstep planner on the paper's Fig. 6 scene, the unknown-foothold cut, and bad input.
#include "planner_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace planner_test;

namespace {

/// Default parameters with a generous time limit: these tests check outcomes, not speed, on a
/// machine that may be busy.
PlannerParameters relaxed() {
  PlannerParameters p;
  p.time_limit = 30.0;
  return p;
}

struct Fig6 {
  scenario::Scenario scene = planner_scenes::fig6();
  terrain::TerrainMap map = terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2});
  terrain::SafetyCostTable costs = planner_scenes::fig6Costs();
  FootstepModel model = chidori();
  PlanRequest request = requestFor(scene, model);
};

}  // namespace

TEST(FootstepPlanner, Fig6SafetyCostMovesThePathFromYellowToGray) {
  Fig6 f;
  struct Case {
    const char* name;
    double safety_weight;
    HeuristicMode heuristic;
    int uses_sponge;  // 1: yellow, 0: gray (metal_frame), -1: not checked
  };
  const Case cases[] = {
      {"(a) step cost only", 0.0, HeuristicMode::kDijkstra, 1},
      {"(a) step cost only, jsk heuristic", 0.0, HeuristicMode::kStep, 1},
      // Eq. 10 is not admissible: its plan is valid but need not be the cheapest (the benchmark
      // reports which foothold it takes); (b), the step heuristic with safety in g, is slow like
      // in the paper and is left to the benchmark.
      {"(c) step + safety cost, paper heuristic (Eq. 10)", 1.0, HeuristicMode::kPaper, -1},
      {"step + safety cost, admissible heuristic", 1.0, HeuristicMode::kDijkstra, 0},
  };
  for (const Case& c : cases) {
    PlannerParameters p;
    p.safety_weight = c.safety_weight;
    p.heuristic = c.heuristic;
    p.time_limit = 20.0;
    FootstepPlanner planner(f.model, p);
    const PlanResult r = planner.plan(f.map, f.costs, f.request);
    ASSERT_EQ(r.status, PlanStatus::kOk) << c.name << ": " << describe(r);
    EXPECT_TRUE(r.reaches_goal) << c.name;
    EXPECT_FALSE(r.partial) << c.name;
    EXPECT_EQ(r.first_unknown_index, -1) << c.name;
    EXPECT_EQ(r.steps.size(), r.full_plan.size()) << c.name;
    EXPECT_GE(r.full_plan.size(), 9u) << c.name << ": " << describe(r);
    EXPECT_LE(r.full_plan.size(), 16u) << c.name << ": " << describe(r);
    if (c.uses_sponge >= 0) {
      EXPECT_EQ(countMaterial(r.full_plan, "sponge") > 0, c.uses_sponge == 1) << c.name << ": " << describe(r);
      EXPECT_EQ(countMaterial(r.full_plan, "metal_frame") > 0, c.uses_sponge == 0) << c.name << ": " << describe(r);
    }
    EXPECT_EQ(countMaterial(r.full_plan, "pit"), 0) << c.name;
    expectValidPlan(r, f.request, f.model, p, f.map, f.costs, c.name);
    EXPECT_GT(r.statistics.expansions, 0u) << c.name;
    EXPECT_GE(r.statistics.generated, r.statistics.expansions) << c.name;
    EXPECT_GE(r.statistics.time_total, r.statistics.time_terrain + r.statistics.time_safety) << c.name;
    EXPECT_EQ(r.statistics.heuristic, heuristicName(c.heuristic)) << c.name;
    // Eq. 9 summed over the plan is the reported path cost.
    double g = 0.0;
    for (const auto& s : r.full_plan) g += 1.0 + c.safety_weight * s.safety_cost;
    EXPECT_NEAR(r.statistics.path_cost, g, 1e-6) << c.name;
  }
}

TEST(FootstepPlanner, Fig6ScenarioFileYellowWithoutSafetyGrayWithIt) {
  // The shipped world (a geometric debris band between the footholds), as the simulator sees it.
  const scenario::Scenario scene = scenario::loadScenario("config/worlds/fig6.yaml");
  const terrain::TerrainMap map = terrain::rasterizeScenario(scene);
  terrain::SafetyCostTable costs;
  costs.set("floor", 0.0);
  costs.set("debris", 0.0);  // excluded by its shape, not by its cost
  costs.set("metal_frame", 2.35);
  costs.set("sponge", 8.59);
  const FootstepModel model = chidori();
  const PlanRequest request = requestFor(scene, model);
  struct Case {
    const char* name;
    double safety_weight;
    const char* crosses_on;
    const char* avoids;
  };
  const Case cases[] = {{"w_s = 0", 0.0, "sponge", "metal_frame"}, {"w_s = 1", 1.0, "metal_frame", "sponge"}};
  for (const Case& c : cases) {
    PlannerParameters p;
    p.safety_weight = c.safety_weight;
    p.time_limit = 30.0;
    p.max_expansions = 2000000;
    FootstepPlanner planner(model, p);
    const PlanResult r = planner.plan(map, costs, request);
    ASSERT_EQ(r.status, PlanStatus::kOk) << c.name << ": " << describe(r);
    EXPECT_GT(countMaterial(r.full_plan, c.crosses_on), 0) << c.name << ": " << describe(r);
    EXPECT_EQ(countMaterial(r.full_plan, c.avoids), 0) << c.name << ": " << describe(r);
    EXPECT_EQ(countMaterial(r.full_plan, "debris"), 0) << c.name;
    EXPECT_GE(r.full_plan.size(), 9u) << c.name;
    EXPECT_LE(r.full_plan.size(), 16u) << c.name;
    expectValidPlan(r, request, model, p, map, costs, c.name);
    // The first (cold) plan bounds its lattice search by the start and extends it on demand; the
    // second finds it done: the same plan, and the cold one expands no more nodes. The lattice
    // heuristic ignores heights, so with the envelope's stride-and-height limit (shorter steps over
    // the debris) the cold plan may expand a few times more than the warm one (513 vs 210 here).
    const PlanResult again = planner.plan(map, costs, request);
    EXPECT_NEAR(again.statistics.path_cost, r.statistics.path_cost, 1e-9) << c.name;
    EXPECT_LE(r.statistics.expansions, 3 * again.statistics.expansions + 2) << c.name;
  }
}

TEST(FootstepPlanner, UnknownFootholdCutsThePlanRightBeforeIt) {
  Fig6 f;
  f.costs.erase("sponge");  // never ascertained
  struct Case {
    const char* name;
    double unknown_cost;
    bool expect_unknown;
  };
  // With the paper's default (unknown = 0) the straight path over the sponge is cheapest; with a
  // high unknown cost the planner prefers the known gray foothold.
  const Case cases[] = {{"unknown cost 0", 0.0, true}, {"unknown cost 9", 9.0, false}};
  for (const Case& c : cases) {
    PlannerParameters p = relaxed();
    p.support.unknown_cost = c.unknown_cost;
    FootstepPlanner planner(f.model, p);
    const PlanResult r = planner.plan(f.map, f.costs, f.request);
    ASSERT_EQ(r.status, PlanStatus::kOk) << c.name << ": " << describe(r);
    expectValidPlan(r, f.request, f.model, p, f.map, f.costs, c.name);
    if (!c.expect_unknown) {
      EXPECT_EQ(r.first_unknown_index, -1) << c.name << ": " << describe(r);
      EXPECT_TRUE(r.reaches_goal) << c.name;
      continue;
    }
    ASSERT_GE(r.first_unknown_index, 0) << c.name << ": " << describe(r);
    const auto cut = static_cast<std::size_t>(r.first_unknown_index);
    ASSERT_LT(cut, r.full_plan.size());
    EXPECT_FALSE(r.full_plan[cut].known) << c.name;
    EXPECT_EQ(r.full_plan[cut].material, "sponge") << c.name;
    EXPECT_DOUBLE_EQ(r.full_plan[cut].safety_cost, c.unknown_cost) << c.name;
    EXPECT_EQ(r.steps.size(), cut) << c.name << ": the cut is exactly before the first unknown foothold";
    for (std::size_t i = 0; i < cut; ++i) {
      EXPECT_TRUE(r.steps[i].known) << c.name << " step " << i;
      EXPECT_EQ(r.steps[i].pose.x, r.full_plan[i].pose.x) << c.name << " step " << i;
    }
    EXPECT_FALSE(r.reaches_goal) << c.name;
    EXPECT_NE(r.message.find("unknown"), std::string::npos) << r.message;
  }
}

TEST(FootstepPlanner, MeasuredCostReplansAroundTheSponge) {
  // Fig. 9 in small: after ascertainment the sponge is known (8.59): the replan avoids it.
  Fig6 f;
  f.costs.erase("sponge");
  FootstepPlanner planner(f.model, relaxed());
  const PlanResult before = planner.plan(f.map, f.costs, f.request);
  ASSERT_EQ(before.status, PlanStatus::kOk);
  ASSERT_GE(before.first_unknown_index, 0);
  f.costs.set("sponge", 8.59);
  const PlanResult after = planner.plan(f.map, f.costs, f.request);
  ASSERT_EQ(after.status, PlanStatus::kOk) << describe(after);
  EXPECT_EQ(after.first_unknown_index, -1);
  EXPECT_EQ(countMaterial(after.full_plan, "sponge"), 0) << describe(after);
}

TEST(FootstepPlanner, BadInputGivesTheRightStatusAndChangesNothing) {
  Fig6 f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  terrain::GridGeometry geometry = f.map.geometry();
  const terrain::TerrainMap unobserved(geometry);
  const terrain::TerrainMap no_cells;
  scenario::Scenario no_bridge = planner_scenes::fig6();
  no_bridge.objects.resize(1);  // the pit only
  const terrain::TerrainMap pit_only = terrain::rasterizeScenario(no_bridge);
  struct Case {
    const char* name;
    const terrain::TerrainMap* map;
    PlanRequest request;
    PlanStatus expected;
  };
  std::vector<Case> cases;
  const auto with = [&](const char* name, auto edit, PlanStatus expected, const terrain::TerrainMap* map = nullptr) {
    PlanRequest r = f.request;
    edit(&r);
    cases.push_back({name, map == nullptr ? &f.map : map, r, expected});
  };
  with("NaN goal", [&](PlanRequest* r) { r->goal.x = nan; }, PlanStatus::kInvalidArgument);
  with("infinite start yaw", [&](PlanRequest* r) { r->start_left.yaw = INFINITY; }, PlanStatus::kInvalidArgument);
  with("negative time limit", [&](PlanRequest* r) { r->time_limit = -1.0; }, PlanStatus::kInvalidArgument);
  with("time limit over 60 s", [&](PlanRequest* r) { r->time_limit = 60.001; }, PlanStatus::kInvalidArgument);
  with("time limit 1e300 s", [&](PlanRequest* r) { r->time_limit = 1e300; }, PlanStatus::kInvalidArgument);
  with("step limit over 65535", [&](PlanRequest* r) { r->max_steps = 65536; }, PlanStatus::kInvalidArgument);
  with("empty map", [](PlanRequest*) {}, PlanStatus::kEmptyMap, &unobserved);
  with("map without cells", [](PlanRequest*) {}, PlanStatus::kEmptyMap, &no_cells);
  with("start off the map", [](PlanRequest* r) { r->start_right.x = -5.0; }, PlanStatus::kStartOffMap);
  with("start on the unobserved margin", [](PlanRequest* r) { r->start_left.x = r->start_right.x = -0.85; },
       PlanStatus::kStartUnsupported);
  with("goal off the map", [](PlanRequest* r) { r->goal.x = 10.0; }, PlanStatus::kGoalOffMap);
  with("goal in the pit", [](PlanRequest* r) { r->goal = {1.25, -1.0, 0.0}; }, PlanStatus::kGoalInObstacle);
  with("goal across the edge of the yellow foothold", [](PlanRequest* r) { r->goal = {1.45, -0.05, 0.0}; },
       PlanStatus::kGoalInObstacle);
  with("no foothold bridges the pit", [](PlanRequest*) {}, PlanStatus::kNoPath, &pit_only);
  // The plan has 10 steps, so needs at least 11 expansions (the heuristic is nearly exact here).
  with("expansion limit", [](PlanRequest* r) { r->max_expansions = 6; }, PlanStatus::kPartialPlan);
  with("step limit", [](PlanRequest* r) {
    r->max_steps = 3;
    r->time_limit = 2.0;
  }, PlanStatus::kPartialPlan);
  with("time limit", [](PlanRequest* r) { r->time_limit = 1e-9; }, PlanStatus::kPartialPlan);
  FootstepPlanner planner(f.model, relaxed());
  for (const Case& c : cases) {
    const auto version = c.map->version();
    const std::vector<float> heights = c.map->height();
    const PlanResult r = planner.plan(*c.map, f.costs, c.request);
    EXPECT_EQ(r.status, c.expected) << c.name << ": " << describe(r);
    EXPECT_FALSE(r.message.empty()) << c.name;
    EXPECT_EQ(c.map->version(), version) << c.name;
    EXPECT_EQ(c.map->height().size(), heights.size()) << c.name;
    EXPECT_FALSE(r.reaches_goal) << c.name;
    if (c.expected == PlanStatus::kPartialPlan) {
      EXPECT_TRUE(r.partial) << c.name;
      EXPECT_FALSE(r.full_plan.empty()) << c.name;
      EXPECT_LE(r.full_plan.size(), c.request.max_steps == 0 ? 1000u : c.request.max_steps) << c.name;
      expectValidPlan(r, c.request, f.model, planner.parameters(), *c.map, f.costs, c.name);
    } else {
      EXPECT_TRUE(r.full_plan.empty()) << c.name;
    }
  }
  // The planner still plans after all that.
  const PlanResult ok = planner.plan(f.map, f.costs, f.request);
  EXPECT_EQ(ok.status, PlanStatus::kOk) << describe(ok);
}

TEST(FootstepPlanner, AlreadyAtTheGoalAndParameterChecks) {
  Fig6 f;
  FootstepPlanner planner(f.model, relaxed());
  PlanRequest r = f.request;
  r.goal = {0.0, 0.0, 0.0};
  const PlanResult at_goal = planner.plan(f.map, f.costs, r);
  EXPECT_EQ(at_goal.status, PlanStatus::kOk);
  EXPECT_TRUE(at_goal.full_plan.empty());
  EXPECT_TRUE(at_goal.reaches_goal);

  PlannerParameters bad;
  bad.heuristic_weight = 0.5;
  std::string error;
  EXPECT_FALSE(planner.setParameters(bad, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(planner.parameters().heuristic_weight, 1.0) << "rejected parameters change nothing";
  EXPECT_THROW(FootstepPlanner(f.model, bad), std::invalid_argument);
  FootstepModel bad_model = f.model;
  bad_model.successors.clear();
  EXPECT_THROW(FootstepPlanner(bad_model, PlannerParameters{}), std::invalid_argument);
}

TEST(FootstepPlanner, HighCostFootholdsAboveCmaxAreNeverUsed) {
  Fig6 f;
  PlannerParameters p = relaxed();
  p.max_safety_cost = 5.0;  // sponge (8.59) excluded
  p.safety_weight = 0.0;    // even when safety is not weighed
  FootstepPlanner planner(f.model, p);
  const PlanResult r = planner.plan(f.map, f.costs, f.request);
  ASSERT_EQ(r.status, PlanStatus::kOk) << describe(r);
  EXPECT_EQ(countMaterial(r.full_plan, "sponge"), 0) << describe(r);
  expectValidPlan(r, f.request, f.model, p, f.map, f.costs, "c_max 5");
  p.max_safety_cost = 2.0;  // metal frame (2.35) excluded too: no way across
  ASSERT_TRUE(planner.setParameters(p));
  EXPECT_EQ(planner.plan(f.map, f.costs, f.request).status, PlanStatus::kNoPath);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
