// Optimality: on small maps the A* plan costs exactly what an exhaustive Dijkstra over the same
// lattice finds; weighted A* stays within its bound.
#include "planner_test_support.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <unordered_map>

using namespace planner_test;

namespace {

/// A reduced model so that the exhaustive search stays small: 5 x 2 x 3 nominal steps.
FootstepModel smallModel() {
  FootstepModel m = chidori();
  m.successors.clear();
  for (double turn : {-20.0, 0.0, 20.0}) {
    for (double lateral : {0.16, 0.24}) {
      for (double dx : {-0.1, 0.0, 0.1, 0.2, 0.3}) {
        const StepOffset s{dx, lateral, turn * M_PI / 180.0};
        if (withinStepLimits(m, {}, {s.dx, s.lateral, s.turn}, Leg::kLeft)) m.successors.push_back(s);
      }
    }
  }
  return m;
}

/// Uniform-cost search over the planner's own graph (roots, successors, closing step), with no
/// heuristic and no limits: the optimal Eq. 9 cost, or infinity.
double exhaustiveDijkstra(FootstepGraph& graph, const terrain::TerrainMap& map, const terrain::SafetyCostTable& costs,
                          const PlanRequest& request, std::size_t* settled) {
  graph.setTerrain(&map, costs);
  const GoalStance goal = graph.goalStance(request.goal);
  struct Item {
    double g;
    LatticeState state;
    FootPose2D pose;
    float z;
    bool root;
    bool goal;
    bool operator>(const Item& o) const { return g > o.g; }
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::unordered_map<std::uint64_t, double> best;
  const FootPose2D feet[2] = {request.start_left, request.start_right};
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    Item root{0.0, {}, feet[static_cast<std::size_t>(leg)], 0.0f, true, false};
    graph.snap(root.pose, leg, &root.state);
    root.z = graph.footholdAt(root.pose).z;
    best[root.state.key()] = 0.0;
    queue.push(root);
  }
  *settled = 0;
  while (!queue.empty()) {
    const Item item = queue.top();
    queue.pop();
    if (item.goal) return item.g;
    const std::uint64_t key = item.state.key();
    if (item.g > best[key]) continue;
    ++*settled;
    LatticeState closing;
    double cost;
    if (graph.closingStep(goal, item.pose, item.state.leg, item.z, &closing, &cost)) {
      queue.push({item.g + cost, closing, graph.pose(closing), 0.0f, false, true});
    }
    const auto visit = [&](const LatticeState& s, const Foothold& f, double c) {
      const double g = item.g + c;
      const auto found = best.find(s.key());
      if (found != best.end() && found->second <= g) return;
      best[s.key()] = g;
      queue.push({g, s, graph.pose(s), f.z, false, false});
    };
    if (item.root) {
      graph.forEachStartSuccessor(item.pose, item.state.leg, item.z, visit);
    } else {
      graph.forEachSuccessor(item.state, item.z, visit);
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// A 1.8 m x 1.4 m floor with a few seeded footholds and a narrow pit band.
scenario::Scenario smallMap(std::uint64_t seed) {
  scenario::Scenario s = planner_scenes::floorOnly(1.8, 1.4, 0.7, 0.0);
  const char* materials[] = {"metal_frame", "sponge", "board", "pit"};
  for (const char* m : materials) s.materials[m].name = m;
  planner_scenes::Lcg random{seed};
  s.objects.push_back(planner_scenes::box("pit", "pit", 0.75, -0.25 + 0.5 * random.next(), 0.2, 0.8, 0.002));
  for (int i = 0; i < 5; ++i) {
    s.objects.push_back(planner_scenes::box("f" + std::to_string(i), materials[i % 3], 0.3 + 0.9 * random.next(),
                                            -0.5 + random.next(), 0.25 + 0.2 * random.next(), 0.2 + 0.2 * random.next(),
                                            0.01 + 0.06 * random.next(), 0.5 * (random.next() - 0.5)));
  }
  s.robot_start = {0.05, 0.0, 0.0};
  s.goal = scenario::Pose2D{1.3, -0.3 + 0.6 * random.next(), 0.6 * (random.next() - 0.5)};
  return s;
}

terrain::SafetyCostTable smallCosts() {
  terrain::SafetyCostTable t;
  t.set("floor", 0.5);
  t.set("metal_frame", 0.2);
  t.set("sponge", 8.59);
  t.set("board", 3.0);
  t.set("pit", 50.0);
  return t;
}

// The small maps' planner: 18 headings (20 degree bins) and a goal yaw tolerance just over half a bin.
PlannerParameters smallParameters() {
  PlannerParameters p;
  p.heading_count = 18;
  p.goal_yaw_tolerance = 0.2;
  return p;
}

// A planner that has planned small map `seed` with safety weight 1, for the tests that look into
// its heuristic afterwards.
struct SmallMapPlan {
  SmallMapPlan(const FootstepModel& model, const terrain::SafetyCostTable& costs, std::uint64_t seed)
      : scene(smallMap(seed)),
        map(terrain::rasterizeScenario(scene)),
        request(requestFor(scene, model)),
        parameters(weighted()),
        planner(model, parameters),
        result(planner.plan(map, costs, request)) {}
  static PlannerParameters weighted() {
    PlannerParameters p = smallParameters();
    p.safety_weight = 1.0;
    return p;
  }
  const scenario::Scenario scene;
  const terrain::TerrainMap map;
  const PlanRequest request;
  const PlannerParameters parameters;
  FootstepPlanner planner;
  const PlanResult result;
};

// Fig. 6 at the tests' 2 cm grid with the paper's costs, and the request across it.
class PlannerOptimalityOnFig6 : public ::testing::Test {
 protected:
  const FootstepModel model{chidori()};
  const scenario::Scenario scene{planner_scenes::fig6()};
  const terrain::TerrainMap map{terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2})};
  const terrain::SafetyCostTable costs{planner_scenes::fig6Costs()};
  const PlanRequest request{requestFor(scene, model)};
};

}  // namespace

TEST(PlannerOptimality, AStarCostEqualsExhaustiveDijkstra) {
  const FootstepModel model = smallModel();
  const terrain::SafetyCostTable costs = smallCosts();
  int compared = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const scenario::Scenario scene = smallMap(seed);
    const terrain::TerrainMap map = terrain::rasterizeScenario(scene);
    const PlanRequest request = requestFor(scene, model);
    for (double w_s : {0.0, 1.0, 3.0}) {
      PlannerParameters p = smallParameters();
      p.safety_weight = w_s;
      p.time_limit = 30.0;
      p.max_expansions = 5000000;
      // The small maps are crowded with blocks: a margin around each foothold leaves too few of them
      // solvable (it only removes footholds, the same for A* and the reference).
      p.obstacle_margin = 0.0;
      FootstepGraph reference_graph(model, p);
      std::size_t settled = 0;
      const double optimum = exhaustiveDijkstra(reference_graph, map, costs, request, &settled);
      const std::string name = "seed " + std::to_string(seed) + " w_s " + std::to_string(w_s);
      for (HeuristicMode mode : {HeuristicMode::kDijkstra, HeuristicMode::kNone}) {
        p.heuristic = mode;
        FootstepPlanner planner(model, p);
        const PlanResult r = planner.plan(map, costs, request);
        if (std::isinf(optimum)) {
          // Unreachable: found by the search, or already by the goal check.
          EXPECT_TRUE(r.status == PlanStatus::kNoPath || r.status == PlanStatus::kGoalInObstacle)
              << name << ": " << describe(r);
          continue;
        }
        ASSERT_EQ(r.status, PlanStatus::kOk) << name << " " << heuristicName(mode) << ": " << describe(r);
        EXPECT_NEAR(r.statistics.path_cost, optimum, 1e-6) << name << " " << heuristicName(mode);
        EXPECT_DOUBLE_EQ(r.statistics.suboptimality_bound, 1.0) << name;
        expectValidPlan(r, request, model, p, map, costs, name);
        if (mode == HeuristicMode::kDijkstra) {
          EXPECT_LE(r.statistics.expansions, settled) << name << ": the heuristic must not expand more than Dijkstra";
        }
        ++compared;
      }
      // Weighted A*: within the reported bound.
      p.heuristic = HeuristicMode::kDijkstra;
      p.heuristic_weight = 2.0;
      FootstepPlanner weighted(model, p);
      const PlanResult w = weighted.plan(map, costs, request);
      if (std::isinf(optimum)) continue;
      ASSERT_EQ(w.status, PlanStatus::kOk) << name << " weighted";
      EXPECT_DOUBLE_EQ(w.statistics.suboptimality_bound, 2.0);
      EXPECT_LE(w.statistics.path_cost, 2.0 * optimum + 1e-6) << name << " weighted";
      EXPECT_GE(w.statistics.path_cost, optimum - 1e-6) << name << " weighted";
    }
  }
  EXPECT_GE(compared, 20) << "most small maps must be solvable";
}

