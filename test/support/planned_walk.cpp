#include "planned_walk.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace safe_locomotion::walking_test {
namespace {

namespace pl = safe_locomotion::planner;

pl::FootPose2D pose2D(const Eigen::Isometry3d& sole) {
  return {sole.translation().x(), sole.translation().y(), yawOf(sole)};
}

Eigen::Isometry3d sole3D(const pl::PlannedFootstep& f) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << f.pose.x, f.pose.y, f.z;
  pose.linear() = f.orientation.normalized().toRotationMatrix();
  return pose;
}

Eigen::Vector3d middle(const std::array<Eigen::Isometry3d, 2>& soles) {
  return 0.5 * (soles[0].translation() + soles[1].translation());
}

}  // namespace

terrain::SafetyCostTable knownCosts(const scenario::Scenario& scene) {
  terrain::SafetyCostTable costs;
  for (const auto& [name, material] : scene.materials) costs.set(name, 0.0);
  costs.set("sponge", 8.59);
  costs.set("metal_frame", 2.35);
  return costs;
}

double PlannedWalk::worst() const { return errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end()); }

PlannedWalk planAndWalk(WalkingRig& rig, pl::FootstepPlanner& planner, const terrain::TerrainMap& map,
                        const terrain::SafetyCostTable& costs, const pl::StancePose& goal, const std::string& what,
                        bool verbose) {
  PlannedWalk walk;
  const std::array<Eigen::Isometry3d, 2> soles = rig.trueSoles();
  pl::PlanRequest request;
  request.start_left = pose2D(soles[0]);
  request.start_right = pose2D(soles[1]);
  request.goal = goal;
  request.time_limit = 60.0;  // the longest a request may ask: a loaded machine must not cut the plan
  const pl::PlanResult plan = planner.plan(map, costs, request);
  walk.planned = plan.reaches_goal && !plan.partial;
  walk.message = plan.message;
  walk.steps = static_cast<int>(plan.full_plan.size());
  if (plan.full_plan.empty()) return walk;
  std::vector<Eigen::Isometry3d> on_map;
  std::vector<control::Footstep> steps;
  const Eigen::Isometry3d odom_from_map = rig.odomFromMap();
  std::array<Eigen::Isometry3d, 2> at = soles;
  for (const pl::PlannedFootstep& f : plan.full_plan) {
    on_map.push_back(sole3D(f));
    steps.push_back({f.leg, odom_from_map * on_map.back(), 0.0, f.swing_height});
    if (verbose) {
      const robot::StepOffset3D o = robot::stepOffset(f.leg, at[index(otherLeg(f.leg))], on_map.back());
      const double travel = (on_map.back().translation() - at[index(f.leg)].translation()).norm();
      std::cout << what << " step " << on_map.size() - 1 << " " << toString(f.leg) << ": dx " << o.dx << " lateral "
                << o.lateral << " turn " << o.turn * 180 / M_PI << " dz " << o.dz << " travel " << travel << "\n";
    }
    at[index(f.leg)] = on_map.back();
  }
  walk.distance = (middle(at) - middle(soles)).head<2>().norm();
  const std::function<void(const control::ControllerOutput&)> callers = rig.on_tick;  // kept, called too
  rig.on_tick = [&](const control::ControllerOutput& o) {
    walk.ik_failure_ticks += o.ik_ok ? 0 : 1;
    if (callers) callers(o);
  };
  const double start = rig.sim().time();
  walk.walked = rig.walk(steps, 30.0 + 2.0 * static_cast<double>(steps.size()));
  rig.on_tick = callers;
  walk.walk_time = rig.sim().time() - start;
  walk.fell = rig.sim().fallen();
  if (!walk.walked) walk.message = rig.lastOutcome().status.message;
  for (const Landing& l : rig.landings()) {
    walk.errors.push_back((l.truth.translation() - on_map[static_cast<std::size_t>(l.index)].translation()).norm());
    if (verbose)
      std::cout << what << " landed " << l.index << ": " << walk.errors.back() * 1000 << " mm, z "
                << l.truth.translation().z() << "\n";
  }
  if (verbose) std::cout << what << ": " << walk.ik_failure_ticks << " ticks without an IK solution\n";
  return walk;
}

}  // namespace safe_locomotion::walking_test
