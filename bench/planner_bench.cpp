// Footstep planner benchmark (run a Release build): the paper's Fig. 6 scene with the paper's
// heuristic (Eq. 10) and ours, each with and without safety cost, an 8 m x 8 m map with mixed
// footholds, replans after a cost or map change, Fig. 9 cold and through its ascertainments, and
// jsk_footstep_planner's goal grid (flat ground and the Fig. 6 scene). Headline figures are cold
// plans (a fresh planner: what a first plan on a new map, cost table or goal costs); warm replans
// have their own keys. Prints medians, expansions and ratios; the last line is key=value pairs.
#include "planner_scenes.hpp"

#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include "safe_locomotion/scenario/scenario.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

using namespace safe_locomotion;
using namespace safe_locomotion::planner;

namespace {

struct Measured {
  double median_ms{0.0};  ///< cold: median over fresh planners
  double min_ms{0.0};
  double warm_ms{0.0};    ///< median of the replans of the same request by the last of them
  PlanResult last;        ///< the last cold plan
  PlanResult warm;        ///< the last warm replan
  int uses_sponge{0};
  int uses_metal{0};
};

using planner_scenes::requestFor;
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1))];
}

/// `cold` first plans, each by a fresh planner (sole cache, heuristic and tables built from
/// scratch), then `warm` replans of the same request by the last planner (cache and heuristic kept,
/// as for a robot replanning towards the same goal on the same map).
Measured run(const FootstepModel& model, PlannerParameters p, const terrain::TerrainMap& map,
             const terrain::SafetyCostTable& costs, const PlanRequest& request, int cold, int warm) {
  std::vector<double> cold_ms, warm_ms;
  Measured m;
  std::unique_ptr<FootstepPlanner> planner;
  for (int i = 0; i < std::max(1, cold); ++i) {
    planner = std::make_unique<FootstepPlanner>(model, p);
    const Clock::time_point t0 = Clock::now();
    m.last = planner->plan(map, costs, request);
    cold_ms.push_back(msSince(t0));
  }
  for (int i = 0; i < warm; ++i) {
    const Clock::time_point t0 = Clock::now();
    m.warm = planner->plan(map, costs, request);
    warm_ms.push_back(msSince(t0));
  }
  m.median_ms = median(cold_ms);
  m.min_ms = *std::min_element(cold_ms.begin(), cold_ms.end());
  m.warm_ms = median(warm_ms);
  for (const auto& s : m.last.full_plan) {
    m.uses_sponge += s.material == "sponge";
    m.uses_metal += s.material == "metal_frame";
  }
  return m;
}

void print(const char* name, const Measured& m) {
  const PlanStatistics& s = m.last.statistics;
  std::printf("%-44s %-12s cold median %9.2f ms  min %9.2f ms  warm %8.3f ms  steps %3zu  cost %7.2f  expansions %8u  "
              "generated %9u  reopened %6u  sole queries %8u  lattice settled %8u  terrain %6.2f ms  safety %6.2f ms  "
              "heuristic %6.2f ms  search %7.2f ms  sponge %d metal %d  (warm: %s, %u expansions)\n",
              name, statusName(m.last.status), m.median_ms, m.min_ms, m.warm_ms, m.last.full_plan.size(), s.path_cost,
              s.expansions, s.generated, s.reopened, s.sole_queries, s.lattice_settled, 1e3 * s.time_terrain,
              1e3 * s.time_safety, 1e3 * s.time_heuristic, 1e3 * s.time_search, m.uses_sponge, m.uses_metal,
              statusName(m.warm.status), m.warm.statistics.expansions);
}

/// jsk_footstep_planner's benchmark goals: x, y in [-3, 3] m every 0.5 m, 8 headings (1352), from
/// a stance at the origin heading +x. Every `stride`-th goal only when stride > 1.
std::vector<StancePose> jskGoals(int stride) {
  std::vector<StancePose> goals;
  int k = 0;
  for (int ix = -6; ix <= 6; ++ix) {
    for (int iy = -6; iy <= 6; ++iy) {
      for (int h = 0; h < 8; ++h, ++k) {
        if (k % std::max(1, stride) == 0) goals.push_back({0.5 * ix, 0.5 * iy, h * M_PI / 4.0});
      }
    }
  }
  return goals;
}