TEST(PlannerOptimality, HeuristicNeverExceedsTheTrueCostToGoOnThePlan) {
  // Along an optimal plan the cost still to pay after each step bounds the heuristic from above.
  const FootstepModel model = smallModel();
  const terrain::SafetyCostTable costs = smallCosts();
  for (std::uint64_t seed : {1u, 3u, 5u}) {
    SmallMapPlan planned(model, costs, seed);
    const PlanResult& r = planned.result;
    if (r.status != PlanStatus::kOk) continue;
    const PlanRequest& request = planned.request;
    const double safety_weight = planned.parameters.safety_weight;
    FootstepGraph& graph = planned.planner.graph();
    DijkstraHeuristic h;
    h.build(graph, graph.goalStance(request.goal), {request.start_left, request.start_right});
    // Extended to the plan's cost (as the planner extends it to each f it expands), the search
    // towards the start has settled every state of the optimal plan, and only part of the lattice.
    h.extendTo(graph, static_cast<float>(r.statistics.path_cost), 1e9);
    EXPECT_LT(h.latticeSettledCount(), h.latticeNodeCount() / 2) << "seed " << seed;
    double remaining = r.statistics.path_cost;
    FootPose2D previous[2] = {request.start_left, request.start_right};
    for (std::size_t i = 0; i < r.full_plan.size(); ++i) {
      const PlannedFootstep& step = r.full_plan[i];
      remaining -= 1.0 + safety_weight * step.safety_cost;
      const FootPose2D& other = previous[static_cast<std::size_t>(otherLeg(step.leg))];
      EXPECT_LE(h.value(step.leg, step.pose, other), remaining + 1e-6) << "seed " << seed << " step " << i;
      if (i + 1 < r.full_plan.size()) {  // the last step is the goal node itself (h = 0 there)
        LatticeState state;
        ASSERT_TRUE(graph.snap(step.pose, step.leg, &state));
        EXPECT_LE(h.latticeCostToGo(state), remaining + 1e-5) << "seed " << seed << " step " << i;
        EXPECT_TRUE(h.latticeSettled(state)) << "seed " << seed << " step " << i;
      }
      previous[static_cast<std::size_t>(step.leg)] = step.pose;
    }
    EXPECT_NEAR(remaining, 0.0, 1e-6);
  }
}

