// Heuristics of the footstep A*. ROS-free.
//
// Default, "dijkstra" (admissible: A*, which reopens closed nodes found cheaper, returns plans
// optimal for Eq. 9). The remaining cost n + w_s * sum s_k splits into two lower bounds:
//  * steps n: each foot's own landings hop at most R2 (the two-step reach), consecutive landings at
//    most R1 (the one-step reach), and the legs alternate; straight-line hop counts from the node's
//    foot and from the foot it stepped from give n_min.
//  * safety: a backward Dijkstra from both goal feet over a coarse grid (heuristic_resolution)
//    gives the least w_s * sum s_k of any chain of landings with hops <= R1 that ends at a goal
//    foot. A landing's safety cost is bounded below per map cell by SoleEvaluator::costLowerBound
//    (the worst known cell that surely lies under and supports every sole centred there); cells of
//    a coarse cell are grouped by that bound ("levels", each with the bounding box of its cells),
//    and hops connect levels whose boxes come within R1, so a band of unsteppable cells wider than
//    one step cannot be jumped even when it is thinner than a coarse cell.
// A second Dijkstra with landing cost 1 + w_s * s bounds steps and safety together (it sees detours),
// and one per leg does the same for each foot's own chain (hops <= R2).
// A last search runs backward over the coarse lattice itself: (coarse cell, heading group, leg),
// whose edges are the real lattice successors mapped onto coarse nodes (every fine step from any
// pose of a coarse node lands in one of the dilated coarse targets), each landing costing
// 1 + w_s * (least safety bound of a usable sole in the target cell). It sees the headings (turning
// towards a detour costs steps). It is an A* from the goal towards the start feet, keyed by H plus
// a consistent bound of the cost from the start (the largest of the combined grid bound run from
// the start, the turning bound, and the body-point bound plus the safety sum from the start), so it
// settles only the nodes near the plans worth having, each with its exact H. It stops when its
// least key reaches the plan's cost (over the forward search's real first steps), once the first
// steps carrying that cost are settled; the others get the frontier bound, and the planner extends
// the search for a node it reaches (extendFor). Settled values are cached per (terrain, goal).
// h = max(n_min + safety(p), combined(p), chain_leg(p) + chain_other(q), lattice(state)). It depends
// on the parent foot through n_min, so it is not consistent in the strict sense; docs/planner.md
// discusses this.
//
// "paper": Eq. 10 literally (not admissible; no bound): h = |p - p_g| / l_max + w_s sum_k s_k, with
// s_k the cell costs at l_max spacing on the straight line from the foot to its goal foot.
#pragma once

#include "safe_locomotion/planner/cost_array.hpp"
#include "safe_locomotion/planner/footstep_graph.hpp"
#include "safe_locomotion/planner/radix_heap.hpp"
#include "safe_locomotion/terrain/terrain_change.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace safe_locomotion::planner {

class DijkstraHeuristic {
 public:
  /// Asked every millisecond or so during build() and extendTo(); true stops the work at once
  /// (cancel, or the request's deadline).
  using StopCheck = std::function<bool()>;

  /// Builds the cost-to-go for `goal` on the graph's current terrain, for a plan from the feet
  /// `start` (left, right), with a budget [s] for the lattice search: when it runs out, the nodes
  /// not settled get a lower bound (still admissible, only looser). The per-cell bounds (which need
  /// sole queries) are kept while the graph's terrain stamp is unchanged, the lattice values while
  /// the goal is also unchanged (a new start only extends the search).
  /// `stop` (when given) interrupts it: false when it did so before the per-cell bounds, the goal's
  /// grid Dijkstras or the bounds from the start were complete (no heuristic then; the next build()
  /// starts the incomplete ones again), true otherwise (a lattice
  /// search cut short stays admissible, like one whose budget ran out).
  bool build(FootstepGraph& graph, const GoalStance& goal, const std::array<FootPose2D, 2>& start,
             double lattice_time_budget = std::numeric_limits<double>::infinity(), const StopCheck& stop = {});

