// Requests, results and statuses of the footstep planner. ROS-free.
#pragma once

#include "safe_locomotion/common/leg.hpp"
#include "safe_locomotion/common/status.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::planner {

// The one Leg, the one status code (msg/Status.msg's numbers) and their names, from common/.
using safe_locomotion::Leg;
using safe_locomotion::otherLeg;
using safe_locomotion::statusName;
using PlanStatus = safe_locomotion::StatusCode;

/// "left" or "right".
inline const char* legName(Leg leg) { return safe_locomotion::toString(leg); }

/// A sole on the floor: centre [m] and heading [rad], in the map frame.
struct FootPose2D {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

/// The mid-point between the soles and the common heading of a stance [m, rad].
using StancePose = FootPose2D;

/// One planned foothold.
struct PlannedFootstep {
  Leg leg{Leg::kLeft};
  FootPose2D pose;                    ///< lattice pose of the sole centre [m, rad]
  double z{0.0};                      ///< sole plane height at the centre [m]
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};  ///< yaw and the terrain plane's tilt
  std::string material;               ///< label that set the cost ("" when unlabelled)
  double safety_cost{0.0};            ///< c_s the planner used [-]; the unknown cost when unknown
  bool known{true};                   ///< false: the material's cost is unknown
  double supported_fraction{1.0};     ///< [0, 1]
  /// Swing apex above the higher of the step's two footholds [m]: the terrain along the swing
  /// corridor plus the model's clearance, at least its min_apex.
  double swing_height{0.0};
};

/// The largest time limit a request may give [s]: a whole call is bounded by it.
constexpr double kMaxRequestTimeLimit = 60.0;
/// The largest step limit a request may give [-].
constexpr std::uint32_t kMaxRequestSteps = 65535;

struct PlanRequest {
  FootPose2D start_left;              ///< current left sole
  FootPose2D start_right;             ///< current right sole
  StancePose goal;                    ///< goal mid-point between the soles and heading
  double time_limit{0.0};             ///< [s], in [0, kMaxRequestTimeLimit]; 0 = the planner's default
  std::uint32_t max_expansions{0};    ///< any; 0 = default (the time limit bounds the search)
  std::uint32_t max_steps{0};         ///< in [0, kMaxRequestSteps]; 0 = default
};

struct PlanStatistics {
  std::uint32_t expansions{0};        ///< nodes expanded (re-expansions included)
  std::uint32_t generated{0};         ///< successors generated
  std::uint32_t reopened{0};          ///< closed nodes reopened with a lower g
  std::uint32_t sole_queries{0};      ///< foothold evaluations not served by the cache
  std::uint32_t lattice_settled{0};   ///< nodes the heuristic's lattice search has settled for this goal so far
  double path_cost{0.0};              ///< g of the goal (or best) node, Eq. 9 [-]
  double suboptimality_bound{1.0};    ///< cost <= bound * optimal; infinity when no bound is known
  bool heuristic_kept{false};         ///< the heuristic's bounds survived a terrain change (nothing became cheaper)
  /// the search on a kept heuristic outgrew stale_expansion_budget and started again on a rebuilt
  /// one (expansions, generated and the times count both searches)
  bool heuristic_rebuilt{false};
  std::string heuristic;              ///< heuristic mode
  double time_total{0.0};             ///< [s]
  double time_terrain{0.0};           ///< sole geometry queries [s]
  double time_safety{0.0};            ///< safety-cost lookups under the soles [s]
  double time_heuristic{0.0};         ///< heuristic precomputation and its extensions, sole queries excluded [s]
  double time_search{0.0};            ///< the rest: setup, open/closed lists, successor generation [s];
                                      ///< time_terrain + time_safety + time_heuristic + time_search = time_total
};

struct PlanResult {
  PlanStatus status{PlanStatus::kInternalError};
  std::string message;
  std::vector<PlannedFootstep> full_plan;  ///< every step after the start feet, to the goal (or best node)
  std::vector<PlannedFootstep> steps;      ///< full_plan cut right before the first unknown foothold
  bool partial{false};                     ///< a limit was hit: full_plan does not reach the goal
  bool reaches_goal{false};                ///< walking `steps` ends at the goal
  int first_unknown_index{-1};             ///< index in full_plan of the first unknown foothold; -1 none
  double best_distance_to_goal{0.0};       ///< mid-point of the last two feet to the goal mid-point [m]
  PlanStatistics statistics;
};

}  // namespace safe_locomotion::planner
