// The planner's search graph, shared by the A* search and by tests' exhaustive Dijkstra: lattice
// states, foothold evaluation (cached per (cell, heading)), successors with their Eq. 9 costs, the
// first steps from the real (off-lattice) start feet, and the closing step onto the goal stance.
// ROS-free.
//
// State: the foot placed last (cell, heading, leg); its successors place the other foot relative
// to it. Goal: a state whose foot is within the position and yaw tolerance of its leg's goal foot
// closes the plan with one more step that puts the other foot exactly on its (lattice-snapped)
// goal foot, if that step is allowed. So a plan ends with both feet within tolerance of the goal
// stance, and the goal test depends on the state only (no dependence on how it was reached).
#pragma once

#include "safe_locomotion/planner/cost_array.hpp"
#include "safe_locomotion/planner/cost_function.hpp"
#include "safe_locomotion/planner/footstep_model.hpp"
#include "safe_locomotion/planner/index_hash_map.hpp"
#include "safe_locomotion/planner/lattice_successors.hpp"
#include "safe_locomotion/planner/planner_parameters.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"
#include "safe_locomotion/terrain/sole_evaluator.hpp"
#include "safe_locomotion/terrain/swing_corridor.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::planner {

/// Why a foothold can or cannot be used.
enum class FootholdVerdict : std::uint8_t {
  kValid,
  kOffMap,
  kUnobserved,
  kUnsupported,   ///< supported fraction below min_supported_fraction
  kTooSteep,      ///< tilt above max_tilt
  kTooRough,      ///< roughness above max_roughness
  kTooDangerous,  ///< safety cost above max_safety_cost (c_max)
  kFreeObject,    ///< on a free object while avoid_free_objects
  kObstructed,    ///< something higher than the foothold within obstacle_margin of the sole
};
const char* verdictName(FootholdVerdict verdict);

/// A sole evaluated at a lattice pose.
struct Foothold {
  float z{0.0f};                 ///< sole plane height [m]
  float normal_x{0.0f};          ///< unit plane normal, x [-]
  float normal_y{0.0f};          ///< unit plane normal, y [-]
  float safety_cost{0.0f};       ///< c_s [-]
  float supported_fraction{0.0f};
  terrain::LabelId label{terrain::kNoLabel};
  bool known{false};
  FootholdVerdict verdict{FootholdVerdict::kOffMap};
  bool valid() const { return verdict == FootholdVerdict::kValid; }
};

/// A lattice state: the foot placed last.
struct LatticeState {
  std::int32_t ix{0};
  std::int32_t iy{0};
  std::int32_t heading{0};
  Leg leg{Leg::kLeft};
  std::uint64_t key() const {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 33) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(iy) & 0xFFFFFFu) << 9) |
           (static_cast<std::uint64_t>(heading & 0xFF) << 1) | static_cast<std::uint64_t>(leg);
  }
};

/// The goal stance: the two goal feet, continuous and snapped to the lattice.
struct GoalStance {
  FootPose2D foot[2];       ///< requested goal feet, by Leg
  LatticeState snapped[2];  ///< nearest lattice poses (the closing step lands exactly there)
  bool on_map[2]{false, false};
};

class FootstepGraph {
 public:
  /// Throws std::invalid_argument when the model or the parameters are invalid.
  FootstepGraph(const FootstepModel& model, const PlannerParameters& parameters);

  /// Prepares for one request: the map (kept by pointer) and the cost table. The foothold cache is
  /// kept when the map (same object, same version) and the cost table are those of the last call,
  /// and emptied otherwise. Rebuilds the footprint and successor tables when the map's resolution
  /// changed. Throws std::invalid_argument for a map with no cells.
  void setTerrain(const terrain::TerrainMap* map, const terrain::SafetyCostTable& costs);