  /// Resumes the lattice search until its frontier's key exceeds `key` (or the budget [s] runs out),
  /// so that every state whose H + hs is at most `key` gets its exact value.
  void extendTo(FootstepGraph& graph, float key, double time_budget, const StopCheck& stop = {});
  /// Resumes the lattice search until `state` is settled or its frontier bound exceeds `h` (what the
  /// forward search holds for it), whichever comes first (or the budget [s] runs out).
  void extendFor(FootstepGraph& graph, const LatticeState& state, float h, double time_budget,
                 const StopCheck& stop = {});

  /// Lower bound of w_s * (sum of the safety costs of the remaining landings) from a foot at (x, y)
  /// [-]; infinity when no chain of landings reaches a goal foot.
  double safetyCostToGo(double x, double y) const;
  /// Lower bound of the number of remaining steps of a node: `leg`'s foot at `foot`, placed from the
  /// other foot at `other`.
  double stepsToGo(Leg leg, const FootPose2D& foot, const FootPose2D& other) const;

  /// Lower bound of the whole remaining cost (landings counted 1 + w_s * s) from a foot at (x, y)
  /// along chains of hops <= R1 [-]: weaker on steps than stepsToGo, but it sees detours.
  double combinedCostToGo(double x, double y) const;

  /// Lower bound of the cost of the remaining landings of `leg`'s own foot, standing at (x, y), along
  /// hops <= R2 to its goal foot (landings counted 1 + w_s * s) [-].
  double chainCostToGo(Leg leg, double x, double y) const;

  /// Lower bound of the whole remaining cost of a lattice state (its foot's cell, heading and leg)
  /// from the backward search over the lattice [-]: exact where it settled the state, else the
  /// bound its frontier gives; infinity when no goal is reachable.
  double latticeCostToGo(const LatticeState& state, bool* settled = nullptr) const {
    if (settled != nullptr) *settled = false;
    if (state.ix < 0 || state.iy < 0 || state.ix >= fine_x_ || state.iy >= fine_y_) {
      return std::numeric_limits<double>::infinity();
    }
    if (lattice_to_go_.empty()) return 0.0;
    const std::size_t cx = static_cast<std::size_t>(state.ix / lm_), cy = static_cast<std::size_t>(state.iy / lm_);
    const std::size_t node = latticeNode(static_cast<int>(cx), static_cast<int>(cy), state.heading / heading_group_, state.leg);
    if (lattice_done_[node]) {
      if (settled != nullptr) *settled = true;
      return lattice_to_go_[node];
    }
    // Not settled: H + hs >= the frontier's key (a state the start cannot reach needs no bound).
    return std::max(0.0f, frontier_ - startBound(node));
  }
  /// True when the lattice search settled the state (latticeCostToGo() is then exact).
  bool latticeSettled(const LatticeState& state) const {
    bool settled = false;
    latticeCostToGo(state, &settled);
    return settled;
  }

  /// h of a node: the largest of stepsToGo + safetyCostToGo, combinedCostToGo, and the two feet's
  /// chain costs added [-].
  double value(Leg leg, const FootPose2D& foot, const FootPose2D& other) const {
    const double chains = chainCostToGo(leg, foot.x, foot.y) + chainCostToGo(otherLeg(leg), other.x, other.y);
    return std::max({stepsToGo(leg, foot, other) + safetyCostToGo(foot.x, foot.y), combinedCostToGo(foot.x, foot.y),
                     chains});
  }
  /// h of a lattice node [-]: latticeCostToGo() where the lattice search settled the node (exact,
  /// nearly always the tightest), else the larger of its frontier bound and value().
  /// `exact`, when given, tells whether the lattice search had settled the state.
  double value(const LatticeState& state, const FootPose2D& foot, const FootPose2D& other,
               bool* exact = nullptr) const {
    bool settled = false;
    const double lattice = latticeCostToGo(state, &settled);
    if (exact != nullptr) *exact = settled;
    if (settled) return lattice;
    return std::max(value(state.leg, foot, other), lattice);
  }
  /// True when the lattice search reached its stop (not cut short by its budget).
  bool latticeComplete() const { return lattice_complete_ && !lattice_to_go_.empty(); }
  /// Lattice nodes the search has settled so far.
  std::size_t latticeSettledCount() const { return settled_count_; }

