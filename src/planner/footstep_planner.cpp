#include "safe_locomotion/planner/footstep_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace safe_locomotion::planner {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kGoalKey = ~0ull;
/// The open list orders f rounded to this [-]: an exact h (a float sum along the lattice) and the
/// lattice's frontier bound for the same cost differ by float rounding, and must tie.
constexpr double kFQuantum = 1.0 / 65536.0;
double quantized(double f) { return std::round(f / kFQuantum) * kFQuantum; }
/// Longest wall time between two progress callbacks (feedback, and the chance to cancel) [s].
constexpr double kFeedbackPeriod = 0.02;

bool finite(const FootPose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

double midDistance(const FootPose2D& a, const FootPose2D& b, const StancePose& goal) {
  return std::hypot(0.5 * (a.x + b.x) - goal.x, 0.5 * (a.y + b.y) - goal.y);
}

/// Orientation of a sole with heading `yaw` lying on a plane of unit normal (nx, ny, nz >= 0).
Eigen::Quaterniond soleOrientation(double yaw, double nx, double ny) {
  const Eigen::Vector3d n(nx, ny, std::sqrt(std::max(0.0, 1.0 - nx * nx - ny * ny)));
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d x = (heading - heading.dot(n) * n).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = n.cross(x);
  r.col(2) = n;
  return Eigen::Quaterniond(r).normalized();
}

}  // namespace

FootstepPlanner::FootstepPlanner(const FootstepModel& model, const PlannerParameters& parameters)
    : model_(model), parameters_(parameters), graph_(std::make_unique<FootstepGraph>(model, parameters)) {}

bool FootstepPlanner::setParameters(const PlannerParameters& parameters, std::string* error) {
  const std::string why = validate(parameters);
  if (!why.empty()) {
    if (error != nullptr) *error = why;
    return false;
  }
  parameters_ = parameters;
  graph_ = std::make_unique<FootstepGraph>(model_, parameters_);
  dijkstra_ = DijkstraHeuristic();  // its bounds were for the old parameters
  return true;
}

double FootstepPlanner::heuristic(const Node& node, const FootPose2D& pose, const FootPose2D& other,
                                  const GoalStance& goal, bool* exact) const {
  if (exact != nullptr) *exact = true;
  if (node.root) return 0.0;
  switch (parameters_.heuristic) {
    case HeuristicMode::kDijkstra:
      return parameters_.lattice_resolution > 0.0 ? dijkstra_.value(node.state, pose, other, exact)
                                           : dijkstra_.value(node.state.leg, pose, other);
    case HeuristicMode::kPaper:
      return paperHeuristic(*graph_, pose, goal.foot[static_cast<std::size_t>(node.state.leg)], true);
    case HeuristicMode::kStep:
      return paperHeuristic(*graph_, pose, goal.foot[static_cast<std::size_t>(node.state.leg)], false);
    case HeuristicMode::kNone:
      return 0.0;
  }
  return 0.0;
}

