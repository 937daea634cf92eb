#include "safe_locomotion/planner/heuristics.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace safe_locomotion::planner {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
/// Headings per heading group of the coarse lattice: 1 (grouping 3 headings made the bound looser
/// and the Fig. 6 search 5x larger for a 3x cheaper Dijkstra).
constexpr int kHeadingsPerGroup = 1;
/// Most nodes of the lattice Dijkstra (4 bytes each, plus its queue): the 8 m x 8 m map at 0.02 m
/// with 36 headings has 11.5 M.
constexpr std::size_t kMaxLatticeNodes = std::size_t{1} << 24;

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

bool sameFeet(const std::array<FootPose2D, 2>& a, const std::array<FootPose2D, 2>& b) {
  for (std::size_t i = 0; i < 2; ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].yaw != b[i].yaw) return false;
  }
  return true;
}

bool sameGoal(const GoalStance& a, const GoalStance& b) {
  for (int i = 0; i < 2; ++i) {
    if (a.foot[i].x != b.foot[i].x || a.foot[i].y != b.foot[i].y || a.foot[i].yaw != b.foot[i].yaw ||
        a.on_map[i] != b.on_map[i]) {
      return false;
    }
  }
  return true;
}
}  // namespace

bool DijkstraHeuristic::buildLevels(FootstepGraph& graph, const StopCheck& stop) {
  levels_graph_ = nullptr;  // stale until complete
  have_goal_ = false;
  const terrain::TerrainMap& map = *graph.map();
  const PlannerParameters& p = graph.parameters();
  m_ = std::max(1, static_cast<int>(std::lround(p.heuristic_resolution / map.resolution())));
  fine_resolution_ = map.resolution();
  fine_x_ = map.sizeX();
  fine_y_ = map.sizeY();
  size_x_ = (fine_x_ + m_ - 1) / m_;
  size_y_ = (fine_y_ + m_ - 1) / m_;
  origin_ = map.geometry().origin;
  const std::size_t cells = static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_);
  const std::size_t nodes = cells * kLevels;
  level_cost_.assign(nodes, kInf);
  level_count_.assign(cells, 0);
  level_box_.assign(nodes * 4, 0.0f);
  fine_level_.assign(map.cellCount(), 255);
  lm_ = p.lattice_resolution > 0.0 ? std::max(1, static_cast<int>(std::lround(p.lattice_resolution / map.resolution()))) : m_;
  heading_group_ = std::min(kHeadingsPerGroup, p.heading_count);
  group_count_ = (p.heading_count + heading_group_ - 1) / heading_group_;
  // Bounded memory: on a map too big for the requested lattice cell, a coarser one (still admissible).
  const auto lattice_nodes = [&](int m) {
    return static_cast<std::size_t>((fine_x_ + m - 1) / m) * static_cast<std::size_t>((fine_y_ + m - 1) / m) *
           static_cast<std::size_t>(group_count_) * 2;
  };
  while (lattice_nodes(lm_) > kMaxLatticeNodes) ++lm_;
  lsize_x_ = (fine_x_ + lm_ - 1) / lm_;
  lsize_y_ = (fine_y_ + lm_ - 1) / lm_;
  cell_landing_.assign(static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_), kInf);
  cell_all_groups_.assign(cell_landing_.size(), 0);
  group_block_.assign(cell_landing_.size(), kNoBlock);
  group_landing_.clear();
  // Levels: the map cells of each coarse cell grouped by their lower bound of the safety cost.
  // Distinct headings spread out: each step of the scan halves the largest gap left.
  std::vector<int> scan_order;
  {
    const int distinct = graph.distinctHeadings();
    std::vector<std::uint8_t> taken(static_cast<std::size_t>(distinct), 0);
    for (int step = distinct; scan_order.size() < static_cast<std::size_t>(distinct); step = std::max(1, step / 2)) {
      for (int h = 0; h < distinct; h += step) {
        if (!taken[static_cast<std::size_t>(h)]) {
          taken[static_cast<std::size_t>(h)] = 1;
          scan_order.push_back(h);
        }
      }
    }
  }
  const float c_max = static_cast<float>(p.max_safety_cost);
  const float w_s = static_cast<float>(p.safety_weight);
  for (int iy = 0; iy < fine_y_; ++iy) {
    if (stop && stop()) return false;  // a row: at most a few ms of sole queries
    for (int ix = 0; ix < fine_x_; ++ix) {
      const std::size_t fine = map.index(ix, iy);
      // The cheap bound first: above c_max (or too little observed), no sole centred here is usable.
      float bound = graph.evaluator().costLowerBound(fine, p.min_supported_fraction);
      if (bound > c_max) continue;
      const std::size_t lattice_cell = static_cast<std::size_t>(iy / lm_) * lsize_x_ + ix / lm_;
      if (graph.headingInvariant(ix, iy)) {
        // Flat and of one label: every heading is usable at exactly that bound, no sole query.
        cell_all_groups_[lattice_cell] = 1;
      } else {
        // Elsewhere (object borders) the least cost of a usable sole over the headings, stopping
        // at the first that reaches the cheap bound: with the cheap bound alone the rims of the
        // footholds, where no sole fits, count as landings and the bound from the start hops
        // across them. Now that the lattice search's key holds the body-point bound, that costs
        // Fig. 6 8 % more nodes (71 864 instead of 66 846) against 30 537 -> 13 402 sole queries,
        // but Fig. 9 2.6x more (1.09 M instead of 413 k), and leaving out only cells beside
        // nothing higher than a step up did not win that back: the scan stays.
        // The headings in a spread order (0, 90, 45, 135 degrees, ...): beside a straight edge the
        // soles along it are the usable ones, found after a few queries instead of up to half of
        // them (the result is the same in any order).
        const float cheap = bound;
        bound = kInf;
        for (std::size_t k = 0; k < scan_order.size() && bound > cheap; ++k) {
          const int h = scan_order[k];
          // Near the map's border most headings leave the observed cells: no sole query for those.
          if (graph.evaluator().tooFewObserved(ix, iy, h, p.min_supported_fraction)) continue;
          const Foothold& f = graph.foothold(ix, iy, h);
          if (f.valid()) bound = std::min(bound, f.safety_cost);
        }
        if (std::isinf(bound)) continue;  // no sole centred here is ever usable
      }
      cell_landing_[lattice_cell] = std::min(cell_landing_[lattice_cell], 1.0f + w_s * bound);
      const std::size_t c = static_cast<std::size_t>(iy / m_) * size_x_ + ix / m_;
      int level = 0;
      while (level < level_count_[c] && level_cost_[c * kLevels + level] != w_s * bound) ++level;
      if (level == level_count_[c]) {
        if (level < kLevels) {
          ++level_count_[c];
        } else {
          level = kLevels - 1;  // full: merge into the last level (least cost, union of boxes)
        }
      }
      const std::size_t node = c * kLevels + level;
      const Eigen::Vector2d centre = map.cellCenter(ix, iy);
      float* box = &level_box_[node * 4];
      if (std::isinf(level_cost_[node])) {
        box[0] = box[2] = static_cast<float>(centre.x());
        box[1] = box[3] = static_cast<float>(centre.y());
        level_cost_[node] = w_s * bound;
      } else {
        box[0] = std::min(box[0], static_cast<float>(centre.x()));
        box[1] = std::min(box[1], static_cast<float>(centre.y()));
        box[2] = std::max(box[2], static_cast<float>(centre.x()));
        box[3] = std::max(box[3], static_cast<float>(centre.y()));
        level_cost_[node] = std::min(level_cost_[node], w_s * bound);
      }
      fine_level_[fine] = static_cast<std::uint8_t>(level);
    }
  }
  buildCoarseSteps(graph);
  levels_graph_ = &graph;
  levels_graph_id_ = graph.id();
  levels_stamp_ = graph.terrainStamp();
  snapshot_.take(map);
  levels_costs_ = graph.costEntries();
  return true;
}