TEST(PlannerOptimality, LatticeBoundCutShortStaysBelowTheCompleteOneAndResumes) {
  // A lattice Dijkstra stopped by its time budget clamps the unsettled nodes (still a lower bound);
  // the next build for the same goal resumes it, and the result equals an uninterrupted build.
  const FootstepModel model = smallModel();
  const terrain::SafetyCostTable costs = smallCosts();
  const scenario::Scenario scene = smallMap(2);
  const terrain::TerrainMap map = terrain::rasterizeScenario(scene);
  const PlanRequest request = requestFor(scene, model);
  PlannerParameters p = smallParameters();
  FootstepPlanner planner(model, p);
  const PlanResult r = planner.plan(map, costs, request);
  ASSERT_EQ(r.status, PlanStatus::kOk) << describe(r);
  FootstepGraph& graph = planner.graph();
  const GoalStance goal = graph.goalStance(request.goal);
  const std::array<FootPose2D, 2> start{request.start_left, request.start_right};
  DijkstraHeuristic complete, cut;
  complete.build(graph, goal, start);
  cut.build(graph, goal, start, 0.0);  // stops at its first time check
  ASSERT_GT(complete.latticeNodeCount(), 0u);
  int checked = 0, lower = 0;
  for (const PlannedFootstep& step : r.full_plan) {
    LatticeState state;
    ASSERT_TRUE(graph.snap(step.pose, step.leg, &state));
    const double full = complete.latticeCostToGo(state);
    const double partial = cut.latticeCostToGo(state);
    EXPECT_LE(partial, full + 1e-9) << "step " << checked;
    lower += partial < full - 1e-9;
    ++checked;
  }
  cut.build(graph, goal, start);  // same terrain, goal and start: resumes, no budget
  EXPECT_TRUE(cut.reused());
  for (const PlannedFootstep& step : r.full_plan) {
    LatticeState state;
    graph.snap(step.pose, step.leg, &state);
    EXPECT_DOUBLE_EQ(cut.latticeCostToGo(state), complete.latticeCostToGo(state));
  }
  EXPECT_GE(checked, 3);
  RecordProperty("steps_below_complete_bound", lower);
}

