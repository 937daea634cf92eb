#include "safe_locomotion/planner/planner_parameters.hpp"
#include "yaml_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace safe_locomotion::planner {

const char* heuristicName(HeuristicMode mode) {
  switch (mode) {
    case HeuristicMode::kDijkstra: return "dijkstra";
    case HeuristicMode::kPaper: return "paper";
    case HeuristicMode::kStep: return "step";
    case HeuristicMode::kNone: return "none";
  }
  return "?";
}

bool parseHeuristic(const std::string& name, HeuristicMode* mode) {
  for (HeuristicMode m : {HeuristicMode::kDijkstra, HeuristicMode::kPaper, HeuristicMode::kStep, HeuristicMode::kNone}) {
    if (name == heuristicName(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

std::string validate(const PlannerParameters& p) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(p.safety_weight) || p.safety_weight < 0.0) return "safety_weight must be finite and >= 0";
  if (!finite(p.heuristic_weight) || p.heuristic_weight < 1.0) return "heuristic_weight must be finite and >= 1";
  if (!finite(p.stale_heuristic_weight) || p.stale_heuristic_weight < 1.0 || p.stale_heuristic_weight > 2.0) {
    return "stale_heuristic_weight must be in [1, 2]";
  }
  if (!finite(p.max_safety_cost) || p.max_safety_cost < 0.0) return "max_safety_cost must be finite and >= 0";
  if (!finite(p.heuristic_resolution) || p.heuristic_resolution < 0.02 || p.heuristic_resolution > 1.0) {
    return "heuristic_resolution must be in [0.02, 1] [m]";
  }
  if (!finite(p.lattice_resolution) || (p.lattice_resolution != 0.0 && (p.lattice_resolution < 0.02 || p.lattice_resolution > 1.0))) {
    return "lattice_resolution must be 0 (off) or in [0.02, 1] [m]";
  }
  const std::string support = terrain::validate(p.support);
  if (!support.empty()) return support;
  if (!(p.min_supported_fraction > 0.0 && p.min_supported_fraction <= 1.0)) return "min_supported_fraction must be in (0, 1]";
  if (!finite(p.max_tilt) || p.max_tilt < 0.0 || p.max_tilt >= M_PI / 2) return "max_tilt must be in [0, pi/2) [rad]";
  if (!finite(p.max_roughness) || p.max_roughness < 0.0) return "max_roughness must be finite and >= 0 [m]";
  if (!finite(p.obstacle_margin) || p.obstacle_margin < 0.0 || p.obstacle_margin > 0.2)
    return "obstacle_margin must be in [0, 0.2] [m]";
  if (p.heading_count < 4 || p.heading_count > 256) return "heading_count must be in [4, 256]";
  if (!finite(p.goal_position_tolerance) || p.goal_position_tolerance <= 0.0) {
    return "goal_position_tolerance must be finite and > 0 [m]";
  }
  if (!finite(p.goal_yaw_tolerance) || p.goal_yaw_tolerance <= 0.0) return "goal_yaw_tolerance must be > 0 [rad]";
  if (p.heading_count >= 4 && p.goal_yaw_tolerance < M_PI / p.heading_count) {
    // Below half a heading bin a goal heading between two bins could not be reached at all.
    return "goal_yaw_tolerance must be at least half a heading bin (pi / heading_count) [rad]";
  }
  if (!finite(p.time_limit) || p.time_limit <= 0.0) return "time_limit must be finite and > 0 [s]";
  if (p.max_expansions == 0) return "max_expansions must be > 0";
  if (p.max_steps == 0 || p.max_steps > 65535) return "max_steps must be in [1, 65535]";
  return {};
}

PlannerParameters parsePlannerParameters(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = parseYamlMap(yaml_text, source_name);
  PlannerParameters p;
  const auto read = [&](const char* key, auto* value) {
    if (!root[key]) return;
    try {
      *value = root[key].as<std::decay_t<decltype(*value)>>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(source_name + ": key '" + key + "' has the wrong type");
    }
  };
  read("safety_weight", &p.safety_weight);
  std::string heuristic = heuristicName(p.heuristic);
  read("heuristic", &heuristic);
  if (!parseHeuristic(heuristic, &p.heuristic)) {
    throw std::runtime_error(source_name + ": heuristic '" + heuristic + "' is not one of dijkstra, paper, step, none");
  }
  read("heuristic_weight", &p.heuristic_weight);
  read("stale_heuristic_weight", &p.stale_heuristic_weight);
  read("stale_expansion_budget", &p.stale_expansion_budget);
  read("max_safety_cost", &p.max_safety_cost);
  read("heuristic_resolution", &p.heuristic_resolution);
  read("lattice_resolution", &p.lattice_resolution);
  read("support_tolerance", &p.support.support_tolerance);
  read("min_label_confidence", &p.support.min_label_confidence);
  read("unknown_fraction", &p.support.unknown_fraction);
  read("unknown_cost", &p.support.unknown_cost);
  read("min_supported_fraction", &p.min_supported_fraction);
  read("max_tilt", &p.max_tilt);
  read("max_roughness", &p.max_roughness);
  read("obstacle_margin", &p.obstacle_margin);
  read("avoid_free_objects", &p.avoid_free_objects);
  read("heading_count", &p.heading_count);
  read("goal_position_tolerance", &p.goal_position_tolerance);
  read("goal_yaw_tolerance", &p.goal_yaw_tolerance);
  read("time_limit", &p.time_limit);
  read("max_expansions", &p.max_expansions);
  read("max_steps", &p.max_steps);
  const std::string error = validate(p);
  if (!error.empty()) throw std::runtime_error(source_name + ": " + error);
  return p;
}

PlannerParameters loadPlannerParameters(const std::string& path) {
  return parsePlannerParameters(readTextFile(path, "planner parameter file"), path);
}

}  // namespace safe_locomotion::planner