void DijkstraHeuristic::buildCoarseSteps(const FootstepGraph& graph) {
  // Every fine step (dx, dy) from a fine cell of coarse cell X lands in coarse cell X + floor((x0 +
  // dx) / m) for some x0 in [0, m): the offsets floor(dx / m) and floor((dx + m - 1) / m). The
  // union over the headings of a group and over those offsets is the coarse node's successor set.
  const LatticeSuccessors& successors = graph.successors();
  const int headings = successors.headingCount();
  coarse_predecessors_.assign(static_cast<std::size_t>(group_count_) * 2, {});
  std::vector<std::uint8_t> seen;
  int reach = 0;  // largest coarse offset of any step [cells]
  for (int h = 0; h < headings; ++h) {
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      for (const LatticeStep& step : successors.steps(h, swing)) {
        reach = std::max({reach, std::abs(floorDiv(step.dx, lm_)) + 1, std::abs(floorDiv(step.dy, lm_)) + 1});
      }
    }
  }
  coarse_reach_ = reach;
  const int span = 2 * reach + 3;
  // With one map cell and one heading per lattice node, each coarse step is one real step: the
  // search can check the stride-and-height limit on it as the forward search does.
  const bool exact = lm_ == 1 && heading_group_ == 1;
  const double stride_with_height = graph.model().limits.max_stride_with_height;  // every coarse offset lies within +-span/2 cells
  for (int group = 0; group < group_count_; ++group) {
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      seen.assign(static_cast<std::size_t>(span * span * group_count_), 0);
      for (int h = group * heading_group_; h < std::min(headings, (group + 1) * heading_group_); ++h) {
        for (const LatticeStep& step : successors.steps(h, swing)) {
          const int target = ((h + step.dheading) % headings + headings) % headings / heading_group_;
          for (int ox : {floorDiv(step.dx, lm_), floorDiv(step.dx + lm_ - 1, lm_)}) {
            for (int oy : {floorDiv(step.dy, lm_), floorDiv(step.dy + lm_ - 1, lm_)}) {
              const std::size_t key =
                  (static_cast<std::size_t>(oy + span / 2) * span + static_cast<std::size_t>(ox + span / 2)) *
                      static_cast<std::size_t>(group_count_) +
                  static_cast<std::size_t>(target);
              if (seen[key]) continue;
              seen[key] = 1;
              // Index of the predecessor (ox, oy cells back, heading group `group`, the other leg)
              // relative to the node (its cell, group `target`, leg `swing`).
              const std::int64_t cells = static_cast<std::int64_t>(lsize_x_) * lsize_y_;
              const std::int64_t delta =
                  -(static_cast<std::int64_t>(oy) * lsize_x_ + ox) +
                  ((group - target) * 2 + (static_cast<int>(otherLeg(swing)) - static_cast<int>(swing))) * cells;
              coarse_predecessors_[static_cast<std::size_t>(target) * 2 + static_cast<std::size_t>(swing)].push_back(
                  {static_cast<std::int16_t>(ox), static_cast<std::int16_t>(oy), static_cast<std::int16_t>(group),
                   static_cast<std::int32_t>(delta), step.forward,
                   exact && std::abs(step.forward) > stride_with_height});
            }
          }
        }
      }
    }
  }
  buildBodyPoint(graph);
  // In memory order: the relaxations of one node then sweep its neighbourhood forwards.
  for (std::vector<CoarseStep>& steps : coarse_predecessors_) {
    std::sort(steps.begin(), steps.end(),
              [](const CoarseStep& a, const CoarseStep& b) { return a.node_delta < b.node_delta; });
  }
}