TEST(PlannerOptimality, BoundsKeptAfterACostRoseAndRebuiltAfterOneFellStayOptimal) {
  // A raised cost keeps the heuristic (every bound stays below the new cost-to-go); a lowered or
  // forgotten one rebuilds it. Either way the replan costs what the exhaustive search finds, or at
  // most the reported bound (stale_heuristic_weight) times that while the kept values are stale.
  const FootstepModel model = smallModel();
  int kept = 0, compared = 0;
  for (const double stale_weight : {1.0, 1.05}) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const scenario::Scenario scene = smallMap(seed);
    const terrain::TerrainMap map = terrain::rasterizeScenario(scene);
    const PlanRequest request = requestFor(scene, model);
    PlannerParameters p = smallParameters();
    p.time_limit = 30.0;
    p.max_expansions = 5000000;
    p.obstacle_margin = 0.0;
    p.stale_heuristic_weight = stale_weight;
    p.stale_expansion_budget = 0;  // keep across every rise (the floor's rises the plan's every step)
    FootstepPlanner planner(model, p);
    terrain::SafetyCostTable costs = smallCosts();
    const PlanResult first = planner.plan(map, costs, request);
    if (first.status != PlanStatus::kOk) continue;
    const auto replan = [&](const terrain::SafetyCostTable& table, bool expect_kept, const std::string& what) {
      const PlanResult r = planner.plan(map, table, request);
      const std::string name = "seed " + std::to_string(seed) + ", stale weight " + std::to_string(stale_weight) +
                               ", " + what;
      EXPECT_EQ(r.statistics.heuristic_kept, expect_kept) << name;
      const double bound = expect_kept ? stale_weight : 1.0;
      EXPECT_DOUBLE_EQ(r.statistics.suboptimality_bound, bound) << name;
      FootstepGraph reference_graph(model, p);
      std::size_t settled = 0;
      const double optimum = exhaustiveDijkstra(reference_graph, map, table, request, &settled);
      if (std::isinf(optimum)) {
        EXPECT_NE(r.status, PlanStatus::kOk) << name;
        return;
      }
      ASSERT_EQ(r.status, PlanStatus::kOk) << name << ": " << describe(r);
      EXPECT_GE(r.statistics.path_cost, optimum - 1e-6) << name;
      EXPECT_LE(r.statistics.path_cost, bound * optimum + 1e-6) << name;
      expectValidPlan(r, request, model, p, map, table, name);
      kept += r.statistics.heuristic_kept;
      ++compared;
    };
    costs.set("floor", 0.9);  // every step on the floor costs more
    costs.set("metal_frame", 1.5);
    replan(costs, true, "floor and metal frame raised");
    costs.set("sponge", 0.3);
    replan(costs, false, "sponge lowered");
    costs.erase("board");
    replan(costs, false, "board forgotten");
  }
  }
  EXPECT_GE(compared, 18);
  EXPECT_GE(kept, 6);
}

