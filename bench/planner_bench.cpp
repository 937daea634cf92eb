// Footstep planner benchmark (run a Release build): the paper's Fig. 6 scene with the paper's
// heuristic (Eq. 10) and ours, each with and without safety cost, and an 8 m x 8 m map with mixed
// footholds. Prints medians, expansions and ratios; the last line is key=value pairs.
#include "../test/planner/planner_scenes.hpp"

#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include "safe_locomotion/scenario/scenario.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

using namespace safe_locomotion;
using namespace safe_locomotion::planner;

namespace {

struct Measured {
  double median_ms{0.0};
  double min_ms{0.0};
  double cold_ms{0.0};  ///< the untimed first plan of the planner
  PlanResult last;
  int uses_sponge{0};
  int uses_metal{0};
};

using planner_scenes::requestFor;

Measured run(const FootstepModel& model, PlannerParameters p, const terrain::TerrainMap& map,
             const terrain::SafetyCostTable& costs, const PlanRequest& request, int repetitions, bool warm_up = true) {
  FootstepPlanner planner(model, p);
  std::vector<double> ms;
  Measured m;
  // One untimed plan first (unless a single cold plan is asked for): the foothold cache and the
  // heuristic's grids are then warm, as for a robot replanning towards the same goal.
  if (warm_up) {
    const auto t0 = std::chrono::steady_clock::now();
    PlanRequest patient = request;  // time enough to complete the heuristic's lattice Dijkstra
    patient.time_limit = 120.0;
    m.last = planner.plan(map, costs, patient);
    m.cold_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    m.last = planner.plan(map, costs, request);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  m.median_ms = ms[ms.size() / 2];
  m.min_ms = ms.front();
  for (const auto& s : m.last.full_plan) {
    m.uses_sponge += s.material == "sponge";
    m.uses_metal += s.material == "metal_frame";
  }
  return m;
}

void print(const char* name, const Measured& m) {
  const PlanStatistics& s = m.last.statistics;
  std::printf("%-44s %-12s median %9.2f ms  min %9.2f ms  steps %3zu  cost %7.2f  expansions %8u  generated %9u  "
              "reopened %6u  sole queries %8u  lattice settled %8u  terrain %6.2f ms  safety %6.2f ms  heuristic %6.2f ms  search %7.2f ms  "
              "sponge %d metal %d\n",
              name, statusName(m.last.status), m.median_ms, m.min_ms, m.last.full_plan.size(), s.path_cost,
              s.expansions, s.generated, s.reopened, s.sole_queries, s.lattice_settled, 1e3 * s.time_terrain, 1e3 * s.time_safety,
              1e3 * s.time_heuristic, 1e3 * s.time_search, m.uses_sponge, m.uses_metal);
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string model_file = argc > 1 ? argv[1] : "config/chidori_footsteps.yaml";
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 21;
  const double slow_limit = argc > 3 ? std::atof(argv[3]) : 30.0;
  const std::string parameter_file = argc > 4 ? argv[4] : "config/footstep_planner.yaml";
  const FootstepModel model = loadFootstepModel(model_file);
  const PlannerParameters defaults = loadPlannerParameters(parameter_file);

  const scenario::Scenario fig6 = planner_scenes::fig6();
  const auto t0 = std::chrono::steady_clock::now();
  const terrain::TerrainMap fig6_map = terrain::rasterizeScenario(fig6, terrain::RasterOptions{0.02, 0.2});
  const double fig6_raster_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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

  const Measured m_safety = run(model, ours, fig6_map, fig6_costs, fig6_request, repetitions);
  const Measured m_nosafety = run(model, ours_off, fig6_map, fig6_costs, fig6_request, repetitions);
  const Measured m_paper = run(model, paper, fig6_map, fig6_costs, fig6_request, repetitions);
  const Measured m_paper_off = run(model, paper_off, fig6_map, fig6_costs, fig6_request, repetitions);
  const Measured m_step = run(model, step_only, fig6_map, fig6_costs, fig6_request, std::max(1, repetitions / 7));
  PlannerParameters weighted = ours;  // weighted A*: cost <= epsilon * optimal
  weighted.heuristic_weight = 2.0;
  const Measured m_weighted = run(model, weighted, fig6_map, fig6_costs, fig6_request, repetitions);
  // A cold plan: a fresh planner pays every sole query and the heuristic's per-cell bounds.
  const Measured m_cold = run(model, ours, fig6_map, fig6_costs, fig6_request, 1, false);
  // Baseline in the same run: the grid bounds alone (lattice_resolution 0, the heuristic before the
  // coarse-lattice Dijkstra).
  PlannerParameters grid_only = ours;
  grid_only.lattice_resolution = 0.0;
  PlannerParameters grid_only_off = grid_only;
  grid_only_off.safety_weight = 0.0;
  const Measured m_grid = run(model, grid_only, fig6_map, fig6_costs, fig6_request, repetitions);
  const Measured m_grid_off = run(model, grid_only_off, fig6_map, fig6_costs, fig6_request, repetitions);
  print("fig6 dijkstra heuristic, safety on", m_safety);
  print("fig6 dijkstra heuristic, safety off", m_nosafety);
  print("fig6 paper heuristic (Eq. 10), safety on", m_paper);
  print("fig6 paper heuristic (Eq. 10), safety off", m_paper_off);
  print("fig6 step heuristic, safety in g (Fig. 6b)", m_step);
  print("fig6 weighted A* (epsilon 2), safety on", m_weighted);
  print("fig6 dijkstra heuristic, safety on, cold", m_cold);
  print("fig6 grid bounds only (baseline), safety on", m_grid);
  print("fig6 grid bounds only (baseline), safety off", m_grid_off);

  const scenario::Scenario large = planner_scenes::largeMap(64, 7);
  const terrain::TerrainMap large_map = terrain::rasterizeScenario(large);
  const terrain::SafetyCostTable large_costs = planner_scenes::largeMapCosts();
  const PlanRequest large_request = requestFor(large, model);
  const Measured m_large = run(model, ours, large_map, large_costs, large_request, std::max(3, repetitions / 3));
  const Measured m_large_weighted = run(model, weighted, large_map, large_costs, large_request, std::max(3, repetitions / 3));
  std::printf("large map: %d x %d cells, %zu footholds\n", large_map.sizeX(), large_map.sizeY(), large.objects.size() - 1);
  print("large 8x8 m, dijkstra heuristic, safety on", m_large);
  std::printf("large 8x8 m, first (cold) plan of the planner: %.1f ms\n", m_large.cold_ms);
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
    m_file_on = run(model, file_on, file_map, file_costs, file_request, std::max(3, repetitions / 3));
    m_file_off = run(model, file_off, file_map, file_costs, file_request, std::max(3, repetitions / 3));
    print("fig6.yaml dijkstra heuristic, safety on", m_file_on);
    print("fig6.yaml dijkstra heuristic, safety off", m_file_off);
    have_file = true;
  } catch (const std::exception& e) {
    std::printf("config/worlds/fig6.yaml not planned: %s\n", e.what());
  }

  const double ratio = m_safety.median_ms / std::max(1e-6, m_nosafety.median_ms);
  const double speedup = m_grid.median_ms / std::max(1e-6, m_safety.median_ms);
  std::printf("against the grid bounds alone in this run: safety on %.1fx faster (%u -> %u expansions), safety off "
              "%.1fx\n",
              speedup, m_grid.last.statistics.expansions, m_safety.last.statistics.expansions,
              m_grid_off.median_ms / std::max(1e-6, m_nosafety.median_ms));
  std::printf("paper Fig. 6: 20.1 s (b) / 18.2 s (c) with safety cost vs 0.098 s without (ratio ~185)\n");
  std::printf("speed-up over the paper's 18.2 s: %.0fx\n", 18200.0 / std::max(1e-6, m_safety.median_ms));
  std::printf("fig6_safety_ms=%.3f fig6_nosafety_ms=%.3f safety_ratio=%.2f paper_heuristic_fig6_ms=%.3f "
              "paper_heuristic_nosafety_ms=%.3f step_heuristic_safety_ms=%.3f fig6_steps=%zu fig6_expansions=%u "
              "fig6_cold_ms=%.3f fig6_lattice_settled=%u weighted2_fig6_ms=%.3f weighted2_fig6_cost=%.2f large_map_ms=%.3f large_map_status=%s "
              "large_map_steps=%zu large_map_expansions=%u large_map_cold_ms=%.1f grid_only_fig6_ms=%.3f "
              "speedup_vs_grid_only=%.1f weighted2_large_map_ms=%.3f weighted2_large_map_steps=%zu "
              "fig6_file_safety_ms=%.3f fig6_file_nosafety_ms=%.3f fig6_file_safety_steps=%zu peak_rss_mb=%.1f\n",
              m_safety.median_ms, m_nosafety.median_ms, ratio, m_paper.median_ms, m_paper_off.median_ms,
              m_step.median_ms, m_safety.last.full_plan.size(), m_safety.last.statistics.expansions, m_cold.median_ms,
              m_cold.last.statistics.lattice_settled,
              m_weighted.median_ms, m_weighted.last.statistics.path_cost, m_large.median_ms,
              statusName(m_large.last.status), m_large.last.full_plan.size(), m_large.last.statistics.expansions,
              m_large.cold_ms, m_grid.median_ms, speedup,
              m_large_weighted.median_ms, m_large_weighted.last.full_plan.size(), have_file ? m_file_on.median_ms : -1.0,
              have_file ? m_file_off.median_ms : -1.0, m_file_on.last.full_plan.size(), peakRssMb());
  return 0;
}