void DijkstraHeuristic::seedLattice(FootstepGraph& graph, const GoalStance& goal) {
  // H(n) = least over the coarse successors n' of landing(n') + H(n'); at a node holding a pose near
  // its leg's goal foot, the closing step onto the other goal foot also ends the plan.
  const std::size_t cells = static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_);
  lattice_to_go_.reset(cells * static_cast<std::size_t>(group_count_) * 2);
  lattice_done_.assign(lattice_to_go_.size(), false);
  settled_count_ = 0;
  heap_.clear();
  frontier_ = 0.0f;
  const terrain::TerrainMap& map = *graph.map();
  const PlannerParameters& p = graph.parameters();
  const int radius = static_cast<int>(std::ceil(p.goal_position_tolerance / map.resolution()));
  const int turns = static_cast<int>(std::ceil(p.goal_yaw_tolerance / (2.0 * M_PI / p.heading_count)));
  std::vector<std::size_t> seeds;
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const LatticeState& target = goal.snapped[static_cast<std::size_t>(otherLeg(leg))];
    if (!goal.on_map[0] || !goal.on_map[1]) continue;
    const Foothold& f = graph.foothold(target.ix, target.iy, target.heading);
    if (!f.valid()) continue;
    const float close_cost = static_cast<float>(stepCost(p.safety_weight, f.safety_cost));
    const LatticeState& s = goal.snapped[static_cast<std::size_t>(leg)];
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        for (int dh = -turns; dh <= turns; ++dh) {
          const LatticeState t{s.ix + dx, s.iy + dy, ((s.heading + dh) % p.heading_count + p.heading_count) % p.heading_count, leg};
          if (!map.contains(t.ix, t.iy) || !graph.nearGoal(goal, graph.pose(t), leg)) continue;
          const std::size_t node = latticeNode(t.ix / lm_, t.iy / lm_, t.heading / heading_group_, leg);
          if (std::isinf(lattice_to_go_[node])) seeds.push_back(node);
          if (close_cost < lattice_to_go_[node]) lattice_to_go_.set(node, close_cost);
        }
      }
    }
  }
  // The seeds only (a few hundred nodes): no scan of the whole lattice.
  for (const std::size_t node : seeds) {
    const float key = lattice_to_go_[node] + startBound(node);
    if (!std::isinf(key)) heap_.push(key, static_cast<std::uint32_t>(node));
  }
}

void DijkstraHeuristic::rebuildHeap() {
  // Every node with a tentative value and not settled yet, keyed by H + the bound from the start.
  heap_.clear();
  for (std::size_t node = 0; node < lattice_to_go_.size(); ++node) {
    if (lattice_done_[node] || std::isinf(lattice_to_go_[node])) continue;
    const float key = lattice_to_go_[node] + startBound(node);
    if (!std::isinf(key)) heap_.push(key, static_cast<std::uint32_t>(node));
  }
}