TEST_F(PlannerOptimalityOnFig6, BoundsKeptAfterAFloorChangeNearTheStartRebuiltNearAFoothold) {
  // Fig. 6: a 0.2 m patch of free floor beside the start raised by 1 cm (a new cloud) keeps the
  // heuristic, the pit filled in beside the metal frame rebuilds it; each replan costs what a fresh
  // (optimal) planner finds on the new map, within the reported bound.
  PlannerParameters p;
  p.time_limit = 30.0;
  FootstepPlanner planner(model, p);
  ASSERT_EQ(planner.plan(map, costs, request).status, PlanStatus::kOk);
  const auto edit = [](terrain::TerrainMap m, double x, double y, int cells, float dz, const std::string& label) {
    int cx, cy;
    m.cellAt(x, y, &cx, &cy);
    const terrain::LabelId id = label.empty() ? terrain::kNoLabel : m.labelId(label);
    for (int iy = cy; iy < cy + cells; ++iy) {
      for (int ix = cx; ix < cx + cells; ++ix) {
        m.height()[m.index(ix, iy)] += dz;
        if (id != terrain::kNoLabel) m.label()[m.index(ix, iy)] = id;
      }
    }
    m.touch();
    return m;
  };
  const auto replan = [&](const terrain::TerrainMap& edited, bool expect_kept, const std::string& name) {
    const PlanResult r = planner.plan(edited, costs, request);
    FootstepPlanner fresh(model, p);
    const PlanResult reference = fresh.plan(edited, costs, request);
    EXPECT_EQ(r.statistics.heuristic_kept, expect_kept) << name;
    EXPECT_DOUBLE_EQ(r.statistics.suboptimality_bound, expect_kept ? p.stale_heuristic_weight : 1.0) << name;
    EXPECT_EQ(r.status, PlanStatus::kOk) << name << ": " << describe(r);
    EXPECT_EQ(reference.status, PlanStatus::kOk) << name;
    if (r.status == PlanStatus::kOk && reference.status == PlanStatus::kOk) {
      EXPECT_GE(r.statistics.path_cost, reference.statistics.path_cost - 1e-6) << name;
      EXPECT_LE(r.statistics.path_cost, r.statistics.suboptimality_bound * reference.statistics.path_cost + 1e-6)
          << name;
      expectValidPlan(r, request, model, p, edited, costs, name);
    }
    return r;
  };
  const terrain::TerrainMap raised = edit(map, -0.3, 0.3, 10, 0.01f, "");
  const PlanResult near_start = replan(raised, true, "floor patch beside the start");
  // The pit between the floor and the metal frame filled up to the floor: a cheaper crossing.
  const terrain::TerrainMap filled = edit(map, 1.1, 0.3, 15, 0.0f, "floor");
  const PlanResult bridged = replan(filled, false, "pit filled beside the metal frame");
  EXPECT_LE(bridged.statistics.path_cost, near_start.statistics.path_cost + 1e-6);
}

