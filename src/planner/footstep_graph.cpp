#include "safe_locomotion/planner/footstep_graph.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::planner {
namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

const char* verdictName(FootholdVerdict verdict) {
  switch (verdict) {
    case FootholdVerdict::kValid: return "valid";
    case FootholdVerdict::kOffMap: return "off the map";
    case FootholdVerdict::kUnobserved: return "unobserved";
    case FootholdVerdict::kUnsupported: return "not enough support";
    case FootholdVerdict::kTooSteep: return "too steep";
    case FootholdVerdict::kTooRough: return "too rough";
    case FootholdVerdict::kTooDangerous: return "safety cost above c_max";
    case FootholdVerdict::kFreeObject: return "on a free object";
    case FootholdVerdict::kObstructed: return "too close to a higher surface";
  }
  return "?";
}

FootstepGraph::FootstepGraph(const FootstepModel& model, const PlannerParameters& parameters)
    : model_(model), parameters_(parameters) {
  std::string error = validate(model);
  if (error.empty()) error = validate(parameters);
  if (!error.empty()) throw std::invalid_argument(error);
  max_step_up_ = static_cast<float>(model.limits.max_step_up);
  max_step_down_ = static_cast<float>(model.limits.max_step_down);
  static std::atomic<std::uint64_t> ids{1};
  id_ = ids.fetch_add(1);
}

void FootstepGraph::setTerrain(const terrain::TerrainMap* map, const terrain::SafetyCostTable& costs) {
  if (map == nullptr || map->cellCount() == 0) throw std::invalid_argument("the terrain map has no cells");
  const bool same = footprints_ && map->version() == cached_version_ &&
                    std::abs(map->resolution() - resolution_) <= 1e-12 && costs.entries() == cached_costs_;
  time_terrain_ = time_safety_ = 0.0;
  evaluations_ = 0;
  if (same) {
    map_ = map;  // possibly a copy of the same content
    evaluator_->setMap(map);
    corridor_.setMap(map);
    margin_.setMap(map);
    margin_.buildFilter();  // asked at every sole query that is not on the flat index
    return;
  }
  if (!footprints_ || std::abs(map->resolution() - resolution_) > 1e-12) {
    resolution_ = map->resolution();
    footprints_ = std::make_unique<terrain::SoleFootprintTable>(model_.sole, resolution_, parameters_.heading_count);
    evaluator_ = std::make_unique<terrain::SoleEvaluator>(*footprints_, parameters_.support);
    successors_ = std::make_unique<LatticeSuccessors>(model_, resolution_, parameters_.heading_count);
    // The grown sole's corridor: axis points up to half its length minus half its width from the
    // centre (one more cell for their rounding), each widened by half its width.
    if (parameters_.obstacle_margin > 0.0) {
      const double length = model_.sole.length + 2.0 * parameters_.obstacle_margin;
      const double width = model_.sole.width + 2.0 * parameters_.obstacle_margin;
      const int reach = static_cast<int>(std::ceil(0.5 * std::max(0.0, length - width) / resolution_)) + 1 +
                        static_cast<int>(std::ceil(0.5 * width / resolution_));
      margin_cells_ = std::max(0, reach - footprints_->radiusCells());
    } else {
      margin_cells_ = 0;
    }
  }
  map_ = map;
  evaluator_->setMap(map);
  evaluator_->setCosts(costs);
  corridor_.setMap(map);  // its filter only when a search needs the swing corridors (swingClear)
  margin_.setMap(map);
  margin_.buildFilter();  // asked at every sole query that is not on the flat index
  buildInvariance();
  cache_index_.reset(map->cellCount() * static_cast<std::size_t>(parameters_.heading_count));
  cache_.clear();
  cached_version_ = map->version();
  cached_costs_ = costs.entries();
  static std::atomic<std::uint64_t> stamps{1};
  stamp_ = stamps.fetch_add(1);
}

void FootstepGraph::buildInvariance() {
  // The highest window top within margin_cells_ of each cell (along the rows, then the columns;
  // NaN: nothing observed there, which obstructs nothing).
  const int nx = map_->sizeX(), ny = map_->sizeY(), r = margin_cells_;
  const std::size_t cells = map_->cellCount();
  const float none = -std::numeric_limits<float>::infinity();
  std::vector<float> rows(cells, none), top(cells, none);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = none;
      for (int k = std::max(0, x - r); k <= std::min(nx - 1, x + r); ++k) {
        const float t = evaluator_->windowTop(map_->index(k, y));
        if (t > m) m = t;
      }
      rows[map_->index(x, y)] = m;
    }
  }
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = none;
      for (int k = std::max(0, y - r); k <= std::min(ny - 1, y + r); ++k) m = std::max(m, rows[map_->index(x, k)]);
      top[map_->index(x, y)] = m;
    }
  }
  invariant_.assign(cells, 0);
  for (std::size_t i = 0; i < cells; ++i) {
    invariant_[i] = evaluator_->headingInvariant(i) && !(top[i] > map_->height()[i]);
  }
}