bool DijkstraHeuristic::boundFromStart(FootstepGraph& graph, const std::array<FootPose2D, 2>& start,
                                       const StopCheck& stop) {
  have_start_ = false;
  // hs(cell): a lower bound of the cost of the landings from the start feet up to one in the cell.
  // The level Dijkstra seeded at the start feet counts a chain's landings from the seed's on and
  // without the last one's; adding the last landing and taking off the dearest seed's gives a
  // bound that is consistent along the lattice's steps (each a hop <= R1 between levels).
  const Eigen::Vector2d feet[2] = {{start[0].x, start[0].y}, {start[1].x, start[1].y}};
  std::vector<float> from_start;
  if (!solve(one_step_reach_, feet, 2, 1.0f, &from_start, stop)) return false;
  float seed_landing = 1.0f;
  const std::size_t coarse = static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_);
  for (std::size_t c = 0; c < coarse; ++c) {
    for (int level = 0; level < level_count_[c]; ++level) {
      const std::size_t node = c * kLevels + static_cast<std::size_t>(level);
      if (from_start[node] == 0.0f) seed_landing = std::max(seed_landing, 1.0f + level_cost_[node]);
    }
  }
  // The same for the safety sum alone (landings cost w_s s): added to the body-point bound, which
  // counts landings only. Same seeds, the dearest seed's safety taken off.
  std::vector<float> safety_from_start;
  const bool body = !body_offset_.empty() && graph.parameters().safety_weight > 0.0;
  if (body && !solve(one_step_reach_, feet, 2, 0.0f, &safety_from_start, stop)) return false;
  const float seed_safety = seed_landing - 1.0f;
  safety_start_.assign(body ? static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_) : 0, kInf);
  cell_start_.assign(static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_), kInf);
  for (int iy = 0; iy < fine_y_; ++iy) {
    for (int ix = 0; ix < fine_x_; ++ix) {
      const std::uint8_t level = fine_level_[static_cast<std::size_t>(iy) * fine_x_ + ix];
      if (level == 255) continue;
      const std::size_t node = (static_cast<std::size_t>(iy / m_) * size_x_ + ix / m_) * kLevels + level;
      if (std::isinf(from_start[node])) continue;
      const float bound = std::max(0.0f, from_start[node] + 1.0f + level_cost_[node] - seed_landing);
      float& cell = cell_start_[static_cast<std::size_t>(iy / lm_) * lsize_x_ + ix / lm_];
      cell = std::min(cell, bound);
      if (body && !std::isinf(safety_from_start[node])) {
        float& safety = safety_start_[static_cast<std::size_t>(iy / lm_) * lsize_x_ + ix / lm_];
        safety = std::min(safety, std::max(0.0f, safety_from_start[node] + level_cost_[node] - seed_safety));
      }
    }
  }
  // Turning: consecutive footholds differ in heading by at most the successor table's largest turn
  // (the first step from a real, off-lattice start foot by up to half a heading bin more), and each
  // landing costs >= 1, so a foot at heading h needs at least this many landings: consistent along
  // the lattice's steps, like the cell bound, and the larger of the two is kept. Without it every
  // heading of a cell shared the cell's bound, and a goal behind the robot settled 1.6 M nodes.
  const int headings = graph.parameters().heading_count;
  turn_start_.assign(static_cast<std::size_t>(group_count_), 0.0f);
  int max_turn = 0;
  for (int h = 0; h < headings; ++h) {
    for (Leg swing : {Leg::kLeft, Leg::kRight}) {
      for (const LatticeStep& step : graph.successors().steps(h, swing)) max_turn = std::max(max_turn, std::abs(step.dheading));
    }
  }
  if (heading_group_ == 1 && max_turn > 0) {
    const double bin = 2.0 * M_PI / headings;
    for (int h = 0; h < headings; ++h) {
      double fewest = std::numeric_limits<double>::infinity();
      for (const FootPose2D& foot : start) {
        const double off = std::abs(wrapAngle(h * bin - foot.yaw)) - 0.5 * bin;
        fewest = std::min(fewest, off <= 1e-9 ? 0.0 : std::ceil(off / (max_turn * bin) - 1e-9));
      }
      turn_start_[static_cast<std::size_t>(h)] = static_cast<float>(fewest);
    }
  }
  // The start feet's own lattice nodes: once one is settled, the search knows the plan's cost.
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    LatticeState state;
    const bool on = graph.snap(start[static_cast<std::size_t>(leg)], leg, &state);
    root_nodes_[static_cast<std::size_t>(leg)] =
        on ? latticeNode(state.ix / lm_, state.iy / lm_, state.heading / heading_group_, leg) : kNoNode;
  }
  // The first steps the forward search can take from the real (off-lattice) start feet, with their
  // costs: the plan's cost is the least of cost + H over them (the start feet's lattice nodes stand
  // up to half a cell and half a heading bin off and may step where the real feet cannot).
  first_steps_.clear();
  first_cell_.assign(static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_), 0);
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const FootPose2D& foot = start[static_cast<std::size_t>(leg)];
    const float z = graph.footholdAt(foot).z;
    graph.forEachStartSuccessor(foot, leg, z, [&](const LatticeState& s, const Foothold&, double cost) {
      first_steps_.push_back({latticeNode(s.ix / lm_, s.iy / lm_, s.heading / heading_group_, s.leg), static_cast<float>(cost)});
      first_cell_[static_cast<std::size_t>(s.iy / lm_) * lsize_x_ + s.ix / lm_] = 1;
    });
  }
  bodyFromStart(start);
  stop_key_ = kInf;
  root_settled_ = false;
  shell_key_ = -1.0f;
  have_start_ = true;
  last_start_ = start;
  return true;
}

void DijkstraHeuristic::buildBodyPoint(const FootstepGraph& graph) {
  // A point fixed in each foot's frame, ox ahead and oy towards the other foot, moves by at most
  // D cells over any lattice step (the snapped table at every heading): the one with the least D.
  body_step_ = 0.0f;
  body_offset_.clear();
  if (lm_ != 1 || heading_group_ != 1) return;
  const LatticeSuccessors& successors = graph.successors();
  const int headings = successors.headingCount();
  const double res = fine_resolution_;
  std::vector<double> cosine(static_cast<std::size_t>(headings)), sine(static_cast<std::size_t>(headings));
  for (int h = 0; h < headings; ++h) {
    cosine[static_cast<std::size_t>(h)] = std::cos(2.0 * M_PI * h / headings);
    sine[static_cast<std::size_t>(h)] = std::sin(2.0 * M_PI * h / headings);
  }
  const auto offset = [&](int h, Leg leg, double ox, double oy, double* x, double* y) {
    h = (h % headings + headings) % headings;
    const double side = leg == Leg::kLeft ? -1.0 : 1.0;  // the other foot lies to the left foot's right
    *x = (cosine[static_cast<std::size_t>(h)] * ox - sine[static_cast<std::size_t>(h)] * side * oy) / res;
    *y = (sine[static_cast<std::size_t>(h)] * ox + cosine[static_cast<std::size_t>(h)] * side * oy) / res;
  };
  const auto largestMove = [&](double ox, double oy) {
    double largest = 0.0;
    for (int h = 0; h < headings; ++h) {
      for (Leg swing : {Leg::kLeft, Leg::kRight}) {
        double px, py;
        offset(h, otherLeg(swing), ox, oy, &px, &py);
        for (const LatticeStep& step : successors.steps(h, swing)) {
          double nx, ny;
          offset(h + step.dheading, swing, ox, oy, &nx, &ny);
          const double mx = step.dx + nx - px, my = step.dy + ny - py;
          largest = std::max(largest, mx * mx + my * my);
        }
      }
    }
    return std::sqrt(largest);
  };
  double best = std::numeric_limits<double>::infinity();
  for (double ox = 0.0; ox <= 0.061; ox += 0.02) {
    for (double oy = 0.06; oy <= 0.141; oy += 0.02) {
      const double move = largestMove(ox, oy);
      if (move < best - 1e-9) {
        best = move;
        body_ox_ = ox;
        body_oy_ = oy;
      }
    }
  }
  body_offset_.assign(static_cast<std::size_t>(group_count_) * 2 * 2, 0.0f);
  for (int h = 0; h < headings; ++h) {
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      double x, y;
      offset(h, leg, body_ox_, body_oy_, &x, &y);
      const std::size_t plane = static_cast<std::size_t>(h) * 2 + static_cast<std::size_t>(leg);
      body_offset_[plane * 2] = static_cast<float>(x + 0.5);  // from the cell's index to its centre
      body_offset_[plane * 2 + 1] = static_cast<float>(y + 0.5);
    }
  }
  body_move_ = static_cast<float>(best);
}