TEST_F(PlannerOptimalityOnFig6, NewParametersNeverKeepTheOldBounds) {
  // Bounds built with w_s = 0 are far below the cost-to-go with w_s = 1: after setParameters the
  // heuristic starts afresh (even when the new graph lands at the old one's address).
  PlannerParameters p;
  p.time_limit = 30.0;
  FootstepPlanner fresh(model, p);
  const PlanResult reference = fresh.plan(map, costs, request);
  ASSERT_EQ(reference.status, PlanStatus::kOk);
  PlannerParameters off = p;
  off.safety_weight = 0.0;
  FootstepPlanner planner(model, off);
  ASSERT_EQ(planner.plan(map, costs, request).status, PlanStatus::kOk);
  for (int i = 0; i < 3; ++i) {  // back and forth: graphs may reuse freed addresses
    ASSERT_TRUE(planner.setParameters(i % 2 == 0 ? p : off));
    const PlanResult r = planner.plan(map, costs, request);
    ASSERT_EQ(r.status, PlanStatus::kOk) << i;
    EXPECT_FALSE(r.statistics.heuristic_kept) << i;
    EXPECT_DOUBLE_EQ(r.statistics.suboptimality_bound, 1.0) << i;
    if (i % 2 == 0) {
      EXPECT_NEAR(r.statistics.path_cost, reference.statistics.path_cost, 1e-6) << i;
      EXPECT_EQ(r.statistics.expansions, reference.statistics.expansions) << i;
    }
  }
}

TEST(PlannerOptimality, AChangeWithinAStrideOfAHeightStepRebuilds) {
  // The exact lattice steps drop long strides between footholds of different heights, so a free
  // floor change within a stride of a 5 cm floor-coloured plateau rebuilds the heuristic; the
  // replan costs what a fresh planner finds.
  const FootstepModel model = chidori();
  scenario::Scenario scene = planner_scenes::fig6();
  scene.objects.push_back(planner_scenes::box("plateau", "floor", 0.9, -0.9, 0.8, 0.8, 0.05));
  const terrain::TerrainMap map = terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2});
  const terrain::SafetyCostTable costs = planner_scenes::fig6Costs();
  const PlanRequest request = requestFor(scene, model);
  PlannerParameters p;
  p.time_limit = 30.0;
  FootstepPlanner planner(model, p);
  ASSERT_EQ(planner.plan(map, costs, request).status, PlanStatus::kOk);
  // A 0.2 m patch of the plateau's top lowered to the floor, 0.3 m inside its edge.
  terrain::TerrainMap edited = map;
  int cx, cy;
  ASSERT_TRUE(edited.cellAt(0.8, -0.9, &cx, &cy));
  for (int iy = cy; iy < cy + 10; ++iy) {
    for (int ix = cx; ix < cx + 10; ++ix) edited.height()[edited.index(ix, iy)] = 0.0f;
  }
  edited.touch();
  const PlanResult r = planner.plan(edited, costs, request);
  EXPECT_FALSE(r.statistics.heuristic_kept);
  FootstepPlanner fresh(model, p);
  const PlanResult reference = fresh.plan(edited, costs, request);
  ASSERT_EQ(r.status, PlanStatus::kOk) << describe(r);
  ASSERT_EQ(reference.status, PlanStatus::kOk);
  EXPECT_NEAR(r.statistics.path_cost, reference.statistics.path_cost, 1e-6);
}