struct GridFigures {
  std::vector<double> cold_ms;   ///< every plan's wall time
  std::vector<double> steps;     ///< OK plans
  std::vector<double> position_error_cm;  ///< OK plans: final mid-point to the goal
  int plans{0};
  int ok{0};
  int timeouts{0};               ///< time limit reached (PARTIAL_PLAN or TIMEOUT)
  int refused{0};                ///< GOAL_IN_OBSTACLE, GOAL_OFF_MAP, NO_PATH
  int errors{0};                 ///< any other status
  int limit_violations{0};       ///< steps outside the model's limits
  int cost_mismatches{0};        ///< warm replan's cost differs from the cold plan's
  int heading_off{0};            ///< OK plans ending with a foot more than half a heading bin (5.5 deg) off the goal heading
  double worst_bound{1.0};       ///< largest suboptimality bound reported
};

/// Plans every goal cold (a fresh planner per goal, `limit` [s]), then once warm to compare costs.
GridFigures runGrid(const FootstepModel& model, PlannerParameters p, const terrain::TerrainMap& map,
                    const terrain::SafetyCostTable& costs, const StancePose& start, const std::vector<StancePose>& goals,
                    double limit) {
  GridFigures g;
  p.time_limit = limit;
  PlanRequest request;
  request.start_left = stanceFoot(start, Leg::kLeft, model.nominal_separation);
  request.start_right = stanceFoot(start, Leg::kRight, model.nominal_separation);
  for (const StancePose& goal : goals) {
    request.goal = {start.x + goal.x, start.y + goal.y, goal.yaw};
    FootstepPlanner planner(model, p);
    const Clock::time_point t0 = Clock::now();
    const PlanResult r = planner.plan(map, costs, request);
    g.cold_ms.push_back(msSince(t0));
    ++g.plans;
    switch (r.status) {
      case PlanStatus::kOk: ++g.ok; break;
      case PlanStatus::kTimeout: ++g.timeouts; break;
      case PlanStatus::kPartialPlan: ++g.timeouts; break;
      case PlanStatus::kGoalInObstacle: case PlanStatus::kGoalOffMap: case PlanStatus::kNoPath: ++g.refused; break;
      default: ++g.errors; std::printf("grid goal (%.1f, %.1f, %.2f): %s %s\n", goal.x, goal.y, goal.yaw,
                                       statusName(r.status), r.message.c_str());
    }
    FootPose2D feet[2] = {request.start_left, request.start_right};
    for (const PlannedFootstep& step : r.full_plan) {
      const auto i = static_cast<std::size_t>(step.leg);
      if (!withinStepLimits(model, feet[1 - i], step.pose, step.leg)) ++g.limit_violations;
      feet[i] = step.pose;
    }
    if (r.status != PlanStatus::kOk) continue;
    g.worst_bound = std::max(g.worst_bound, r.statistics.suboptimality_bound);
    g.steps.push_back(static_cast<double>(r.full_plan.size()));
    g.position_error_cm.push_back(100.0 * r.best_distance_to_goal);
    // Both final feet: the closing step lands on the snapped goal foot, the foot before it only
    // within the yaw tolerance.
    FootPose2D last_feet[2] = {request.start_left, request.start_right};
    for (const PlannedFootstep& step : r.full_plan) last_feet[static_cast<std::size_t>(step.leg)] = step.pose;
    if (std::abs(wrapAngle(last_feet[0].yaw - request.goal.yaw)) > 5.5 * M_PI / 180.0 ||
        std::abs(wrapAngle(last_feet[1].yaw - request.goal.yaw)) > 5.5 * M_PI / 180.0) {
      ++g.heading_off;
    }
    const PlanResult warm = planner.plan(map, costs, request);
    if (warm.status != PlanStatus::kOk || std::abs(warm.statistics.path_cost - r.statistics.path_cost) > 1e-6) {
      ++g.cost_mismatches;
    }
  }
  return g;
}

