// Scenes for the planner's tests and benchmark, built in code (no file needed).
#pragma once

#include "safe_locomotion/planner/footstep_model.hpp"
#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/terrain/safety_cost_table.hpp"

#include <cmath>
#include <string>

namespace planner_scenes {

using safe_locomotion::scenario::Object;
using safe_locomotion::scenario::Scenario;
using safe_locomotion::scenario::Shape;

/// A fixed box of `size` [m] standing on the floor (z = 0) at (x, y), turned by `yaw` [rad].
inline Object box(const std::string& name, const std::string& material, double x, double y, double sx, double sy,
                  double sz, double yaw = 0.0) {
  Object o;
  o.name = name;
  o.shape = Shape::kBox;
  o.size = Eigen::Vector3d(sx, sy, sz);
  o.pose = Eigen::Isometry3d::Identity();
  o.pose.translate(Eigen::Vector3d(x, y, 0.5 * sz));
  o.pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  o.material = material;
  return o;
}

/// A floor of `sx` x `sy` [m] centred on (cx, cy) at z = 0.
inline Scenario floorOnly(double sx, double sy, double cx, double cy) {
  Scenario s;
  s.name = "floor";
  s.floor.material = "floor";
  s.floor.size = Eigen::Vector2d(sx, sy);
  s.floor.center = Eigen::Vector2d(cx, cy);
  s.materials["floor"].name = "floor";
  return s;
}

/// The paper's Fig. 6: start and goal 2.5 m apart, between them a band of unsteppable "pit"
/// holding a small gray (metal_frame, low cost) foothold off the straight line and a larger
/// yellow (sponge, high cost) foothold on it.
inline Scenario fig6() {
  Scenario s = floorOnly(4.0, 3.0, 1.25, 0.0);
  s.name = "fig6";
  for (const char* m : {"pit", "metal_frame", "sponge"}) s.materials[m].name = m;
  s.objects.push_back(box("pit", "pit", 1.25, 0.0, 0.30, 3.0, 0.002));
  s.objects.push_back(box("gray", "metal_frame", 1.25, 0.75, 0.26, 0.20, 0.05));
  s.objects.push_back(box("yellow", "sponge", 1.25, -0.05, 0.40, 0.80, 0.05));
  s.robot_start = {0.0, 0.0, 0.0};
  s.goal = safe_locomotion::scenario::Pose2D{2.5, 0.0, 0.0};
  return s;
}

/// Safety costs of Fig. 6 (Table IV's sponge and metal frame; the pit above any c_max).
inline safe_locomotion::terrain::SafetyCostTable fig6Costs() {
  safe_locomotion::terrain::SafetyCostTable t;
  t.set("floor", 0.0);
  t.set("metal_frame", 2.35);
  t.set("sponge", 8.59);
  t.set("pit", 100.0);
  return t;
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg {
  std::uint64_t state;
  double next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  }
};

/// An 8 m x 8 m floor with `count` flat footholds of mixed materials (seeded) and a band of pit
/// across the middle that only the footholds bridge.
inline Scenario largeMap(int count, std::uint64_t seed) {
  Scenario s = floorOnly(8.0, 8.0, 4.0, 0.0);
  s.name = "large";
  const char* materials[] = {"metal_frame", "board", "sponge", "debris"};
  for (const char* m : materials) s.materials[m].name = m;
  s.materials["pit"].name = "pit";
  s.objects.push_back(box("pit", "pit", 4.0, 0.0, 0.30, 8.0, 0.002));
  Lcg random{seed};
  for (int i = 0; i < count; ++i) {
    double x = 4.0;
    double y = -3.3 + 6.6 * (i / 11.0);
    while (i >= 12) {  // keep clear of the start and goal stances
      x = 0.6 + 6.8 * random.next();
      y = -3.6 + 7.2 * random.next();
      if (std::hypot(x - 0.4, y + 3.0) > 0.6 && std::hypot(x - 7.6, y - 3.0) > 0.6) break;
    }
    const double sx = 0.26 + 0.3 * random.next();
    const double sy = 0.18 + 0.3 * random.next();
    const double h = 0.02 + 0.06 * random.next();
    s.objects.push_back(box("f" + std::to_string(i), materials[i % 4], x, y, sx, sy, h, 0.3 * (random.next() - 0.5)));
  }
  s.robot_start = {0.4, -3.0, 0.7};
  s.goal = safe_locomotion::scenario::Pose2D{7.6, 3.0, 0.7};
  return s;
}

inline safe_locomotion::terrain::SafetyCostTable largeMapCosts() {
  safe_locomotion::terrain::SafetyCostTable t;
  t.set("floor", 0.0);
  t.set("metal_frame", 2.35);
  t.set("board", 4.0);
  t.set("sponge", 8.59);
  t.set("debris", 6.0);
  t.set("pit", 100.0);
  return t;
}

/// Start feet at the scenario's start stance and its goal (shared by the tests and planner_bench).
inline safe_locomotion::planner::PlanRequest requestFor(const Scenario& s,
                                                        const safe_locomotion::planner::FootstepModel& model) {
  using namespace safe_locomotion::planner;
  PlanRequest r;
  const StancePose start{s.robot_start.x, s.robot_start.y, s.robot_start.yaw};
  r.start_left = stanceFoot(start, Leg::kLeft, model.nominal_separation);
  r.start_right = stanceFoot(start, Leg::kRight, model.nominal_separation);
  r.goal = StancePose{s.goal->x, s.goal->y, s.goal->yaw};
  return r;
}

}  // namespace planner_scenes