PlanResult FootstepPlanner::check(const terrain::TerrainMap& map, const PlanRequest& request, const GoalStance& goal) {
  PlanResult result;
  result.status = PlanStatus::kOk;
  const auto fail = [&](PlanStatus status, const std::string& message) {
    result.status = status;
    result.message = message;
    return result;
  };
  FootstepGraph& graph = *graph_;
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const FootPose2D& foot = leg == Leg::kLeft ? request.start_left : request.start_right;
    LatticeState state;
    if (!graph.snap(foot, leg, &state)) {
      return fail(PlanStatus::kStartOffMap, std::string("the ") + legName(leg) + " start foot lies outside the map");
    }
  }
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const FootPose2D& foot = leg == Leg::kLeft ? request.start_left : request.start_right;
    const Foothold f = graph.footholdAt(foot);
    if (f.verdict == FootholdVerdict::kUnobserved || f.verdict == FootholdVerdict::kOffMap ||
        f.supported_fraction < parameters_.min_supported_fraction) {
      std::ostringstream text;
      text << "the " << legName(leg) << " start foot is not supported by the terrain ("
           << (f.verdict == FootholdVerdict::kUnobserved ? "unobserved" : "supported fraction ")
           << (f.verdict == FootholdVerdict::kUnobserved ? "" : std::to_string(f.supported_fraction)) << ")";
      return fail(PlanStatus::kStartUnsupported, text.str());
    }
  }
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    if (!goal.on_map[static_cast<std::size_t>(leg)]) {
      return fail(PlanStatus::kGoalOffMap, std::string("the ") + legName(leg) + " goal foot lies outside the map");
    }
  }
  // Each goal foot needs a usable foothold within tolerance, and one of them exactly (closing step).
  bool exact[2] = {false, false};
  bool near[2] = {false, false};
  std::string why[2];
  const int radius = static_cast<int>(std::ceil(parameters_.goal_position_tolerance / map.resolution()));
  const int turns = static_cast<int>(std::floor(parameters_.goal_yaw_tolerance / (2.0 * M_PI / parameters_.heading_count)));
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const auto i = static_cast<std::size_t>(leg);
    const LatticeState& s = goal.snapped[i];
    const Foothold& f = graph.foothold(s.ix, s.iy, s.heading);
    exact[i] = near[i] = f.valid();
    why[i] = verdictName(f.verdict);
    for (int dy = -radius; dy <= radius && !near[i]; ++dy) {
      for (int dx = -radius; dx <= radius && !near[i]; ++dx) {
        for (int dh = -turns; dh <= turns && !near[i]; ++dh) {
          LatticeState t{s.ix + dx, s.iy + dy, (s.heading + dh + parameters_.heading_count) % parameters_.heading_count, leg};
          if (!map.contains(t.ix, t.iy) || !graph.nearGoal(goal, graph.pose(t), leg)) continue;
          near[i] = graph.foothold(t.ix, t.iy, t.heading).valid();
        }
      }
    }
  }
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    if (!near[static_cast<std::size_t>(leg)]) {
      return fail(PlanStatus::kGoalInObstacle, std::string("no usable ") + legName(leg) +
                                                   " foothold at the goal (" + why[static_cast<std::size_t>(leg)] + ")");
    }
  }
  if (!exact[0] && !exact[1]) {
    return fail(PlanStatus::kGoalInObstacle, "neither goal foot can be stepped on exactly (left: " + why[0] +
                                                 ", right: " + why[1] + ")");
  }
  return result;
}