void DijkstraHeuristic::bodyFromStart(const std::array<FootPose2D, 2>& start) {
  // Over the first step from a real start foot the point moves by at most D + slack (measured on
  // the first steps themselves): k landings from the start move it at most slack + k D, so a foot
  // whose point lies d from the start foot's needs ceil((d - slack) / D) landings (each costs
  // >= 1). Consistent along every lattice step (it grows by at most 1), like the cell and turning
  // bounds it is combined with.
  body_step_ = 0.0f;
  if (body_offset_.empty()) return;
  const double res = fine_resolution_;
  double start_point[2][2];
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const FootPose2D& foot = start[static_cast<std::size_t>(leg)];
    const double side = leg == Leg::kLeft ? -1.0 : 1.0;
    const double c = std::cos(foot.yaw), s = std::sin(foot.yaw);
    start_point[static_cast<std::size_t>(leg)][0] = (foot.x - origin_.x() + c * body_ox_ - s * side * body_oy_) / res;
    start_point[static_cast<std::size_t>(leg)][1] = (foot.y - origin_.y() + s * body_ox_ + c * side * body_oy_) / res;
  }
  double first = body_move_;
  const std::size_t cells = static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_);
  for (const auto& first_step : first_steps_) {
    const std::size_t node = first_step.first;
    const std::size_t cell = node % cells;
    const std::size_t plane = node / cells;
    const Leg swing = static_cast<Leg>(plane & 1u);
    const double* from = start_point[static_cast<std::size_t>(otherLeg(swing))];
    const double bx = static_cast<double>(cell % static_cast<std::size_t>(lsize_x_)) + body_offset_[plane * 2];
    const double by = static_cast<double>(cell / static_cast<std::size_t>(lsize_x_)) + body_offset_[plane * 2 + 1];
    first = std::max(first, std::hypot(bx - from[0], by - from[1]));
  }
  for (int i = 0; i < 2; ++i) {
    body_start_[2 * i] = static_cast<float>(start_point[i][0]);
    body_start_[2 * i + 1] = static_cast<float>(start_point[i][1]);
  }
  body_slack_ = static_cast<float>(first - body_move_) + 1e-3f;  // and float rounding
  body_step_ = body_move_;
}

float DijkstraHeuristic::landingHeight(FootstepGraph& graph, std::size_t cell, int heading, bool* usable) const {
  const int ix = static_cast<int>(cell % static_cast<std::size_t>(lsize_x_));
  const int iy = static_cast<int>(cell / static_cast<std::size_t>(lsize_x_));
  const std::size_t fine = graph.map()->index(ix, iy);
  if (graph.headingInvariant(ix, iy)) {  // exactly flat under any sole there: its height
    *usable = true;
    return graph.map()->height()[fine];
  }
  const Foothold& f = graph.foothold(ix, iy, heading);
  *usable = f.valid();
  return f.z;
}

float DijkstraHeuristic::landingCost(FootstepGraph& graph, std::size_t cell, int group) {
  const float bound = cell_landing_[cell];
  if (std::isinf(bound) || cell_all_groups_[cell]) return bound;
  // A block of group_count_ values per cell, allocated when the cell is first asked (most cells
  // are flat or never reached: a dense array was 23 MB on the 8 m map).
  std::uint32_t& block = group_block_[cell];
  if (block == kNoBlock) {
    block = static_cast<std::uint32_t>(group_landing_.size() / static_cast<std::size_t>(group_count_));
    group_landing_.resize(group_landing_.size() + static_cast<std::size_t>(group_count_), std::numeric_limits<float>::quiet_NaN());
  }
  float& landing = group_landing_[block * static_cast<std::size_t>(group_count_) + static_cast<std::size_t>(group)];
  if (std::isnan(landing)) {
    // The least 1 + w_s * c_s of the usable soles of the group's headings centred in the cell (the
    // poses the forward search would land on: cached for it).
    landing = kInf;
    const int x0 = static_cast<int>(cell % static_cast<std::size_t>(lsize_x_)) * lm_;
    const int y0 = static_cast<int>(cell / static_cast<std::size_t>(lsize_x_)) * lm_;
    const PlannerParameters& p = graph.parameters();
    const float w_s = static_cast<float>(p.safety_weight);
    for (int iy = y0; iy < std::min(y0 + lm_, fine_y_); ++iy) {
      for (int ix = x0; ix < std::min(x0 + lm_, fine_x_); ++ix) {
        for (int h = group * heading_group_; h < std::min(p.heading_count, (group + 1) * heading_group_); ++h) {
          const Foothold& f = lm_ == 1 ? graph.foothold(ix, iy, h) : graph.probe(ix, iy, h);
          if (f.valid()) landing = std::min(landing, 1.0f + w_s * f.safety_cost);
        }
      }
    }
  }
  return landing;
}