void printGrid(const char* name, const GridFigures& g) {
  std::printf("%-44s %d plans: %d OK, %d time limit, %d refused (goal unusable or no path), %d errors; cold median "
              "%.1f ms, p90 %.1f ms, max %.1f ms; median %.0f steps; %d steps outside the limits, %d warm/cold cost "
              "mismatches, %d plans ending with a foot > 5.5 deg off the goal heading, final position error median %.1f cm; "
              "largest suboptimality bound %.2f\n",
              name, g.plans, g.ok, g.timeouts, g.refused, g.errors, median(g.cold_ms), percentile(g.cold_ms, 0.9),
              g.cold_ms.empty() ? 0.0 : *std::max_element(g.cold_ms.begin(), g.cold_ms.end()), median(g.steps),
              g.limit_violations, g.cost_mismatches, g.heading_off, median(g.position_error_cm), g.worst_bound);
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  // `--full`: the whole goal grid (1352 goals, several minutes); by default every 28th (49 goals).
  std::vector<std::string> args;
  bool full_grid = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--full") full_grid = true;
    else args.emplace_back(argv[i]);
  }
  const auto arg = [&](std::size_t i) { return i < args.size() ? args[i].c_str() : nullptr; };
  const std::string model_file = arg(0) ? arg(0) : "config/chidori_footsteps.yaml";
  const int repetitions = arg(1) ? std::max(1, std::atoi(arg(1))) : 5;  // warm replans
  const double slow_limit = arg(2) ? std::atof(arg(2)) : 30.0;
  const std::string parameter_file = arg(3) ? arg(3) : "config/footstep_planner.yaml";
  const int grid_stride = full_grid ? 1 : (arg(4) ? std::max(1, std::atoi(arg(4))) : 28);  // 1: the whole goal grid
  const int cold = arg(5) ? std::max(1, std::atoi(arg(5))) : 3;  // fresh planners per figure
  const FootstepModel model = loadFootstepModel(model_file);
  const PlannerParameters defaults = loadPlannerParameters(parameter_file);

  const scenario::Scenario fig6 = planner_scenes::fig6();
  const Clock::time_point t0 = Clock::now();
  const terrain::TerrainMap fig6_map = terrain::rasterizeScenario(fig6, terrain::RasterOptions{0.02, 0.2});
  const double fig6_raster_ms = msSince(t0);
  const terrain::SafetyCostTable fig6_costs = planner_scenes::fig6Costs();
  const PlanRequest fig6_request = requestFor(fig6, model);
  std::printf("Fig. 6 scene: %d x %d cells at %.2f m (rasterised in %.1f ms), start-goal %.2f m\n", fig6_map.sizeX(),
              fig6_map.sizeY(), fig6_map.resolution(), fig6_raster_ms, 2.5);

  PlannerParameters ours = defaults;
  ours.time_limit = slow_limit;
  PlannerParameters ours_off = ours;
  ours_off.safety_weight = 0.0;
  PlannerParameters paper = ours;
  paper.heuristic = HeuristicMode::kPaper;
  PlannerParameters paper_off = paper;
  paper_off.safety_weight = 0.0;
  PlannerParameters step_only = ours;  // Fig. 6 (b): safety in g, step-only h
  step_only.heuristic = HeuristicMode::kStep;

  const Measured m_safety = run(model, ours, fig6_map, fig6_costs, fig6_request, cold, repetitions);
  const Measured m_nosafety = run(model, ours_off, fig6_map, fig6_costs, fig6_request, cold, repetitions);
  // The paper's and the step heuristic keep nothing between plans: one plan each, no replans.
  const Measured m_paper = run(model, paper, fig6_map, fig6_costs, fig6_request, 1, 0);
  const Measured m_paper_off = run(model, paper_off, fig6_map, fig6_costs, fig6_request, 1, 0);
  const Measured m_step = run(model, step_only, fig6_map, fig6_costs, fig6_request, 1, 0);
  PlannerParameters weighted = ours;  // weighted A*: cost <= epsilon * optimal
  weighted.heuristic_weight = 2.0;
  const Measured m_weighted = run(model, weighted, fig6_map, fig6_costs, fig6_request, cold, repetitions);
  // Baseline in the same run: the grid bounds alone (lattice_resolution 0, the heuristic before the
  // lattice search).
  PlannerParameters grid_only = ours;
  grid_only.lattice_resolution = 0.0;
  PlannerParameters grid_only_off = grid_only;
  grid_only_off.safety_weight = 0.0;
  const Measured m_grid = run(model, grid_only, fig6_map, fig6_costs, fig6_request, std::max(1, cold / 2), repetitions);
  const Measured m_grid_off = run(model, grid_only_off, fig6_map, fig6_costs, fig6_request, std::max(1, cold / 2), repetitions);
  print("fig6 dijkstra heuristic, safety on", m_safety);
  print("fig6 dijkstra heuristic, safety off", m_nosafety);
  print("fig6 paper heuristic (Eq. 10), safety on", m_paper);
  print("fig6 paper heuristic (Eq. 10), safety off", m_paper_off);
  print("fig6 step heuristic, safety in g (Fig. 6b)", m_step);
  print("fig6 weighted A* (epsilon 2), safety on", m_weighted);
  print("fig6 grid bounds only (baseline), safety on", m_grid);
  print("fig6 grid bounds only (baseline), safety off", m_grid_off);

  // Replans on a planner that has planned this request before: after one material's cost changed
  // (an ascertainment), and after a cloud changed the map near the robot (a 0.2 m patch beside the
  // start feet raised by 1 cm).
  double cost_change_ms = 0.0, map_change_ms = 0.0;
  PlanResult cost_change, map_change;
  {
    std::vector<double> cost_ms, map_ms;
    for (int i = 0; i < cold; ++i) {
      FootstepPlanner planner(model, ours);
      planner.plan(fig6_map, fig6_costs, fig6_request);
      terrain::SafetyCostTable changed = fig6_costs;
      changed.set("metal_frame", 2.35 + 0.01 * (i + 1));
      Clock::time_point t = Clock::now();
      cost_change = planner.plan(fig6_map, changed, fig6_request);
      cost_ms.push_back(msSince(t));
      terrain::TerrainMap edited = fig6_map;
      int cx, cy;
      edited.cellAt(-0.3, 0.3, &cx, &cy);
      for (int y = cy; y < cy + 10; ++y) {
        for (int x = cx; x < cx + 10; ++x) edited.height()[edited.index(x, y)] += 0.01f;
      }
      edited.touch();
      t = Clock::now();
      map_change = planner.plan(edited, changed, fig6_request);
      map_ms.push_back(msSince(t));
    }
    cost_change_ms = median(cost_ms);
    map_change_ms = median(map_ms);
    std::printf("fig6 replan after a material's cost changed: %s, %.1f ms, cost %.2f, heuristic %s; after a map change "
                "near the robot: %s, %.1f ms, cost %.2f, heuristic %s\n",
                statusName(cost_change.status), cost_change_ms, cost_change.statistics.path_cost,
                cost_change.statistics.heuristic_kept ? "kept" : "rebuilt", statusName(map_change.status), map_change_ms,
                map_change.statistics.path_cost, map_change.statistics.heuristic_kept ? "kept" : "rebuilt");
  }

  // A new goal on a map planned before.
  double new_goal_ms = 0.0;
  PlanResult new_goal;
  {
    std::vector<double> goal_ms;
    PlanRequest other_goal = fig6_request;
    other_goal.goal.y += 0.5;
    for (int i = 0; i < cold; ++i) {
      FootstepPlanner planner(model, ours);
      planner.plan(fig6_map, fig6_costs, fig6_request);
      const Clock::time_point t = Clock::now();
      new_goal = planner.plan(fig6_map, fig6_costs, other_goal);
      goal_ms.push_back(msSince(t));
    }
    new_goal_ms = median(goal_ms);
    std::printf("fig6 new goal 0.5 m aside on the planned map: %s, %.1f ms\n", statusName(new_goal.status), new_goal_ms);
  }

  const scenario::Scenario large = planner_scenes::largeMap(64, 7);
  const terrain::TerrainMap large_map = terrain::rasterizeScenario(large);
  const terrain::SafetyCostTable large_costs = planner_scenes::largeMapCosts();
  const PlanRequest large_request = requestFor(large, model);
  const int large_cold = std::max(1, cold / 2);
  const Measured m_large = run(model, ours, large_map, large_costs, large_request, large_cold, std::max(3, repetitions / 3));
  const Measured m_large_weighted =
      run(model, weighted, large_map, large_costs, large_request, large_cold, std::max(3, repetitions / 3));
  std::printf("large map: %d x %d cells, %zu footholds\n", large_map.sizeX(), large_map.sizeY(), large.objects.size() - 1);
  print("large 8x8 m, dijkstra heuristic, safety on", m_large);
  print("large 8x8 m, weighted A* (epsilon 2)", m_large_weighted);

  // The shipped world config/worlds/fig6.yaml (a geometric debris band), when present.
  Measured m_file_on, m_file_off;
  bool have_file = false;
  try {
    const scenario::Scenario file = scenario::loadScenario("config/worlds/fig6.yaml");
    const terrain::TerrainMap file_map = terrain::rasterizeScenario(file);
    terrain::SafetyCostTable file_costs = fig6_costs;
    file_costs.set("debris", 0.0);
    const PlanRequest file_request = requestFor(file, model);
    PlannerParameters file_on = ours;
    file_on.max_expansions = 2000000;
    PlannerParameters file_off = file_on;
    file_off.safety_weight = 0.0;
    m_file_on = run(model, file_on, file_map, file_costs, file_request, cold, std::max(3, repetitions / 3));
    m_file_off = run(model, file_off, file_map, file_costs, file_request, cold, std::max(3, repetitions / 3));
    print("fig6.yaml dijkstra heuristic, safety on", m_file_on);
    print("fig6.yaml dijkstra heuristic, safety off", m_file_off);
    have_file = true;
  } catch (const std::exception& e) {
    std::printf("config/worlds/fig6.yaml not planned: %s\n", e.what());
  }

  // Fig. 9 (config/worlds/fig9.yaml, Table IV's costs known) cold; then the paper's sequence on one
  // planner: both crossings unknown (cost 0), the sponge's cost known, then the metal frame's (each
  // a rise: the heuristic is kept until its search outgrows stale_expansion_budget).
  Measured m_fig9;
  double fig9_sponge_ms = -1.0, fig9_metal_ms = -1.0;
  PlanResult fig9_sponge, fig9_metal;
  try {
    const scenario::Scenario scene = scenario::loadScenario("config/worlds/fig9.yaml");
    const terrain::TerrainMap map = terrain::rasterizeScenario(scene);
    terrain::SafetyCostTable unknown;
    for (const auto& material : scene.materials) {
      if (material.first != "sponge" && material.first != "metal_frame") unknown.set(material.first, 0.0);
    }
    terrain::SafetyCostTable known = unknown;
    known.set("sponge", 8.59);
    known.set("metal_frame", 2.35);
    const PlanRequest request = requestFor(scene, model);
    m_fig9 = run(model, ours, map, known, request, cold, std::max(3, repetitions / 3));
    print("fig9.yaml dijkstra heuristic, costs known", m_fig9);
    std::vector<double> sponge_ms, metal_ms;
    for (int i = 0; i < cold; ++i) {
      FootstepPlanner planner(model, ours);
      terrain::SafetyCostTable costs = unknown;
      planner.plan(map, costs, request);
      costs.set("sponge", 8.59);
      Clock::time_point t = Clock::now();
      fig9_sponge = planner.plan(map, costs, request);
      sponge_ms.push_back(msSince(t));
      costs.set("metal_frame", 2.35);
      t = Clock::now();
      fig9_metal = planner.plan(map, costs, request);
      metal_ms.push_back(msSince(t));
    }
    fig9_sponge_ms = median(sponge_ms);
    fig9_metal_ms = median(metal_ms);
    std::printf("fig9 replan after the sponge's cost: %s, %.1f ms, %u expansions, cost %.2f, heuristic %s; after the "
                "metal frame's: %s, %.1f ms, %u expansions, cost %.2f, heuristic %s\n",
                statusName(fig9_sponge.status), fig9_sponge_ms, fig9_sponge.statistics.expansions,
                fig9_sponge.statistics.path_cost,
                fig9_sponge.statistics.heuristic_rebuilt ? "rebuilt past the budget"
                                                          : (fig9_sponge.statistics.heuristic_kept ? "kept" : "rebuilt"),
                statusName(fig9_metal.status), fig9_metal_ms, fig9_metal.statistics.expansions,
                fig9_metal.statistics.path_cost,
                fig9_metal.statistics.heuristic_rebuilt ? "rebuilt past the budget"
                                                         : (fig9_metal.statistics.heuristic_kept ? "kept" : "rebuilt"));
  } catch (const std::exception& e) {
    std::printf("config/worlds/fig9.yaml not planned: %s\n", e.what());
  }

  // jsk_footstep_planner's goal grid, cold, 10 s per plan: on flat ground (no safety cost there),
  // and on the Fig. 6 scene with safety cost, its floor widened to hold the grid (the pit band and
  // both footholds where they are; goals in the pit are refused, not planned).
  const std::vector<StancePose> goals = jskGoals(grid_stride);
  const terrain::TerrainMap flat_map = terrain::rasterizeScenario(planner_scenes::floorOnly(7.2, 7.2, 0.0, 0.0));
  terrain::SafetyCostTable flat_costs;
  flat_costs.set("floor", 0.0);
  // A request whose goal is the start stance, cold, on the grid's floor.
  double at_goal_ms = 0.0;
  {
    std::vector<double> at_ms;
    PlanRequest at_goal;
    at_goal.start_left = stanceFoot({0.0, 0.0, 0.0}, Leg::kLeft, model.nominal_separation);
    at_goal.start_right = stanceFoot({0.0, 0.0, 0.0}, Leg::kRight, model.nominal_separation);
    at_goal.goal = {0.0, 0.0, 0.0};
    for (int i = 0; i < cold; ++i) {
      FootstepPlanner fresh(model, defaults);
      const Clock::time_point t = Clock::now();
      const PlanResult r = fresh.plan(flat_map, flat_costs, at_goal);
      at_ms.push_back(msSince(t));
      if (r.status != PlanStatus::kOk || !r.full_plan.empty()) std::printf("at-goal request: %s\n", r.message.c_str());
    }
    at_goal_ms = median(at_ms);
    std::printf("request at the start stance, 7.2 m floor, cold: %.2f ms\n", at_goal_ms);
  }
  const GridFigures jsk = runGrid(model, defaults, flat_map, flat_costs, {0.0, 0.0, 0.0}, goals, 10.0);
  printGrid("jsk goal grid, flat ground, cold", jsk);
  scenario::Scenario wide_fig6 = planner_scenes::fig6();
  wide_fig6.floor.size = Eigen::Vector2d(7.2, 7.2);
  wide_fig6.floor.center = Eigen::Vector2d(0.0, 0.0);
  const terrain::TerrainMap wide_fig6_map = terrain::rasterizeScenario(wide_fig6);
  const GridFigures fig6_grid = runGrid(model, defaults, wide_fig6_map, fig6_costs, {0.0, 0.0, 0.0}, goals, 10.0);
  printGrid("jsk goal grid, Fig. 6 scene, safety on, cold", fig6_grid);
  std::printf("jsk_footstep_planner on that grid (flat, its own benchmark, measured on this machine kind): median "
              "146 ms, p90 664 ms, 5 timeouts; ours / peer: median %.2f, p90 %.2f\n",
              median(jsk.cold_ms) / 146.0, percentile(jsk.cold_ms, 0.9) / 664.0);

  const double ratio = m_safety.median_ms / std::max(1e-6, m_nosafety.median_ms);
  const double speedup = m_grid.median_ms / std::max(1e-6, m_safety.median_ms);
  std::printf("cold, against the grid bounds alone in this run: safety on %.1fx faster (%u -> %u expansions), safety "
              "off %.1fx\n",
              speedup, m_grid.last.statistics.expansions, m_safety.last.statistics.expansions,
              m_grid_off.median_ms / std::max(1e-6, m_nosafety.median_ms));
  std::printf("paper Fig. 6: 20.1 s (b) / 18.2 s (c) with safety cost vs 0.098 s without (ratio ~185)\n");
  std::printf("cold speed-up over the paper's 18.2 s: %.0fx\n", 18200.0 / std::max(1e-6, m_safety.median_ms));
  std::printf("fig6_safety_ms=%.3f fig6_nosafety_ms=%.3f safety_ratio=%.2f fig6_warm_ms=%.3f fig6_nosafety_warm_ms=%.3f "
              "paper_heuristic_fig6_ms=%.3f paper_heuristic_nosafety_ms=%.3f step_heuristic_safety_ms=%.3f "
              "fig6_steps=%zu fig6_expansions=%u fig6_cold_ms=%.3f fig6_lattice_settled=%u cost_change_replan_ms=%.3f "
              "map_change_replan_ms=%.3f weighted2_fig6_ms=%.3f weighted2_fig6_cost=%.2f large_map_ms=%.1f "
              "large_map_warm_ms=%.3f large_map_status=%s large_map_steps=%zu large_map_expansions=%u "
              "large_map_cold_ms=%.1f grid_only_fig6_ms=%.3f speedup_vs_grid_only=%.1f weighted2_large_map_ms=%.3f "
              "weighted2_large_map_steps=%zu fig6_file_safety_ms=%.3f fig6_file_nosafety_ms=%.3f "
              "fig6_file_safety_steps=%zu jsk_grid_plans=%d jsk_grid_cold_median_ms=%.1f jsk_grid_cold_p90_ms=%.1f "
              "jsk_grid_cold_max_ms=%.1f jsk_grid_timeouts=%d jsk_grid_errors=%d jsk_grid_median_steps=%.0f "
              "fig6_grid_cold_median_ms=%.1f fig6_grid_cold_p90_ms=%.1f fig6_grid_timeouts=%d fig6_grid_errors=%d "
              "grid_limit_violations=%d grid_cost_mismatches=%d grid_heading_off=%d grid_worst_bound=%.3f at_goal_cold_ms=%.3f "
              "new_goal_replan_ms=%.1f fig9_cold_ms=%.1f fig9_expansions=%u fig9_after_sponge_ms=%.1f "
              "fig9_after_sponge_expansions=%u fig9_after_metal_ms=%.1f fig9_after_metal_expansions=%u "
              "fig9_after_metal_cost=%.2f fig9_cost=%.2f peak_rss_mb=%.1f\n",
              m_safety.median_ms, m_nosafety.median_ms, ratio, m_safety.warm_ms, m_nosafety.warm_ms, m_paper.median_ms,
              m_paper_off.median_ms, m_step.median_ms, m_safety.last.full_plan.size(),
              m_safety.last.statistics.expansions, m_safety.median_ms, m_safety.last.statistics.lattice_settled,
              cost_change_ms, map_change_ms, m_weighted.median_ms, m_weighted.last.statistics.path_cost,
              m_large.median_ms, m_large.warm_ms, statusName(m_large.last.status), m_large.last.full_plan.size(),
              m_large.last.statistics.expansions, m_large.median_ms, m_grid.median_ms, speedup,
              m_large_weighted.median_ms, m_large_weighted.last.full_plan.size(),
              have_file ? m_file_on.median_ms : -1.0, have_file ? m_file_off.median_ms : -1.0,
              m_file_on.last.full_plan.size(), jsk.plans, median(jsk.cold_ms), percentile(jsk.cold_ms, 0.9),
              jsk.cold_ms.empty() ? 0.0 : *std::max_element(jsk.cold_ms.begin(), jsk.cold_ms.end()), jsk.timeouts,
              jsk.errors, median(jsk.steps), median(fig6_grid.cold_ms), percentile(fig6_grid.cold_ms, 0.9),
              fig6_grid.timeouts, fig6_grid.errors, jsk.limit_violations + fig6_grid.limit_violations,
              jsk.cost_mismatches + fig6_grid.cost_mismatches, jsk.heading_off + fig6_grid.heading_off,
              std::max(jsk.worst_bound, fig6_grid.worst_bound), at_goal_ms, new_goal_ms, m_fig9.median_ms, m_fig9.last.statistics.expansions, fig9_sponge_ms,
              fig9_sponge.statistics.expansions, fig9_metal_ms, fig9_metal.statistics.expansions,
              fig9_metal.statistics.path_cost, m_fig9.last.statistics.path_cost, peakRssMb());
  return 0;
}