PlanResult FootstepPlanner::plan(const terrain::TerrainMap& map, const terrain::SafetyCostTable& costs,
                                 const PlanRequest& request, const ProgressCallback& progress) {
  const Clock::time_point start_time = Clock::now();
  PlanResult result;
  result.statistics.heuristic = heuristicName(parameters_.heuristic);
  const auto finish = [&](PlanResult* r) {
    PlanStatistics& s = r->statistics;
    s.time_total = seconds(Clock::now() - start_time);
    if (graph_->map() == &map) {
      s.time_terrain = graph_->terrainTime();
      s.time_safety = graph_->safetyTime();
      s.sole_queries = graph_->evaluations();
    }
    // time_heuristic holds no sole query (those are in time_terrain and time_safety), so the four
    // parts add up to time_total; the max only absorbs the clock's rounding.
    s.time_search = std::max(0.0, s.time_total - s.time_terrain - s.time_safety - s.time_heuristic);
    return *r;
  };

  if (!finite(request.start_left) || !finite(request.start_right) || !finite(request.goal) ||
      !(request.time_limit >= 0.0 && request.time_limit <= kMaxRequestTimeLimit)) {
    result.status = PlanStatus::kInvalidArgument;
    result.message = "start feet and goal must be finite, the time limit in [0, 60] s";
    return finish(&result);
  }
  if (request.max_steps > kMaxRequestSteps) {
    result.status = PlanStatus::kInvalidArgument;
    result.message = "max_steps must be in [0, 65535] (0 = the default)";
    return finish(&result);
  }
  if (map.cellCount() == 0 || map.isEmpty()) {
    result.status = PlanStatus::kEmptyMap;
    result.message = "the terrain map holds no observed cell yet";
    return finish(&result);
  }
  graph_->setTerrain(&map, costs);
  FootstepGraph& graph = *graph_;
  const GoalStance goal = graph.goalStance(request.goal);
  {
    PlanResult checked = check(map, request, goal);
    if (checked.status != PlanStatus::kOk) {
      checked.statistics = result.statistics;
      return finish(&checked);
    }
  }
  const double time_limit = request.time_limit > 0.0 ? request.time_limit : parameters_.time_limit;
  // Cancel, feedback and the deadline are checked at every stage, the heuristic's included: the
  // progress callback runs at least every kFeedbackPeriod of wall time, and time_limit bounds the
  // whole call.
  const Clock::time_point deadline = start_time + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(std::min(time_limit, 1e6)));
  Clock::time_point next_feedback = start_time + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(kFeedbackPeriod));
  bool cancelled = false, past_deadline = false;
  SearchProgress progress_now;
  const auto interrupted = [&]() {
    if (cancelled || past_deadline) return true;
    const Clock::time_point now = Clock::now();
    if (now > deadline) past_deadline = true;
    if (progress && now >= next_feedback) {
      next_feedback = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kFeedbackPeriod));
      progress_now.elapsed = seconds(now - start_time);
      if (!progress(progress_now)) cancelled = true;
    }
    return cancelled || past_deadline;
  };
  // Heuristic time without the sole queries made inside it (they count in time_terrain/time_safety).
  const auto heuristic_work = [&](const auto& work) {
    const Clock::time_point t = Clock::now();
    const double soles = graph_->terrainTime() + graph_->safetyTime();
    const auto done = work();
    result.statistics.time_heuristic +=
        seconds(Clock::now() - t) - (graph_->terrainTime() + graph_->safetyTime() - soles);
    return done;
  };
  const std::uint32_t max_expansions = request.max_expansions > 0 ? request.max_expansions : parameters_.max_expansions;
  const std::uint32_t max_steps = std::min<std::uint32_t>(65535u, request.max_steps > 0 ? request.max_steps : parameters_.max_steps);
  PlanStatistics& stats = result.statistics;
  stats.suboptimality_bound = (parameters_.heuristic == HeuristicMode::kDijkstra || parameters_.heuristic == HeuristicMode::kNone)
                                  ? (parameters_.heuristic == HeuristicMode::kNone ? 1.0 : parameters_.heuristic_weight)
                                  : kInf;

  // Already standing at the goal.
  if (graph.nearGoal(goal, request.start_left, Leg::kLeft) && graph.nearGoal(goal, request.start_right, Leg::kRight)) {
    result.status = PlanStatus::kOk;
    result.reaches_goal = true;
    result.message = "the feet already stand at the goal";
    result.best_distance_to_goal = midDistance(request.start_left, request.start_right, request.goal);
    return finish(&result);
  }
  const auto build_heuristic = [&] {
    // At most half of the request's time for the coarse-lattice Dijkstra (cut short it stays admissible).
    const bool built = heuristic_work([&] {
      return dijkstra_.build(graph, goal, {request.start_left, request.start_right},
                             0.5 * time_limit - seconds(Clock::now() - start_time), interrupted);
    });
    stats.heuristic_kept = dijkstra_.keptAcrossChange();
    return built && !cancelled && !past_deadline;
  };
  const auto heuristic_failed = [&] {
    // Nothing to search with yet (or no time left to): cancelled, or out of time.
    result.status = cancelled ? PlanStatus::kPreempted : PlanStatus::kTimeout;
    result.partial = !cancelled;
    result.message = cancelled ? "planning was cancelled" : "time limit reached while building the heuristic";
    result.best_distance_to_goal = midDistance(request.start_left, request.start_right, request.goal);
    return finish(&result);
  };
  if (parameters_.heuristic == HeuristicMode::kDijkstra && parameters_.stale_expansion_budget > 0 &&
      !last_materials_.empty() && costs.entries() != last_costs_ &&
      planCostRise(last_materials_, last_costs_, costs.entries(), parameters_.support.unknown_cost,
                   parameters_.safety_weight) > (parameters_.stale_heuristic_weight - 1.0) * last_cost_) {
    // The last plan's own footholds rose past the stale bound: the kept values would lie far below
    // the new cost-to-go (Fig. 9 after an ascertainment), so no search on them.
    dijkstra_.forget();
  }
  if (parameters_.heuristic == HeuristicMode::kDijkstra && !build_heuristic()) return heuristic_failed();

  std::uint32_t goal_node = 0;
  bool found = false, timed_out = false, expansion_limit = false, depth_limited = false;
  std::uint32_t best = 0;
  double best_distance = kInf;
  // Least f first; among equal f an exact h first (a frontier bound at the same f may hide a dearer
  // node, whose exact h would cost the lattice search a whole key level), then the deeper node.
  const auto heap_less = [](const OpenEntry& a, const OpenEntry& b) {
    return a.f > b.f || (a.f == b.f && (a.exact < b.exact || (a.exact == b.exact && a.g < b.g)));
  };
  const FootPose2D* start_feet = start_feet_;
  // A search on a kept heuristic that outgrows stale_expansion_budget starts again on a rebuilt one
  // (the old values lie far below the new cost-to-go somewhere the last plan did not pass).
  bool restart = false;
  do {
    restart = false;
    nodes_.clear();
    open_.clear();
    node_index_.clear();
    // A heuristic kept across a change may lie below the new cost-to-go: weighted, so that A* does
    // not expand every plan that was optimal before (the bound reported with it).
    const bool stale = parameters_.heuristic == HeuristicMode::kDijkstra && dijkstra_.stale();
    const double epsilon = stale ? std::max(parameters_.heuristic_weight, parameters_.stale_heuristic_weight)
                                 : parameters_.heuristic_weight;
    if (parameters_.heuristic == HeuristicMode::kDijkstra) stats.suboptimality_bound = epsilon;
    const std::uint32_t stale_budget =
        stale && parameters_.stale_expansion_budget > 0 ? stats.expansions + parameters_.stale_expansion_budget : 0;
    start_feet_[0] = request.start_left;
    start_feet_[1] = request.start_right;
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      Node root;
      graph.snap(start_feet[static_cast<std::size_t>(leg)], leg, &root.state);
      root.z = graph.footholdAt(start_feet[static_cast<std::size_t>(leg)]).z;
      root.root = true;
      root.parent = static_cast<std::uint32_t>(nodes_.size());
      bool inserted;
      node_index_.findOrInsert(root.state.key(), static_cast<std::uint32_t>(nodes_.size()), &inserted);
      nodes_.push_back(root);
      open_.push_back({0.0, 0.0f, root.parent, 1u});
      std::push_heap(open_.begin(), open_.end(), heap_less);
    }

    found = timed_out = expansion_limit = depth_limited = false;
    best = 0;
    best_distance = kInf;
    while (!open_.empty()) {
      std::pop_heap(open_.begin(), open_.end(), heap_less);
      const OpenEntry entry = open_.back();
      open_.pop_back();
      Node& top = nodes_[entry.node];
      if (top.closed || entry.g > static_cast<float>(top.g)) continue;  // stale entry
      if (!top.h_exact) {
        // Its h was the lattice search's frontier bound when it was queued: extend that search past
        // this f if needed, then expand the node only if its exact h keeps it first (else it goes
        // back with that h).
        if (!dijkstra_.latticeSettled(top.state)) {
          heuristic_work([&] {
            dijkstra_.extendFor(graph, top.state, top.h, 0.5 * time_limit - seconds(Clock::now() - start_time),
                                interrupted);
            return true;
          });
          if (cancelled) break;
        }
        bool exact = false;
        const double h = heuristic(top, poseOf(top), poseOf(nodes_[top.parent]), goal, &exact);
        top.h_exact = exact;
        // Compared as stored (a float): a double a float ulp above it would put the node back forever.
        if (static_cast<float>(h) > top.h) {
          top.h = static_cast<float>(h);
          open_.push_back({quantized(top.g + epsilon * h), static_cast<float>(top.g), entry.node, exact ? 1u : 0u});
          std::push_heap(open_.begin(), open_.end(), heap_less);
          continue;
        }
      }
      if (top.goal) {
        found = true;
        goal_node = entry.node;
        break;
      }
      top.closed = true;
      const Node n = top;  // nodes_ may grow below
      const std::uint32_t index = entry.node;
      ++stats.expansions;
      const FootPose2D pose = poseOf(n);
      const FootPose2D other = n.root ? start_feet[static_cast<std::size_t>(otherLeg(n.state.leg))] : poseOf(nodes_[n.parent]);
      // The swing foot of every successor starts where `other` stands (the roots are nodes 0 and 1).
      const float other_z = n.root ? nodes_[static_cast<std::size_t>(otherLeg(n.state.leg))].z : nodes_[n.parent].z;
      if (!n.root) {
        const double d = midDistance(pose, other, request.goal);
        if (d < best_distance || (d == best_distance && n.g < nodes_[best].g)) {
          best_distance = d;
          best = index;
        }
      }
      if (stats.expansions >= max_expansions) {
        expansion_limit = true;
        break;
      }
      if (stats.expansions == stale_budget) {
        restart = true;
        break;
      }
      // The clock on every expansion but the roots' (a few ns against the ~150 successors of one; with
      // the lattice heuristic a whole plan may take only a dozen expansions).
      if (!n.root) {
        progress_now.expansions = stats.expansions;
        progress_now.best_distance_to_goal = std::isinf(best_distance) ? 0.0 : best_distance;
        if (interrupted()) {
          timed_out = past_deadline && !cancelled;
          break;
        }
      }
      if (n.depth >= max_steps) {
        depth_limited = true;
        continue;
      }
      const auto relax = [&](const LatticeState& state, std::uint64_t key, float z, double cost, bool is_goal) {
        ++stats.generated;
        const double g = n.g + cost;
        // A node already reached at least as cheaply needs neither h nor the swing check.
        if (const std::uint32_t* known = node_index_.find(key); known != nullptr && g >= nodes_[*known].g - 1e-9) return;
        if (!graph.swingClear(other, other_z, graph.pose(state), z)) return;  // the swing cannot clear the terrain
        double h = 0.0;
        bool exact = true;
        if (!is_goal) {
          Node probe;
          probe.state = state;
          h = heuristic(probe, graph.pose(state), pose, goal, &exact);
          if (std::isinf(h)) return;  // no goal reachable from there: never stored
        }
        bool inserted;
        const std::uint32_t slot = *node_index_.findOrInsert(key, static_cast<std::uint32_t>(nodes_.size()), &inserted);
        if (inserted) {
          Node m;
          m.state = state;
          m.z = z;
          m.goal = is_goal;
          nodes_.push_back(m);
        } else if (g >= nodes_[slot].g - 1e-9) {
          return;
        } else if (nodes_[slot].closed) {
          nodes_[slot].closed = false;
          ++stats.reopened;
        }
        Node& m = nodes_[slot];
        m.g = g;
        m.parent = index;
        m.depth = static_cast<std::uint16_t>(n.depth + 1);
        m.h = static_cast<float>(h);
        m.h_exact = exact;
        open_.push_back({quantized(g + epsilon * m.h), static_cast<float>(g), slot, exact ? 1u : 0u});
        std::push_heap(open_.begin(), open_.end(), heap_less);
      };
      LatticeState closing;
      double closing_cost;
      if (graph.closingStep(goal, pose, n.state.leg, n.z, &closing, &closing_cost)) {
        // One goal node per closing leg, so that its state is always the leg it closes with.
        relax(closing, kGoalKey - static_cast<std::uint64_t>(closing.leg),
              graph.foothold(closing.ix, closing.iy, closing.heading).z, closing_cost, true);
      }
      const auto visit = [&](const LatticeState& state, const Foothold& f, double cost) {
        relax(state, state.key(), f.z, cost, false);
      };
      if (n.root) {
        graph.forEachStartSuccessor(pose, n.state.leg, n.z, visit);
      } else {
        graph.forEachSuccessor(n.state, n.z, visit);
      }
    }

    if (restart) {
      dijkstra_.forget();
      stats.heuristic_rebuilt = true;
      if (!build_heuristic()) return heuristic_failed();
    }
  } while (restart);
  if (parameters_.heuristic == HeuristicMode::kDijkstra) {
    stats.lattice_settled = static_cast<std::uint32_t>(dijkstra_.latticeSettledCount());
  }
  if (found) {
    buildPlan(goal_node, &result);
    result.status = PlanStatus::kOk;
    stats.path_cost = nodes_[goal_node].g;
    last_materials_.clear();
    for (const PlannedFootstep& step : result.full_plan) last_materials_.push_back(step.material);
    last_costs_ = costs.entries();
    last_cost_ = stats.path_cost;
    const Node& last = nodes_[goal_node];
    result.best_distance_to_goal = midDistance(poseOf(last), poseOf(nodes_[last.parent]), request.goal);
    std::ostringstream text;
    text << "plan of " << result.full_plan.size() << " steps, cost " << stats.path_cost;
    if (result.first_unknown_index >= 0) {
      text << "; cut before the first unknown foothold (step " << result.first_unknown_index << ", "
           << (result.full_plan[static_cast<std::size_t>(result.first_unknown_index)].material.empty()
                   ? std::string("unlabelled")
                   : result.full_plan[static_cast<std::size_t>(result.first_unknown_index)].material)
           << ")";
    }
    result.message = text.str();
  } else if (cancelled) {
    result.status = PlanStatus::kPreempted;
    result.message = "planning was cancelled";
  } else if (timed_out || expansion_limit || depth_limited) {
    const char* limit = timed_out ? "time limit" : (expansion_limit ? "expansion limit" : "step limit");
    result.partial = true;
    if (!std::isinf(best_distance)) {
      buildPlan(best, &result);
      result.status = PlanStatus::kPartialPlan;
      stats.path_cost = nodes_[best].g;
      result.best_distance_to_goal = best_distance;
      std::ostringstream text;
      text << limit << " reached: partial plan of " << result.full_plan.size() << " steps ending " << best_distance
           << " m from the goal";
      result.message = text.str();
    } else {
      result.status = timed_out ? PlanStatus::kTimeout : PlanStatus::kPartialPlan;
      result.message = std::string(limit) + " reached before any step was found";
      result.best_distance_to_goal = midDistance(request.start_left, request.start_right, request.goal);
    }
  } else {
    result.status = PlanStatus::kNoPath;
    result.message = "no footstep path reaches the goal (search space exhausted after " +
                     std::to_string(stats.expansions) + " expansions)";
    result.best_distance_to_goal = std::isinf(best_distance)
                                       ? midDistance(request.start_left, request.start_right, request.goal)
                                       : best_distance;
  }
  result.reaches_goal = result.status == PlanStatus::kOk && result.first_unknown_index < 0;
  return finish(&result);
}