  /// Number of coarse lattice nodes of the last build (cells x heading groups x legs).
  std::size_t latticeNodeCount() const { return lattice_to_go_.size(); }
  /// Drops every value: the next build() starts from scratch (the graph's foothold cache stays).
  void forget() {
    levels_graph_ = nullptr;
    have_goal_ = false;
    kept_ = stale_ = false;
  }
  /// True when the last build() reused the cost-to-go of the previous one (same terrain and goal).
  bool reused() const { return reused_; }
  /// True when the last build() kept the previous bounds across a terrain change (a new map version
  /// or cost table) that made nothing cheaper (heuristic_reuse.cpp).
  bool keptAcrossChange() const { return kept_; }
  /// True while the values were kept across a terrain change that altered the map or the costs:
  /// still lower bounds, but no longer exact where something rose (until the next rebuild).
  bool stale() const { return stale_; }

 private:
  /// A coarse lattice step: cell offsets and the target heading group.
  struct CoarseStep {
    std::int16_t dx;
    std::int16_t dy;
    std::int16_t group;
    std::int32_t node_delta;  ///< predecessor's node index minus the node's
    float forward;            ///< the step's stride in the stance foot's frame [m] (exact steps only)
    /// An exact step (lattice cell = map cell, one heading per group) longer than the envelope's
    /// stride-with-height limit: allowed only between footholds of about the same height.
    bool stride_limited;
  };