  /// The foothold at a lattice pose (cached until the terrain or the cost table changes).
  const Foothold& foothold(int ix, int iy, int heading) {
    heading = distinctHeading(heading);
    const std::size_t key = map_->index(ix, iy) * static_cast<std::size_t>(parameters_.heading_count) +
                            static_cast<std::size_t>(heading);
    std::uint32_t& slot = cache_index_[key];  // its place in cache_ + 1; 0: not evaluated yet
    if (slot == 0) {
      cache_.push_back(evaluate(ix, iy, heading));
      slot = static_cast<std::uint32_t>(cache_.size());
    }
    return cache_[slot - 1];
  }
  /// The foothold at a lattice pose: the cached one when evaluated before, else evaluated without
  /// filling the cache (for scans over many poses that the search would mostly never use).
  Foothold probe(int ix, int iy, int heading) {
    heading = distinctHeading(heading);
    const std::size_t key = map_->index(ix, iy) * static_cast<std::size_t>(parameters_.heading_count) +
                            static_cast<std::size_t>(heading);
    const std::uint32_t slot = cache_index_[key];
    return slot == 0 ? evaluate(ix, iy, heading) : cache_[slot - 1];
  }
  /// Headings whose soles differ: a sole centred on its cell covers the same cells at h and h + pi
  /// (the rectangle is point-symmetric about its centre), so with an even heading count one query
  /// serves both (half the sole queries).
  int distinctHeadings() const {
    return parameters_.heading_count % 2 == 0 ? parameters_.heading_count / 2 : parameters_.heading_count;
  }
  /// The heading whose query stands for `heading` (0 <= heading < heading_count).
  int distinctHeading(int heading) const {
    const int distinct = distinctHeadings();
    return heading >= distinct ? heading - distinct : heading;
  }
  /// True when a sole centred on cell (ix, iy) is the same foothold at every heading: the evaluator's
  /// window is flat there, and no window within the obstacle margin's reach holds anything higher
  /// (the grown sole sees farther than the sole: a flat window alone may be obstructed at some
  /// headings; unobserved and off-map cells obstruct nothing).
  bool headingInvariant(int ix, int iy) const { return invariant_[map_->index(ix, iy)] != 0; }
  /// The foothold under a continuous pose (snapped to the nearest lattice pose); kOffMap outside.
  Foothold footholdAt(const FootPose2D& pose);

  /// Lattice pose of a state [m, rad].
  FootPose2D pose(const LatticeState& state) const;
  /// Nearest lattice state of a pose; false when off the map.
  bool snap(const FootPose2D& pose, Leg leg, LatticeState* state) const;
  /// True when stepping from height z_from to z_to [m] respects the step-up/down limits.
  bool stepHeightAllowed(float z_from, float z_to, double forward) const {
    const float dz = z_to - z_from;
    return dz <= max_step_up_ && -dz <= max_step_down_ && robot::strideAllowed(model_.limits, forward, dz);
  }

  /// Calls visit(state, foothold, cost) for every allowed step from lattice state `from` (of height
  /// z_from): the step is within the limits by construction, the foothold is valid, the step height
  /// allowed; cost is Eq. 9's increment.
  template <typename Visit>
  void forEachSuccessor(const LatticeState& from, float z_from, Visit&& visit);

  /// The allowed first steps from a real stance foot (off the lattice), checked against its exact pose.
  template <typename Visit>
  void forEachStartSuccessor(const FootPose2D& stance, Leg stance_leg, float z_from, Visit&& visit);

  /// Swing apex [m] a step needs, above the higher of its footholds: the swing sole goes from
  /// `from` (height z_from) to `to` (z_to) over the terrain of the corridor between, plus the
  /// model's clearance, at least min_apex. Above swing.max_apex the step cannot be walked.
  double swingApex(const FootPose2D& from, float z_from, const FootPose2D& to, float z_to) const;
  /// True when a step's swing clears the terrain within swing.max_apex; no corridor query when
  /// the map's highest cell, or the highest of the blocks around the step, leaves room (most steps
  /// on most maps).
  bool swingClear(const FootPose2D& from, float z_from, const FootPose2D& to, float z_to) const {
    const double base = std::max(z_from, z_to);
    const double room = model_.swing.max_apex - model_.swing.clearance + base;  // highest terrain allowed
    if (corridor_.mapTop() <= room || corridor_.roughTop(from.x, from.y, to.x, to.y) <= room) return true;
    return swingApex(from, z_from, to, z_to) <= model_.swing.max_apex + 1e-9;
  }

  /// Goal stance for a goal mid-point pose.
  GoalStance goalStance(const StancePose& goal) const;
  /// True when a foot of `leg` at `pose` is within tolerance of its goal foot.
  bool nearGoal(const GoalStance& goal, const FootPose2D& pose, Leg leg) const;
  /// The closing step from a foot near its goal: the other foot onto its snapped goal foot. False
  /// when not allowed (limits, foothold, step height); else fills the goal state and the step cost.
  bool closingStep(const GoalStance& goal, const FootPose2D& from, Leg from_leg, float z_from, LatticeState* state,
                   double* cost);

  const terrain::SoleEvaluator& evaluator() const { return *evaluator_; }
  const LatticeSuccessors& successors() const { return *successors_; }
  const FootstepModel& model() const { return model_; }
  const PlannerParameters& parameters() const { return parameters_; }
  const terrain::TerrainMap* map() const { return map_; }
  /// The cost table of the last setTerrain (label -> cost).
  const std::map<std::string, double>& costEntries() const { return cached_costs_; }
  /// Radius of the circle around the sole rectangle [m].
  double soleCircumradius() const { return 0.5 * std::hypot(model_.sole.length, model_.sole.width); }