void FootstepPlanner::buildPlan(std::uint32_t last, PlanResult* result) {
  std::vector<std::uint32_t> chain;
  for (std::uint32_t i = last; !nodes_[i].root; i = nodes_[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  const terrain::TerrainMap& map = *graph_->map();
  result->full_plan.clear();
  result->first_unknown_index = -1;
  // Where each foot stands before its next swing: the start feet (nodes 0 and 1), then its steps.
  FootPose2D foot[2] = {start_feet_[0], start_feet_[1]};
  float foot_z[2] = {nodes_[0].z, nodes_[1].z};
  for (const std::uint32_t i : chain) {
    const Node& n = nodes_[i];
    const Foothold& f = graph_->foothold(n.state.ix, n.state.iy, n.state.heading);
    PlannedFootstep step;
    step.leg = n.state.leg;
    step.pose = poseOf(n);
    step.z = f.z;
    step.orientation = soleOrientation(step.pose.yaw, f.normal_x, f.normal_y);
    step.material = map.labelName(f.label);
    step.safety_cost = f.safety_cost;
    step.known = f.known;
    step.supported_fraction = f.supported_fraction;
    const auto leg = static_cast<std::size_t>(n.state.leg);
    step.swing_height = graph_->swingApex(foot[leg], foot_z[leg], step.pose, f.z);
    foot[leg] = step.pose;
    foot_z[leg] = f.z;
    if (!step.known && result->first_unknown_index < 0) {
      result->first_unknown_index = static_cast<int>(result->full_plan.size());
    }
    result->full_plan.push_back(step);
  }
  const std::size_t cut = result->first_unknown_index < 0 ? result->full_plan.size()
                                                          : static_cast<std::size_t>(result->first_unknown_index);
  result->steps.assign(result->full_plan.begin(), result->full_plan.begin() + static_cast<std::ptrdiff_t>(cut));
}

}  // namespace safe_locomotion::planner
