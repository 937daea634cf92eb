#include "safe_locomotion/planner/heuristics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace safe_locomotion::planner {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

void DijkstraHeuristic::buildLevels(FootstepGraph& graph) {
  levels_graph_ = &graph;
  levels_stamp_ = graph.terrainStamp();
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
  // Levels: the map cells of each coarse cell grouped by their lower bound of the safety cost.
  const float c_max = static_cast<float>(p.max_safety_cost);
  const float w_s = static_cast<float>(p.safety_weight);
  for (int iy = 0; iy < fine_y_; ++iy) {
    for (int ix = 0; ix < fine_x_; ++ix) {
      const std::size_t fine = map.index(ix, iy);
      // The least safety cost of a usable sole centred here, over all headings (one query where the
      // window is heading-invariant); the queries fill the graph's foothold cache for the search.
      // The cheap bound first: above c_max (or too little observed), nothing here is usable; and a
      // heading that reaches it ends the search over headings.
      const float cheap = graph.evaluator().costLowerBound(fine, p.min_supported_fraction);
      if (cheap > c_max) continue;
      float bound = kInf;
      const int headings = graph.evaluator().headingInvariant(fine) ? 1 : p.heading_count;
      for (int h = 0; h < headings && bound > cheap; ++h) {
        const Foothold& f = graph.foothold(ix, iy, h);
        if (f.valid()) bound = std::min(bound, f.safety_cost);
      }
      if (std::isinf(bound)) continue;  // no sole centred here is ever usable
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
}

void DijkstraHeuristic::build(FootstepGraph& graph, const GoalStance& goal) {
  if (levels_graph_ != &graph || levels_stamp_ != graph.terrainStamp()) buildLevels(graph);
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
  solve(one_step_reach_, both, 2, 0.0f, &safety_to_go_);
  solve(one_step_reach_, both, 2, 1.0f, &combined_to_go_);
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const auto i = static_cast<std::size_t>(leg);
    solve(two_step_reach_, &goal_[i], 1, 1.0f, &chain_to_go_[i]);
  }
}

void DijkstraHeuristic::solve(double reach_radius, const Eigen::Vector2d* goals, int goal_count, float step,
                              std::vector<float>* cost_to_go) const {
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
  const auto box_distance = [&](std::size_t a, std::size_t b) {
    const float* u = &level_box_[a * 4];
    const float* v = &level_box_[b * 4];
    const float gx = std::max({0.0f, v[0] - u[2], u[0] - v[2]});
    const float gy = std::max({0.0f, v[1] - u[3], u[1] - v[3]});
    return std::hypot(gx, gy);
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
  while (!queue.empty()) {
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
        if (d >= h[other] || box_distance(node, other) > reach_limit) continue;
        h[other] = d;
        const float through = step + level_cost_[other] + d;
        if (through < reach[other]) {
          reach[other] = through;
          queue.push({through, static_cast<std::uint32_t>(other)});
        }
      }
    }
  }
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