bool DijkstraHeuristic::runLattice(FootstepGraph& graph, double time_budget, const StopCheck& stop) {
  // A* backwards from the goal towards the start feet, keyed by H + hs (consistent), so every node
  // it settles has its exact H. Its first run stops when the least key reaches the plan's cost (over
  // the forward search's first steps) and the first steps carrying it are settled; extendTo() and
  // extendFor() stop past a key, or once a node is settled. Any node n not settled has
  // H(n) >= frontier - hs(n), a lower bound that keeps A* optimal.
  const auto started = std::chrono::steady_clock::now();
  const std::size_t cells = static_cast<std::size_t>(lsize_x_) * static_cast<std::size_t>(lsize_y_);
  // The values as codes (a lower cost has the larger code), not reloaded after every push.
  std::uint32_t* const to_go = lattice_to_go_.codes();
  const float* const from_start = cell_start_.data();
  const float* const turn_start = turn_start_.data();
  const float* const landing = cell_landing_.data();
  const int width = lsize_x_, height = lsize_y_;
  std::size_t pops = 0;
  const std::uint8_t* const first_cell = first_cell_.data();
  const bool body_on = body_step_ > 0.0f;
  const float* const safety_start = safety_start_.empty() ? nullptr : safety_start_.data();
  float plan = kInf;  // the least cost + H of the first steps so far
  for (const auto& [first, cost] : first_steps_) plan = std::min(plan, cost + CostArray::value(to_go[first]));
  while (!heap_.empty()) {
    const auto [key, node] = heap_.top();
    if (!root_settled_ && key >= plan) {
      // The plan's cost is the least over the forward search's first steps of their cost + H
      // (tentative; `plan`, kept as they are reached). Every key below this one is settled, so no
      // first step can do better: the search stops here, before the nodes of this key (on a free
      // floor a whole ring of them, most on no good plan), but for the first steps that carry the
      // plan's cost (their successors on the plan are settled already): the forward search needs
      // their exact values, and a frontier bound there would tie with the plan's f. Ties pop
      // largest H first from here on, so those (next to the start) come first.
      root_settled_ = true;
      heap_.orderTies(to_go);
      shell_.clear();
      for (const auto& [first, cost] : first_steps_) {
        if (cost + CostArray::value(to_go[first]) <= plan) shell_.push_back(first);
      }
      shell_key_ = key;
    }
    if (shell_key_ >= 0.0f) {
      bool done = key > shell_key_;
      if (!done) {
        done = true;
        for (const std::size_t first : shell_) done = done && lattice_done_[first];
      }
      if (done) {
        shell_key_ = -1.0f;
        stop_key_ = -kInf;
        frontier_ = key;
        return true;
      }
    }
    if (key > stop_key_ || (target_ != kNoNode && lattice_done_[target_])) {
      frontier_ = key;
      return true;
    }
    if ((++pops & 1023u) == 0 &&
        (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > time_budget ||
         (stop && stop()))) {
      frontier_ = key;  // every node not settled yet has H + hs >= key: still a lower bound
      return false;
    }
    heap_.pop();
    if (lattice_done_[node]) continue;  // stale entry
    lattice_done_[node] = true;
    ++settled_count_;
    const float value = CostArray::value(to_go[node]);
    const std::size_t c = node % cells;
    const std::size_t plane = node / cells;
    const Leg leg = static_cast<Leg>(plane & 1u);
    const int group = static_cast<int>(plane >> 1);
    const float through = landingCost(graph, c, group) + value;  // a step landing on this node, then its H
    if (std::isinf(through)) continue;  // no usable sole to land on
    const std::uint32_t through_code = CostArray::code(through);
    float z_node = 0.0f;
    bool z_known = false;
    const int cx = static_cast<int>(c % static_cast<std::size_t>(width));
    const int cy = static_cast<int>(c / static_cast<std::size_t>(width));
    // Away from the border every predecessor is on the lattice: no bounds checks.
    const bool interior = cx >= coarse_reach_ && cy >= coarse_reach_ && cx < width - coarse_reach_ &&
                          cy < height - coarse_reach_;
    for (const CoarseStep& step :
         coarse_predecessors_[static_cast<std::size_t>(group) * 2 + static_cast<std::size_t>(leg)]) {
      if (!interior) {
        const int px = cx - step.dx, py = cy - step.dy;
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
      }
      const std::size_t from = static_cast<std::size_t>(static_cast<std::int64_t>(node) + step.node_delta);
      if (through_code > to_go[from]) {
        const std::size_t from_cell = static_cast<std::size_t>(static_cast<std::int64_t>(c) - step.dy * width - step.dx);
        // No sole can stand there: the forward search never asks for its value (the start feet's
        // nodes excepted: settling one of them sets the stop).
        if (std::isinf(landing[from_cell]) && from != root_nodes_[0] && from != root_nodes_[1]) continue;
        if (step.stride_limited) {
          // A long stride onto or off something higher or lower is not a step at all (as in the
          // forward search); from a pose where no sole stands the check is left out.
          bool usable = true;
          if (!z_known) {
            z_node = landingHeight(graph, c, group, &usable);
            z_known = true;
          }
          const float z_from = landingHeight(graph, from_cell, step.group, &usable);
          if (usable && !graph.stepHeightAllowed(z_from, z_node, step.forward)) continue;
        }
        to_go[from] = through_code;
        if (first_cell[from_cell] && !root_settled_) {
          for (const auto& [first, cost] : first_steps_) {
            if (first == from) plan = std::min(plan, cost + through);
          }
        }
        float start_bound = std::max(from_start[from_cell], turn_start[step.group]);
        if (body_on) {
          start_bound = std::max(start_bound, bodyBound(cx - step.dx, cy - step.dy,
                                                        static_cast<std::size_t>(step.group) * 2 +
                                                            static_cast<std::size_t>(otherLeg(leg))) +
                                                  (safety_start != nullptr ? safety_start[from_cell] : 0.0f));
        }
        if (std::isinf(start_bound)) continue;  // the start cannot reach it: never needed
        heap_.push(through + start_bound, static_cast<std::uint32_t>(from));
      }
    }
  }
  frontier_ = kInf;  // every node that can reach the goal and be reached from the start is settled
  return true;
}