TEST_F(PlannerOptimalityOnFig6, AKeptHeuristicIsDroppedWhenThePlanRoseOrItsSearchOutgrewTheBudget) {
  // Fig. 6, whose plan crosses on the metal frame. A rise elsewhere (the sponge) keeps the heuristic
  // unless its search outgrows stale_expansion_budget (1 here: it must then rebuild and search
  // again); a rise on the plan's own metal frame past the stale bound rebuilds it at once. With
  // the budget 0 both keep it (bound 1.05). Every replan costs what a fresh planner finds, within
  // the reported bound.
  PlannerParameters p;
  p.time_limit = 30.0;
  p.max_expansions = 2000000;
  struct Case {
    const char* material;
    double cost;
    std::uint32_t budget;
    bool kept;
    bool rebuilt;
  };
  for (const Case c : {Case{"sponge", 9.5, 0, true, false}, Case{"sponge", 9.5, 1, false, true},
                       Case{"metal_frame", 4.0, 0, true, false}, Case{"metal_frame", 4.0, 5000, false, false}}) {
    terrain::SafetyCostTable dearer = costs;
    dearer.set(c.material, c.cost);
    FootstepPlanner fresh(model, p);
    const PlanResult reference = fresh.plan(map, dearer, request);
    ASSERT_EQ(reference.status, PlanStatus::kOk);
    PlannerParameters q = p;
    q.stale_expansion_budget = c.budget;
    FootstepPlanner planner(model, q);
    const PlanResult first = planner.plan(map, costs, request);
    ASSERT_EQ(first.status, PlanStatus::kOk);
    ASSERT_GE(countMaterial(first.full_plan, "metal_frame"), 1);
    const PlanResult r = planner.plan(map, dearer, request);
    const std::string name = std::string(c.material) + " dearer, budget " + std::to_string(c.budget);
    ASSERT_EQ(r.status, PlanStatus::kOk) << name << ": " << describe(r);
    EXPECT_EQ(r.statistics.heuristic_kept, c.kept) << name;
    EXPECT_EQ(r.statistics.heuristic_rebuilt, c.rebuilt) << name;
    EXPECT_DOUBLE_EQ(r.statistics.suboptimality_bound, c.kept ? q.stale_heuristic_weight : 1.0) << name;
    if (c.rebuilt) {
      EXPECT_GT(r.statistics.expansions, r.full_plan.size()) << name;  // both searches counted
    }
    EXPECT_GE(r.statistics.path_cost, reference.statistics.path_cost - 1e-6) << name;
    EXPECT_LE(r.statistics.path_cost, r.statistics.suboptimality_bound * reference.statistics.path_cost + 1e-6) << name;
    expectValidPlan(r, request, model, q, map, dearer, name);
    const PlanStatistics& s = r.statistics;
    EXPECT_NEAR(s.time_terrain + s.time_safety + s.time_heuristic + s.time_search, s.time_total, 1e-6) << name;
  }
}

TEST(PlannerOptimality, FrontierBoundOfEveryStateStaysBelowItsExactCostToGo) {
  // The lattice search stops at the plan's cost; every state it has not settled gets the frontier
  // bound (frontier - the bound from the start: cell, turning and body point). Against the search
  // run to exhaustion, no state's value may be higher, and settled ones must be equal.
  const FootstepModel model = smallModel();
  const terrain::SafetyCostTable costs = smallCosts();
  int states = 0, bounded = 0;
  for (std::uint64_t seed : {1u, 2u, 4u}) {
    SmallMapPlan planned(model, costs, seed);
    if (planned.result.status != PlanStatus::kOk) continue;
    const terrain::TerrainMap& map = planned.map;
    const int heading_count = planned.parameters.heading_count;
    FootstepGraph& graph = planned.planner.graph();
    const PlanRequest& request = planned.request;
    const GoalStance goal = graph.goalStance(request.goal);
    const std::array<FootPose2D, 2> start{request.start_left, request.start_right};
    DijkstraHeuristic stopped, exhausted;
    stopped.build(graph, goal, start);
    exhausted.build(graph, goal, start);
    exhausted.extendTo(graph, std::numeric_limits<float>::max(), 1e9);
    ASSERT_TRUE(exhausted.latticeComplete());
    EXPECT_LT(stopped.latticeSettledCount(), exhausted.latticeSettledCount()) << "seed " << seed;
    for (int iy = 0; iy < map.sizeY(); ++iy) {
      for (int ix = 0; ix < map.sizeX(); ++ix) {
        for (int h = 0; h < heading_count; ++h) {
          for (Leg leg : {Leg::kLeft, Leg::kRight}) {
            const LatticeState state{ix, iy, h, leg};
            bool settled = false;
            const double exact = exhausted.latticeCostToGo(state);
            const double value = stopped.latticeCostToGo(state, &settled);
            if (std::isinf(exact)) continue;
            ++states;
            if (settled) {
              EXPECT_NEAR(value, exact, 1e-5) << "seed " << seed << " " << ix << " " << iy << " " << h;
            } else {
              EXPECT_LE(value, exact + 1e-5) << "seed " << seed << " " << ix << " " << iy << " " << h;
              bounded += value > 0.0;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(states, 1000);
  EXPECT_GT(bounded, 100);  // the bound is not trivially 0
}