  /// One plane of cells per (heading group, leg): a node's predecessors lie in the few planes of
  /// the neighbouring groups, close together in memory.
  std::size_t latticeNode(int cx, int cy, int group, Leg leg) const {
    const std::size_t plane = static_cast<std::size_t>(group) * 2 + static_cast<std::size_t>(leg);
    return (plane * static_cast<std::size_t>(lsize_y_) + static_cast<std::size_t>(cy)) * static_cast<std::size_t>(lsize_x_) +
           static_cast<std::size_t>(cx);
  }
  /// False when `stop` interrupted it (the levels are then marked stale).
  bool buildLevels(FootstepGraph& graph, const StopCheck& stop);
  /// True when every bound of the last build is still a lower bound on the graph's current terrain:
  /// the costs only rose, and every map cell whose change a sole there could see held a bound at the
  /// least possible landing cost (1) and no unusable heading (heuristic_reuse.cpp).
  /// `altered` tells whether the map's content or the costs differ at all.
  bool boundsStillHold(const FootstepGraph& graph, bool* altered) const;
  /// True when the old terrain is level (within half the envelope's height-change threshold) over
  /// every foothold a step can reach from a sole within `window` cells of a changed cell.
  bool levelAround(const FootstepGraph& graph, const std::vector<std::size_t>& changed, int window) const;
  /// hs of a lattice node: the larger of its cell's bound and its heading's turning bound [-].
  float startBound(std::size_t node) const {
    const std::size_t cells = static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_);
    const std::size_t cell = node % cells;
    const float bound = std::max(cell_start_[cell], turn_start_[node / cells / 2]);
    if (body_step_ <= 0.0f) return bound;
    return std::max(bound, bodyBound(static_cast<int>(cell % static_cast<std::size_t>(lsize_x_)),
                                     static_cast<int>(cell / static_cast<std::size_t>(lsize_x_)), node / cells) +
                               (safety_start_.empty() ? 0.0f : safety_start_[cell]));
  }
  /// Landings from the start to a foot of plane `plane` (heading group, leg) in lattice cell
  /// (cx, cy), by its body point (exact lattice only) [-].
  float bodyBound(int cx, int cy, std::size_t plane) const {
    const float bx = static_cast<float>(cx) + body_offset_[plane * 2];
    const float by = static_cast<float>(cy) + body_offset_[plane * 2 + 1];
    const float ax = bx - body_start_[0], ay = by - body_start_[1];
    const float cx2 = bx - body_start_[2], cy2 = by - body_start_[3];
    const float d = std::sqrt(std::min(ax * ax + ay * ay, cx2 * cx2 + cy2 * cy2));
    return std::max(0.0f, std::ceil((d - body_slack_) / body_step_ - 1e-4f));
  }
  void buildCoarseSteps(const FootstepGraph& graph);
  /// Starts the lattice search: the nodes that can close the plan, with the closing cost.
  void seedLattice(FootstepGraph& graph, const GoalStance& goal);
  /// The search's queue from every node with a tentative value and not settled yet.
  void rebuildHeap();
  /// The bound hs per lattice cell of the cost from `start` to a landing there, and the start's nodes.
  /// False when `stop` interrupted it (no bound then).
  bool boundFromStart(FootstepGraph& graph, const std::array<FootPose2D, 2>& start, const StopCheck& stop);
  /// The body point's offset and largest move over a lattice step (with the coarse steps).
  void buildBodyPoint(const FootstepGraph& graph);
  /// The body-point bound's start points and first-step slack (boundFromStart()).
  void bodyFromStart(const std::array<FootPose2D, 2>& start);
  /// Runs (or resumes) it; false when the budget [s] ran out before its stop.
  bool runLattice(FootstepGraph& graph, double time_budget, const StopCheck& stop);
  /// Height [m] of the foothold of exact lattice node (map cell `cell`, heading `heading`); `usable`
  /// false when none can be stood on there.
  float landingHeight(FootstepGraph& graph, std::size_t cell, int heading, bool* usable) const;
  /// The least cost 1 + w_s * c_s of landing with a sole of heading group `group` centred in
  /// lattice cell `cell` [-]; infinity when none is usable (evaluated once, when first asked).
  float landingCost(FootstepGraph& graph, std::size_t cell, int group);
  /// False when `stop` interrupted it (the grid is then incomplete).
  bool solve(double reach_radius, const Eigen::Vector2d* goals, int goal_count, float step,
             std::vector<float>* cost_to_go, const StopCheck& stop) const;
  double lookup(const std::vector<float>& grid, double x, double y) const;

  static constexpr int kLevels = 4;  ///< cost levels per coarse cell
  std::uint64_t levels_stamp_{0};
  terrain::TerrainSnapshot snapshot_;            ///< the map the bounds were built on (or last kept for)
  std::map<std::string, double> levels_costs_;   ///< and its cost table
  bool kept_{false};
  bool stale_{false};
  const FootstepGraph* levels_graph_{nullptr};
  std::uint64_t levels_graph_id_{0};              ///< its id(): a new graph at the same address is another graph
  int m_{5};                         ///< fine cells per coarse cell edge
  double fine_resolution_{0.02};
  int fine_x_{0};
  int fine_y_{0};
  int size_x_{0};
  int size_y_{0};
  Eigen::Vector2d origin_{0.0, 0.0};
  double tolerance_{0.05};
  double one_step_reach_{1.0};
  double two_step_reach_{1.0};
  Eigen::Vector2d goal_[2];
  std::vector<std::uint8_t> fine_level_;  ///< level of each map cell; 255: no landing possible
  std::vector<float> level_cost_;         ///< per (coarse cell, level): w_s * least safety bound
  std::vector<std::uint8_t> level_count_; ///< levels used per coarse cell
  std::vector<float> level_box_;          ///< per (coarse cell, level): min x, min y, max x, max y of cell centres [m]
  std::vector<float> safety_to_go_;       ///< per (coarse cell, level): H with landing cost w_s * s
  std::vector<float> combined_to_go_;     ///< per (coarse cell, level): H with landing cost 1 + w_s * s
  std::vector<float> chain_to_go_[2];     ///< per leg, per (coarse cell, level): H of the foot's own chain
  // --- the coarse lattice ---
  int lm_{2};                             ///< fine cells per lattice cell edge
  int lsize_x_{0};
  int lsize_y_{0};
  int heading_group_{1};                  ///< headings per heading group
  int group_count_{12};
  std::vector<float> cell_landing_;       ///< per lattice cell: 1 + w_s * least safety bound; inf: none usable
  std::vector<std::uint8_t> cell_all_groups_;  ///< per lattice cell: 1 when every heading lands at cell_landing_
  std::vector<std::uint32_t> group_block_;  ///< per lattice cell: its block in group_landing_; kNoBlock until asked
  std::vector<float> group_landing_;      ///< per block, per heading group: landingCost(); NaN until asked
  static constexpr std::uint32_t kNoBlock = 0xFFFFFFFFu;
  /// Per (target heading group, swing leg): the coarse steps leading there, as offsets from the
  /// predecessor (whose leg is the other one).
  std::vector<std::vector<CoarseStep>> coarse_predecessors_;
  int coarse_reach_{0};                   ///< largest |dx|, |dy| of a coarse step [lattice cells]
  CostArray lattice_to_go_;               ///< per coarse lattice node: H with landing cost 1 + w_s * s
  std::vector<bool> lattice_done_;        ///< settled nodes: lattice_to_go_ is exact there
  std::size_t settled_count_{0};          ///< set bits of lattice_done_
  RadixHeap heap_;                        ///< the search's queue: (H + hs, node), least first (keys never drop)
  std::vector<float> cell_start_;         ///< per lattice cell: hs, bound of the cost from the start to land there
  std::vector<float> turn_start_;         ///< per heading group: landings needed to turn a foot there from the start
  float frontier_{0.0f};                  ///< least key left in the queue when the search stopped
  float stop_key_{std::numeric_limits<float>::infinity()};  ///< the search stops past this key
  static constexpr std::size_t kNoNode = std::numeric_limits<std::size_t>::max();
  std::array<std::size_t, 2> root_nodes_{{kNoNode, kNoNode}};  ///< the start feet's lattice nodes
  bool root_settled_{false};              ///< the search has reached the plan's cost (its first stop)
  std::size_t target_{kNoNode};           ///< extendFor(): the node it settles
  std::vector<std::pair<std::size_t, float>> first_steps_;  ///< the forward search's first steps: (node, cost)
  float shell_key_{-1.0f};                ///< >= 0 while the search settles the plan's first steps at that key
  std::vector<std::size_t> shell_;        ///< those first steps
  std::vector<std::uint8_t> first_cell_;  ///< per lattice cell: 1 where a first step lands
  // The body-point bound from the start (exact lattice only): a point fixed in the foot's frame,
  // towards the stance's middle, moves at most body_step_ cells per lattice step.
  std::vector<float> body_offset_;        ///< per plane (heading, leg): the point from the cell's centre [cells]
  float body_step_{0.0f};                 ///< its largest move over one lattice step [cells]; 0: off
  float body_move_{0.0f};                 ///< body_step_ of the coarse steps, before a start is known
  double body_ox_{0.0};                   ///< the point ahead of the foot [m]
  double body_oy_{0.0};                   ///< and towards the other foot [m]
  float body_slack_{0.0f};                ///< how much more the first step from the real start feet moves it [cells]
  std::vector<float> safety_start_;       ///< per lattice cell: the least safety sum of the landings from the start up to one there (with the body bound)
  float body_start_[4]{};                 ///< the start feet's body points (x, y per leg) [cells, map frame]
  bool have_start_{false};
  std::array<FootPose2D, 2> last_start_{};
  bool lattice_complete_{false};
  bool have_goal_{false};
  bool reused_{false};
  GoalStance last_goal_;
};

/// How much the cost of a plan whose footholds stood on `materials` (one label per landing, "" for
/// none) rises from the cost table `before` to `now`: w_s times the sum of each label's change,
/// a label absent from a table costing `unknown_cost` [-] (heuristic_reuse.cpp).
double planCostRise(const std::vector<std::string>& materials, const std::map<std::string, double>& before,
                    const std::map<std::string, double>& now, double unknown_cost, double safety_weight);

/// Eq. 10: h(N, N_g) = |p - p_g| / l_max + w_s * sum_k^{steps} s_k, with the steps k at l_max spacing
/// on the straight line from `foot` to `goal_foot` and s_k the safety cost of the cell there
/// (unobserved or above c_max count as c_max).
double paperHeuristic(const FootstepGraph& graph, const FootPose2D& foot, const FootPose2D& goal_foot,
                      bool with_safety_sum);

}  // namespace safe_locomotion::planner
