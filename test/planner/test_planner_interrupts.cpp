// The planner under interruption: cancel and feedback during a cold plan (the heuristic's lattice
// search included), time_limit as a bound of the whole call, and timing statistics that add up.
#include "planner_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

using namespace planner_test;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The 8 m x 8 m map: a cold plan there takes seconds, most of them in the heuristic.
struct LargeMap {
  scenario::Scenario scene = planner_scenes::largeMap(64, 7);
  terrain::TerrainMap map = terrain::rasterizeScenario(scene);
  terrain::SafetyCostTable costs = planner_scenes::largeMapCosts();
  FootstepModel model = chidori();
  PlanRequest request = requestFor(scene, model);
};

/// A 1 ms request: the planner takes the map (the per-map-version sole index and its tables, a
/// few tens of ms that no request interrupts), and its heuristic is cut short at once, so that the
/// next request builds it from scratch.
void takeMap(FootstepPlanner* planner, const LargeMap& f) {
  PlanRequest request = f.request;
  request.time_limit = 1e-3;
  const PlanResult r = planner->plan(f.map, f.costs, request);
  ASSERT_EQ(r.status, PlanStatus::kTimeout) << describe(r);
}

PlannerParameters patient() {
  PlannerParameters p;
  p.time_limit = 60.0;
  return p;
}

void expectTimesAddUp(const PlanStatistics& s) {
  EXPECT_GE(s.time_terrain, 0.0);
  EXPECT_GE(s.time_safety, 0.0);
  EXPECT_GE(s.time_heuristic, 0.0);
  EXPECT_GE(s.time_search, 0.0);
  EXPECT_NEAR(s.time_terrain + s.time_safety + s.time_heuristic + s.time_search, s.time_total, 1e-6);
}

}  // namespace

TEST(PlannerInterrupts, CancelDuringAColdPlanIsHonouredAtOnceWithFeedbackBefore) {
  LargeMap f;
  FootstepPlanner planner(f.model, patient());
  takeMap(&planner, f);
  const Clock::time_point start = Clock::now();
  std::vector<double> calls;  // wall time of each progress callback [s]
  Clock::time_point cancelled_at{};
  const PlanResult r = planner.plan(f.map, f.costs, f.request, [&](const SearchProgress& p) {
    calls.push_back(since(start));
    EXPECT_TRUE(std::isfinite(p.elapsed) && p.elapsed >= 0.0);
    if (calls.back() < 0.3) return true;
    cancelled_at = Clock::now();
    return false;
  });
  const double after_cancel = since(cancelled_at);
  ASSERT_EQ(r.status, PlanStatus::kPreempted) << describe(r);
  EXPECT_TRUE(r.full_plan.empty());
  // Feedback all along (every 20 ms; 0.1 s allowed for a busy machine), cancel taken within 0.1 s.
  ASSERT_GE(calls.size(), 3u);
  EXPECT_LE(calls.front(), 0.1);
  for (std::size_t i = 1; i < calls.size(); ++i) EXPECT_LE(calls[i] - calls[i - 1], 0.1) << "gap before call " << i;
  EXPECT_LE(after_cancel, 0.1);
  EXPECT_LE(r.statistics.time_total, calls.back() + 0.1);
  expectTimesAddUp(r.statistics);

  // The cut-short heuristic leaves nothing wrong behind: the next request on the Fig. 6 scene plans.
  const scenario::Scenario fig6 = planner_scenes::fig6();
  const terrain::TerrainMap fig6_map = terrain::rasterizeScenario(fig6, terrain::RasterOptions{0.02, 0.2});
  const PlanResult next = planner.plan(fig6_map, planner_scenes::fig6Costs(), requestFor(fig6, f.model));
  EXPECT_EQ(next.status, PlanStatus::kOk) << describe(next);
}

TEST(PlannerInterrupts, TimeLimitBoundsTheWholeCallHeuristicIncluded) {
  LargeMap f;
  FootstepPlanner planner(f.model, patient());
  takeMap(&planner, f);
  for (const double limit : {0.05, 0.2}) {
    // First the heuristic's per-cell bounds from scratch, then (when they were complete) its
    // lattice search resumed.
    PlanRequest request = f.request;
    request.time_limit = limit;
    const Clock::time_point start = Clock::now();
    const PlanResult r = planner.plan(f.map, f.costs, request);
    const double wall = since(start);
    EXPECT_LE(wall, limit + 0.05) << describe(r);
    EXPECT_LE(r.statistics.time_total, limit + 0.05);
    EXPECT_TRUE(r.status == PlanStatus::kTimeout || r.status == PlanStatus::kPartialPlan) << describe(r);
    EXPECT_TRUE(r.partial);
    expectTimesAddUp(r.statistics);
    if (r.status == PlanStatus::kPartialPlan) expectValidPlan(r, request, f.model, patient(), f.map, f.costs, "partial");
  }
}

TEST(PlannerInterrupts, TimingStatisticsAddUpOnColdAndWarmPlans) {
  const scenario::Scenario scene = planner_scenes::fig6();
  const terrain::TerrainMap map = terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2});
  const FootstepModel model = chidori();
  FootstepPlanner planner(model, patient());
  const PlanRequest request = requestFor(scene, model);
  const PlanResult cold = planner.plan(map, planner_scenes::fig6Costs(), request);
  ASSERT_EQ(cold.status, PlanStatus::kOk) << describe(cold);
  expectTimesAddUp(cold.statistics);
  // A cold plan spends time in every part: none of them is clamped to 0 any more.
  EXPECT_GT(cold.statistics.time_heuristic, 0.0);
  EXPECT_GT(cold.statistics.time_terrain, 0.0);
  EXPECT_GT(cold.statistics.time_search, 0.0);
  EXPECT_GT(cold.statistics.sole_queries, 0u);
  const PlanResult warm = planner.plan(map, planner_scenes::fig6Costs(), request);
  ASSERT_EQ(warm.status, PlanStatus::kOk) << describe(warm);
  expectTimesAddUp(warm.statistics);
  EXPECT_NEAR(warm.statistics.path_cost, cold.statistics.path_cost, 1e-9);
}
