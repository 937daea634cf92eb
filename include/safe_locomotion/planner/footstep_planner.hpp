// A* footstep planner over (x, y, theta, leg) with the safety cost of the paper (Eq. 9, Eq. 10).
// ROS-free.
//
// A request is checked first (NaN -> INVALID_ARGUMENT, then EMPTY_MAP, START_OFF_MAP,
// START_UNSUPPORTED, GOAL_OFF_MAP, GOAL_IN_OBSTACLE), then searched (see footstep_graph.hpp for the
// graph and heuristics.hpp for h). f = g + epsilon * h; ties go to the deeper node. The search stops
// at the goal (OK), when the open list is empty (NO_PATH), or at a limit (time, expansions, steps:
// PARTIAL_PLAN with the plan to the node of least h, or TIMEOUT when that is the start). The plan is
// then cut right before its first unknown foothold (the halfway point of the paper, IV-C).
// No allocation per node: node, open-list and cache storage is reused across requests.
#pragma once

#include "safe_locomotion/planner/footstep_graph.hpp"
#include "safe_locomotion/planner/footstep_model.hpp"
#include "safe_locomotion/planner/footstep_types.hpp"
#include "safe_locomotion/planner/heuristics.hpp"
#include "safe_locomotion/planner/index_hash_map.hpp"
#include "safe_locomotion/planner/planner_parameters.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::planner {

/// Progress of a running search, for action feedback.
struct SearchProgress {
  std::uint32_t expansions{0};
  double elapsed{0.0};                ///< [s]
  double best_distance_to_goal{0.0};  ///< [m]
};

class FootstepPlanner {
 public:
  /// Called every few hundred expansions; return false to cancel (status PREEMPTED).
  using ProgressCallback = std::function<bool(const SearchProgress&)>;

  /// Throws std::invalid_argument when the model or the parameters are invalid.
  FootstepPlanner(const FootstepModel& model, const PlannerParameters& parameters);

  /// Replaces the parameters; false (and nothing changes) when invalid, with the reason in `error`.
  bool setParameters(const PlannerParameters& parameters, std::string* error = nullptr);
  const PlannerParameters& parameters() const { return parameters_; }
  const FootstepModel& model() const { return model_; }

  /// Plans from the request's start feet to its goal stance on `map` with the known costs `costs`.
  PlanResult plan(const terrain::TerrainMap& map, const terrain::SafetyCostTable& costs, const PlanRequest& request,
                  const ProgressCallback& progress = {});

  /// The search graph of the last request (for checks and tests).
  FootstepGraph& graph() { return *graph_; }

 private:
  struct Node {  // 40 bytes: millions of them on big searches
    LatticeState state;
    double g{0.0};
    float h{0.0f};
    std::uint32_t parent{0};
    std::uint16_t depth{0};
    float z{0.0f};
    bool closed{false};
    bool root{false};
    bool goal{false};
    bool h_exact{true};  ///< false: h is the lattice search's frontier bound, refined when popped
  };
  struct OpenEntry {  // 16 bytes
    double f;  ///< rounded to kFQuantum: f's that differ by float rounding only are ties
    float g;   ///< for tie-breaking (deeper first) and to skip stale entries
    std::uint32_t node : 31;
    std::uint32_t exact : 1;  ///< h was exact when queued: first among ties
  };

  /// h of a node; `exact` (when given) is false where h is the lattice search's frontier bound.
  double heuristic(const Node& node, const FootPose2D& pose, const FootPose2D& other, const GoalStance& goal,
                   bool* exact = nullptr) const;
  /// Exact pose of a node: the real start foot for the roots, the lattice pose otherwise.
  FootPose2D poseOf(const Node& node) const {
    return node.root ? start_feet_[static_cast<std::size_t>(node.state.leg)] : graph_->pose(node.state);
  }
  PlanResult check(const terrain::TerrainMap& map, const PlanRequest& request, const GoalStance& goal);
  void buildPlan(std::uint32_t last, PlanResult* result);

  FootstepModel model_;
  PlannerParameters parameters_;
  std::unique_ptr<FootstepGraph> graph_;
  DijkstraHeuristic dijkstra_;
  IndexHashMap node_index_;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  FootPose2D start_feet_[2];
  // The last plan that reached its goal, for the decision to keep the heuristic across a cost rise.
  std::vector<std::string> last_materials_;      ///< label of each landing
  std::map<std::string, double> last_costs_;     ///< the cost table it was planned with
  double last_cost_{0.0};                        ///< its cost [-]
};

}  // namespace safe_locomotion::planner