void DijkstraHeuristic::extendTo(FootstepGraph& graph, float key, double time_budget, const StopCheck& stop) {
  if (lattice_to_go_.empty() || heap_.empty() || frontier_ > key) return;
  stop_key_ = key;
  lattice_complete_ = runLattice(graph, time_budget, stop);
  stop_key_ = -kInf;  // a later call goes on from the frontier
}

void DijkstraHeuristic::extendFor(FootstepGraph& graph, const LatticeState& state, float h, double time_budget,
                                  const StopCheck& stop) {
  if (lattice_to_go_.empty() || heap_.empty() || state.ix < 0 || state.iy < 0 || state.ix >= fine_x_ ||
      state.iy >= fine_y_) {
    return;
  }
  const std::size_t node = latticeNode(state.ix / lm_, state.iy / lm_, state.heading / heading_group_, state.leg);
  if (lattice_done_[node]) return;
  // Its bound frontier - hs exceeds h once the frontier passes h + hs; settled before that, it is exact.
  const float needed = h + startBound(node);
  if (frontier_ > needed) return;
  stop_key_ = needed;
  target_ = node;
  lattice_complete_ = runLattice(graph, time_budget, stop);
  target_ = kNoNode;
  stop_key_ = -kInf;
}

bool DijkstraHeuristic::build(FootstepGraph& graph, const GoalStance& goal, const std::array<FootPose2D, 2>& start,
                              double lattice_time_budget, const StopCheck& stop) {
  const auto started = std::chrono::steady_clock::now();
  bool fresh_levels = levels_graph_ != &graph || levels_graph_id_ != graph.id() || levels_stamp_ != graph.terrainStamp();
  kept_ = false;
  bool altered = false;
  if (fresh_levels && boundsStillHold(graph, &altered)) {
    // A new map version or cost table that made nothing cheaper: every value stays a lower bound.
    levels_stamp_ = graph.terrainStamp();
    snapshot_.take(*graph.map());
    levels_costs_ = graph.costEntries();
    fresh_levels = false;
    kept_ = true;
    stale_ = stale_ || altered;
  }
  if (fresh_levels) stale_ = false;
  if (fresh_levels && !buildLevels(graph, stop)) return false;
  lattice_time_budget -= std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const bool lattice = graph.parameters().lattice_resolution > 0.0;
  reused_ = !fresh_levels && have_goal_ && sameGoal(goal, last_goal_);
  if (reused_) {  // the cost-to-go depends on the terrain, the cost table and the goal only
    if (lattice) {
      // Settled values stay exact; a new start only re-keys the rest and moves the stop.
      if (!have_start_ || !sameFeet(start, last_start_)) {
        if (!boundFromStart(graph, start, stop)) return false;
        rebuildHeap();
      }
      lattice_complete_ = runLattice(graph, lattice_time_budget, stop);
    }
    return true;
  }
  tolerance_ = graph.parameters().goal_position_tolerance;
  one_step_reach_ = graph.successors().oneStepReach();
  two_step_reach_ = graph.successors().twoStepReach();
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const auto i = static_cast<std::size_t>(leg);
    goal_[i] = Eigen::Vector2d(goal.foot[i].x, goal.foot[i].y);
  }
  // Backward Dijkstras over the levels: one-step chains to either goal foot (safety only, and steps
  // with safety), and each foot's own two-step chain to its goal foot (steps with safety).
  const Eigen::Vector2d both[2] = {goal_[0], goal_[1]};
  // Each can take tens of ms on a big map: the stop check interrupts them (nothing is kept then).
  have_goal_ = false;
  if (!solve(one_step_reach_, both, 2, 0.0f, &safety_to_go_, stop) ||
      !solve(one_step_reach_, both, 2, 1.0f, &combined_to_go_, stop)) {
    return false;
  }
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const auto i = static_cast<std::size_t>(leg);
    if (!solve(two_step_reach_, &goal_[i], 1, 1.0f, &chain_to_go_[i], stop)) return false;
  }
  if (lattice) {
    if (!boundFromStart(graph, start, stop)) return false;
    seedLattice(graph, goal);
    lattice_complete_ = runLattice(graph, lattice_time_budget, stop);
  } else {
    lattice_to_go_.clear();  // off: latticeCostToGo() is 0
    lattice_complete_ = true;
  }
  last_goal_ = goal;
  have_goal_ = true;
  return true;
}