Foothold FootstepGraph::evaluate(int ix, int iy, int heading) {
  Foothold f;
  if (!map_->contains(ix, iy)) return f;
  ++evaluations_;
  const Clock::time_point t0 = Clock::now();
  const terrain::SoleGeometry g = evaluator_->geometry(ix, iy, heading);
  const Clock::time_point t1 = Clock::now();
  time_terrain_ += seconds(t1 - t0);
  if (!g.observed) {
    f.verdict = FootholdVerdict::kUnobserved;
    return f;
  }
  const terrain::SoleSafety s = evaluator_->safety();
  time_safety_ += seconds(Clock::now() - t1);
  f.z = g.height;
  f.normal_x = g.normal_x;
  f.normal_y = g.normal_y;
  f.supported_fraction = g.supported_fraction;
  f.safety_cost = s.safety_cost;
  f.label = s.label;
  f.known = s.known;
  if (g.supported_fraction < parameters_.min_supported_fraction) f.verdict = FootholdVerdict::kUnsupported;
  else if (g.tilt > parameters_.max_tilt) f.verdict = FootholdVerdict::kTooSteep;
  else if (g.roughness > parameters_.max_roughness) f.verdict = FootholdVerdict::kTooRough;
  else if (g.on_free_object && parameters_.avoid_free_objects) f.verdict = FootholdVerdict::kFreeObject;
  else if (s.safety_cost > parameters_.max_safety_cost) f.verdict = FootholdVerdict::kTooDangerous;
  else if (obstructed(ix, iy, heading, g)) f.verdict = FootholdVerdict::kObstructed;
  else f.verdict = FootholdVerdict::kValid;
  return f;
}

bool FootstepGraph::obstructed(int ix, int iy, int heading, const terrain::SoleGeometry& g) const {
  if (parameters_.obstacle_margin <= 0.0) return false;
  const Eigen::Vector2d c = map_->cellCenter(ix, iy);
  const double yaw = 2.0 * M_PI * heading / parameters_.heading_count;
  const double top = margin_.highest(c.x(), c.y(), yaw, c.x(), c.y(), yaw);
  // The grown sole on the foothold's own plane rises by the tilt over its half diagonal.
  const double reach = 0.5 * std::hypot(model_.sole.length, model_.sole.width) + parameters_.obstacle_margin;
  return top > g.height + parameters_.support.support_tolerance + std::tan(g.tilt) * reach;
}

Foothold FootstepGraph::footholdAt(const FootPose2D& pose) {
  LatticeState state;
  if (!snap(pose, Leg::kLeft, &state)) return Foothold{};
  return foothold(state.ix, state.iy, state.heading);
}

FootPose2D FootstepGraph::pose(const LatticeState& state) const {
  const Eigen::Vector2d c = map_->cellCenter(state.ix, state.iy);
  return {c.x(), c.y(), wrapAngle(2.0 * M_PI * state.heading / parameters_.heading_count)};
}

bool FootstepGraph::snap(const FootPose2D& pose, Leg leg, LatticeState* state) const {
  int ix, iy;
  if (!map_->cellAt(pose.x, pose.y, &ix, &iy) || !std::isfinite(pose.yaw)) return false;
  const int h = parameters_.heading_count;
  long k = std::lround(pose.yaw / (2.0 * M_PI / h));
  state->ix = ix;
  state->iy = iy;
  state->heading = static_cast<int>(((k % h) + h) % h);
  state->leg = leg;
  return true;
}

double FootstepGraph::swingApex(const FootPose2D& from, float z_from, const FootPose2D& to, float z_to) const {
  const double top = corridor_.highest(from.x, from.y, from.yaw, to.x, to.y, to.yaw);
  const double need = top - std::max(z_from, z_to) + model_.swing.clearance;
  return std::max(model_.swing.min_apex, need);
}

GoalStance FootstepGraph::goalStance(const StancePose& goal) const {
  GoalStance stance;
  for (Leg leg : {Leg::kLeft, Leg::kRight}) {
    const auto i = static_cast<std::size_t>(leg);
    stance.foot[i] = stanceFoot(goal, leg, model_.nominal_separation);
    stance.on_map[i] = snap(stance.foot[i], leg, &stance.snapped[i]);
  }
  return stance;
}

bool FootstepGraph::nearGoal(const GoalStance& goal, const FootPose2D& pose, Leg leg) const {
  const FootPose2D& g = goal.foot[static_cast<std::size_t>(leg)];
  return std::hypot(pose.x - g.x, pose.y - g.y) <= parameters_.goal_position_tolerance &&
         std::abs(wrapAngle(pose.yaw - g.yaw)) <= parameters_.goal_yaw_tolerance;
}

bool FootstepGraph::closingStep(const GoalStance& goal, const FootPose2D& from, Leg from_leg, float z_from,
                                LatticeState* state, double* cost) {
  const Leg swing = otherLeg(from_leg);
  const auto i = static_cast<std::size_t>(swing);
  if (!goal.on_map[i] || !nearGoal(goal, from, from_leg)) return false;
  const LatticeState& target = goal.snapped[i];
  if (!withinStepLimits(model_, from, pose(target), swing)) return false;
  const Foothold& f = foothold(target.ix, target.iy, target.heading);
  const StepOffset offset = relativeStep(from, pose(target), swing);
  if (!f.valid() || !stepHeightAllowed(z_from, f.z, offset.dx)) return false;
  *state = target;
  *cost = stepCost(parameters_.safety_weight, f.safety_cost);
  return true;
}

}  // namespace safe_locomotion::planner