  /// Changes whenever the foothold cache is emptied (new map, map version or cost table); unique
  /// across all graphs of the process (a new graph never repeats an old graph's stamp).
  std::uint64_t terrainStamp() const { return stamp_; }
  /// Unique per graph of the process (another graph at the same address has another id).
  std::uint64_t id() const { return id_; }

  /// Time spent in sole geometry [s], safety lookups [s], and the number of uncached evaluations
  /// since setTerrain.
  double terrainTime() const { return time_terrain_; }
  double safetyTime() const { return time_safety_; }
  std::uint32_t evaluations() const { return evaluations_; }

 private:
  Foothold evaluate(int ix, int iy, int heading);

  FootstepModel model_;
  PlannerParameters parameters_;
  float max_step_up_;
  float max_step_down_;
  const terrain::TerrainMap* map_{nullptr};
  double resolution_{0.0};
  std::unique_ptr<terrain::SoleFootprintTable> footprints_;
  std::unique_ptr<terrain::SoleEvaluator> evaluator_;
  std::unique_ptr<LatticeSuccessors> successors_;
  terrain::SwingCorridor corridor_{model_.sole};
  /// The sole grown by obstacle_margin on every side: what must not be higher than a foothold.
  terrain::SwingCorridor margin_{terrain::SoleShape{model_.sole.length + 2.0 * parameters_.obstacle_margin,
                                                    model_.sole.width + 2.0 * parameters_.obstacle_margin}};
  /// Cells beyond the evaluator's window that the obstacle margin's grown sole can reach (headingInvariant).
  int margin_cells_{0};
  /// headingInvariant() per map cell, built with the foothold cache (the lattice search asks it in
  /// its inner loop).
  std::vector<std::uint8_t> invariant_;
  void buildInvariance();
  std::uint64_t cached_version_{0};
  std::map<std::string, double> cached_costs_;
  std::uint64_t stamp_{0};
  std::uint64_t id_{0};
  /// Dense index (cell x heading) into cache_, + 1 (0 where not evaluated). 4 bytes per lattice
  /// pose (23 MB for an 8 m x 8 m map at 0.02 m and 36 headings; zeroed pages, so a new map version
  /// maps only the pages its queries write), one memory access per query.
  ZeroedWords cache_index_;
  /// True when the sole grown by obstacle_margin at (ix, iy, heading) meets terrain above the foothold `g`.
  bool obstructed(int ix, int iy, int heading, const terrain::SoleGeometry& g) const;
  std::vector<Foothold> cache_;
  double time_terrain_{0.0};
  double time_safety_{0.0};
  std::uint32_t evaluations_{0};
};

// ---- templates ----

template <typename Visit>
void FootstepGraph::forEachSuccessor(const LatticeState& from, float z_from, Visit&& visit) {
  const int headings = successors_->headingCount();
  const Leg swing = otherLeg(from.leg);
  for (const LatticeStep& step : successors_->steps(from.heading, swing)) {
    LatticeState next;
    next.ix = from.ix + step.dx;
    next.iy = from.iy + step.dy;
    next.heading = (from.heading + step.dheading + headings) % headings;
    next.leg = swing;
    if (!map_->contains(next.ix, next.iy)) continue;
    const Foothold& f = foothold(next.ix, next.iy, next.heading);
    if (!f.valid() || !stepHeightAllowed(z_from, f.z, step.forward)) continue;
    visit(next, f, stepCost(parameters_.safety_weight, f.safety_cost));
  }
}

template <typename Visit>
void FootstepGraph::forEachStartSuccessor(const FootPose2D& stance, Leg stance_leg, float z_from, Visit&& visit) {
  const Leg swing = otherLeg(stance_leg);
  const double side = swing == Leg::kLeft ? 1.0 : -1.0;
  const double c = std::cos(stance.yaw);
  const double s = std::sin(stance.yaw);
  for (const StepOffset& step : model_.successors) {
    const FootPose2D nominal{stance.x + c * step.dx - s * side * step.lateral,
                             stance.y + s * step.dx + c * side * step.lateral, stance.yaw + side * step.turn};
    LatticeState next;
    if (!snap(nominal, swing, &next)) continue;
    if (!withinStepLimits(model_, stance, pose(next), swing)) continue;
    const Foothold& f = foothold(next.ix, next.iy, next.heading);
    const StepOffset offset = relativeStep(stance, pose(next), swing);
    if (!f.valid() || !stepHeightAllowed(z_from, f.z, offset.dx)) continue;
    visit(next, f, stepCost(parameters_.safety_weight, f.safety_cost));
  }
}

}  // namespace safe_locomotion::planner