bool DijkstraHeuristic::solve(double reach_radius, const Eigen::Vector2d* goals, int goal_count, float step,
                              std::vector<float>* cost_to_go, const StopCheck& stop) const {
  const std::size_t cells = static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_);
  const std::size_t nodes = cells * kLevels;
  // Coarse cells that can hold two boxes within the reach of each other.
  std::vector<std::pair<int, int>> hops;
  const double cell = m_ * fine_resolution_;
  const int k = static_cast<int>(std::ceil(reach_radius / cell)) + 1;
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      const double gap = cell * std::hypot(std::max(std::abs(dx) - 1, 0), std::max(std::abs(dy) - 1, 0));
      if (gap <= reach_radius + 1e-9) hops.emplace_back(dx, dy);
    }
  }
  const auto box_distance_squared = [&](std::size_t a, std::size_t b) {
    const float* u = &level_box_[a * 4];
    const float* v = &level_box_[b * 4];
    const float gx = std::max({0.0f, v[0] - u[2], u[0] - v[2]});
    const float gy = std::max({0.0f, v[1] - u[3], u[1] - v[3]});
    return gx * gx + gy * gy;
  };
  // reach(v) = landing(v) + H(v); H(v) = 0 at a goal, else the least reach over the hops from v.
  std::vector<float>& h = *cost_to_go;
  h.assign(nodes, kInf);
  std::vector<float> reach(nodes, kInf);
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t c = 0; c < cells; ++c) {
    for (int level = 0; level < level_count_[c]; ++level) {
      const std::size_t node = c * kLevels + level;
      const float* box = &level_box_[node * 4];
      for (int g = 0; g < goal_count; ++g) {
        const double gx = std::clamp(goals[g].x(), static_cast<double>(box[0]), static_cast<double>(box[2]));
        const double gy = std::clamp(goals[g].y(), static_cast<double>(box[1]), static_cast<double>(box[3]));
        if (std::hypot(gx - goals[g].x(), gy - goals[g].y()) > tolerance_ + 1e-6) continue;
        h[node] = 0.0f;
        reach[node] = step + level_cost_[node];
      }
      if (!std::isinf(reach[node])) queue.push({reach[node], static_cast<std::uint32_t>(node)});
    }
  }
  const float reach_limit = static_cast<float>(reach_radius + 1e-6);
  std::size_t pops = 0;
  while (!queue.empty()) {
    if ((++pops & 255u) == 0 && stop && stop()) return false;  // a few hundred us between checks
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > reach[node]) continue;
    const std::size_t c = node / kLevels;
    const int cx = static_cast<int>(c % size_x_), cy = static_cast<int>(c / size_x_);
    for (const auto& [dx, dy] : hops) {
      const int jx = cx + dx, jy = cy + dy;
      if (jx < 0 || jy < 0 || jx >= size_x_ || jy >= size_y_) continue;
      const std::size_t c2 = static_cast<std::size_t>(jy) * size_x_ + jx;
      for (int level = 0; level < level_count_[c2]; ++level) {
        const std::size_t other = c2 * kLevels + level;
        if (d >= h[other] || box_distance_squared(node, other) > reach_limit * reach_limit) continue;
        h[other] = d;
        const float through = step + level_cost_[other] + d;
        if (through < reach[other]) {
          reach[other] = through;
          queue.push({through, static_cast<std::uint32_t>(other)});
        }
      }
    }
  }
  return true;
}

double DijkstraHeuristic::lookup(const std::vector<float>& grid, double x, double y) const {
  const int ix = static_cast<int>(std::floor((x - origin_.x()) / fine_resolution_));
  const int iy = static_cast<int>(std::floor((y - origin_.y()) / fine_resolution_));
  if (ix < 0 || iy < 0 || ix >= fine_x_ || iy >= fine_y_) return std::numeric_limits<double>::infinity();
  const std::uint8_t level = fine_level_[static_cast<std::size_t>(iy) * fine_x_ + ix];
  if (level == 255) return std::numeric_limits<double>::infinity();
  const std::size_t c = static_cast<std::size_t>(iy / m_) * size_x_ + ix / m_;
  return grid[c * kLevels + level];
}

double DijkstraHeuristic::safetyCostToGo(double x, double y) const { return lookup(safety_to_go_, x, y); }

double DijkstraHeuristic::combinedCostToGo(double x, double y) const { return lookup(combined_to_go_, x, y); }

double DijkstraHeuristic::chainCostToGo(Leg leg, double x, double y) const {
  return lookup(chain_to_go_[static_cast<std::size_t>(leg)], x, y);
}

double DijkstraHeuristic::stepsToGo(Leg leg, const FootPose2D& foot, const FootPose2D& other) const {
  const auto hops = [&](const FootPose2D& from, Leg chain, double reach) {
    const Eigen::Vector2d& g = goal_[static_cast<std::size_t>(chain)];
    const double d = std::hypot(from.x - g.x(), from.y - g.y()) - tolerance_;
    return d <= 0.0 ? 0.0 : std::ceil(d / reach - 1e-9);
  };
  // Landings of each foot's chain; the next step moves the other leg, so its chain has as many
  // landings as this leg's chain, or one more.
  const double a = hops(foot, leg, two_step_reach_);
  const double b = hops(other, otherLeg(leg), two_step_reach_);
  double n = std::max({a + b, 2.0 * a, 2.0 * b - 1.0});
  // Every landing is within R1 of the one before.
  const double single = std::min(hops(foot, Leg::kLeft, one_step_reach_), hops(foot, Leg::kRight, one_step_reach_));
  return std::max(n, single);
}

double paperHeuristic(const FootstepGraph& graph, const FootPose2D& foot, const FootPose2D& goal_foot,
                      bool with_safety_sum) {
  const double l_max = graph.model().limits.max_forward;
  const double dx = goal_foot.x - foot.x;
  const double dy = goal_foot.y - foot.y;
  const double distance = std::hypot(dx, dy);
  // Eq. 10, first term: remaining steps on the straight line.
  double h = distance / l_max;
  if (!with_safety_sum || distance <= 0.0) return h;
  // Eq. 10, second term: w_s * sum of the safety costs at each remaining step on that line.
  const terrain::TerrainMap& map = *graph.map();
  const double c_max = graph.parameters().max_safety_cost;
  double sum = 0.0;
  const int steps = static_cast<int>(std::floor(distance / l_max));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * l_max / distance;
    int ix, iy;
    double s = c_max;
    if (map.cellAt(foot.x + t * dx, foot.y + t * dy, &ix, &iy)) {
      const float c = graph.evaluator().cellCost(map.index(ix, iy));
      if (!std::isnan(c) && c <= c_max) s = c;
    }
    sum += s;
  }
  return h + graph.parameters().safety_weight * sum;
}

}  // namespace safe_locomotion::planner
