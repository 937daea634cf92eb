// Parameters of the footstep planner, one typed struct with defaults (config/footstep_planner.yaml
// documents each). ROS-free.
#pragma once

#include "safe_locomotion/terrain/sole_evaluator.hpp"

#include <cstdint>
#include <string>

namespace safe_locomotion::planner {

enum class HeuristicMode {
  kDijkstra,  ///< default: backward Dijkstra over a coarse grid, admissible (plans optimal for Eq. 9)
  kPaper,     ///< Eq. 10 literally: |p - p_g| / l_max + w_s * sum of s_k along the straight line
  kStep,      ///< Eq. 10 without the safety sum (jsk_footstep_planner's distance / max step)
  kNone,      ///< h = 0: plain Dijkstra
};

/// "dijkstra", "paper", "step", "none".
const char* heuristicName(HeuristicMode mode);
/// Parses a heuristic name; false when unknown (mode unchanged).
bool parseHeuristic(const std::string& name, HeuristicMode* mode);

struct PlannerParameters {
  // --- cost (Eq. 9) and heuristic (Eq. 10) ---
  double safety_weight{1.0};           ///< w_s [-], >= 0
  HeuristicMode heuristic{HeuristicMode::kDijkstra};
  double heuristic_weight{1.0};        ///< epsilon >= 1 of weighted A*: cost <= epsilon * optimal
  /// epsilon (at least) while the heuristic is kept across a cost rise or a map change: its values
  /// may then lie below the new cost-to-go, and with epsilon 1 A* expands every plan that was
  /// optimal before; cost <= epsilon * optimal, in [1, 2]
  double stale_heuristic_weight{1.05};
  /// Expansions a search on a kept heuristic may take before the planner rebuilds the heuristic on
  /// the current terrain and searches again; a cost rise on the last plan's own footholds by more
  /// than (stale_heuristic_weight - 1) x its cost rebuilds it at once (the kept values would lie
  /// far below the new cost-to-go); 0 always keeps it
  std::uint32_t stale_expansion_budget{5000};
  double max_safety_cost{10.0};        ///< c_max: footholds above it are never used [-]
  double heuristic_resolution{0.1};    ///< cell of the heuristic's Dijkstra grid [m]
  /// dijkstra mode: cell of the backward Dijkstra over the coarse lattice (cell x heading x leg) [m];
  /// 0 switches it off (the looser grid bounds only)
  double lattice_resolution{0.02};
  // --- footholds ---
  terrain::SupportParameters support;  ///< support tolerance, label confidence, unknown share and cost
  double min_supported_fraction{1.0};  ///< share of the sole that must be supported (0, 1]
  double max_tilt{0.26};               ///< [rad]
  double max_roughness{0.02};          ///< [m]
  /// A foothold keeps this far from anything higher than its own surface (a block's edge, debris),
  /// so that a landing a little off its footstep does not catch it [m], >= 0
  double obstacle_margin{0.02};
  bool avoid_free_objects{false};      ///< true: never step on free (movable) objects
  // --- lattice ---
  int heading_count{36};               ///< discrete headings (36 = 10 deg, so +-20 deg turns are exact)
  // --- goal ---
  double goal_position_tolerance{0.05};  ///< [m]
  /// [rad]; just over half a heading bin (5 deg at 36 headings): both final feet stand at the
  /// lattice headings nearest the goal heading (0.2 let the foot before the closing step end 10 deg off)
  double goal_yaw_tolerance{0.1};
  // --- limits per request (defaults when the request gives 0) ---
  double time_limit{1.0};              ///< [s]
  std::uint32_t max_expansions{200000};
  std::uint32_t max_steps{100};
};

/// Empty string when valid, else which parameter is wrong and why.
std::string validate(const PlannerParameters& parameters);

/// Reads the planner parameters from a YAML file laid out as config/footstep_planner.yaml (keys
/// absent keep their defaults). Throws std::runtime_error naming the file and key.
PlannerParameters loadPlannerParameters(const std::string& path);
/// Same, from YAML text.
PlannerParameters parsePlannerParameters(const std::string& yaml_text, const std::string& source_name = "<string>");

}  // namespace safe_locomotion::planner
