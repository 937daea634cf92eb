// Helpers shared by the planner tests: requests from scenarios and an independent plan checker.
#pragma once

#include "planner_scenes.hpp"

#include "safe_locomotion/planner/footstep_planner.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace planner_test {

using namespace safe_locomotion;
using namespace safe_locomotion::planner;

inline FootstepModel chidori() { return loadFootstepModel("config/chidori_footsteps.yaml"); }

using planner_scenes::requestFor;

inline int countMaterial(const std::vector<PlannedFootstep>& steps, const std::string& material) {
  int n = 0;
  for (const auto& s : steps) n += s.material == material;
  return n;
}

inline std::string describe(const PlanResult& r) {
  std::ostringstream text;
  text << statusName(r.status) << " '" << r.message << "':";
  for (const auto& s : r.full_plan) {
    text << " [" << legName(s.leg) << " " << s.pose.x << "," << s.pose.y << "," << s.pose.yaw << " " << s.material
         << (s.known ? "" : "?") << "]";
  }
  return text.str();
}

/// Checks every step of `result.full_plan` again, independently of the search: legs alternate,
/// each step is within the step limits from the foot before it (the start foot first), the step
/// height is allowed, and a fresh sole query finds it supported, under c_max, with the reported
/// cost and knowledge.
inline void expectValidPlan(const PlanResult& result, const PlanRequest& request, const FootstepModel& model,
                            const PlannerParameters& parameters, const terrain::TerrainMap& map,
                            const terrain::SafetyCostTable& costs, const std::string& name) {
  const terrain::SoleFootprintTable footprints(model.sole, map.resolution(), parameters.heading_count);
  terrain::SoleEvaluator evaluator(footprints, parameters.support);
  evaluator.setMap(&map);
  evaluator.setCosts(costs);
  const auto query = [&](const FootPose2D& p, terrain::SoleGeometry* g, terrain::SoleSafety* s) {
    int ix, iy;
    ASSERT_TRUE(map.cellAt(p.x, p.y, &ix, &iy)) << name;
    const int h = static_cast<int>(std::lround(p.yaw / (2 * M_PI / parameters.heading_count)));
    *g = evaluator.geometry(ix, iy, (h % parameters.heading_count + parameters.heading_count) % parameters.heading_count);
    *s = evaluator.safety();
  };
  terrain::SoleGeometry g;
  terrain::SoleSafety s;
  FootPose2D previous[2] = {request.start_left, request.start_right};
  query(request.start_left, &g, &s);
  float z_previous[2] = {g.height, 0.0f};
  query(request.start_right, &g, &s);
  z_previous[1] = g.height;
  Leg last = otherLeg(result.full_plan.empty() ? Leg::kLeft : result.full_plan.front().leg);
  for (std::size_t i = 0; i < result.full_plan.size(); ++i) {
    const PlannedFootstep& step = result.full_plan[i];
    const std::string where = name + " step " + std::to_string(i);
    EXPECT_NE(step.leg, last) << where << ": legs must alternate";
    const auto stance = static_cast<std::size_t>(otherLeg(step.leg));
    std::string why;
    EXPECT_TRUE(withinStepLimits(model, previous[stance], step.pose, step.leg, &why)) << where << ": " << why;
    query(step.pose, &g, &s);
    EXPECT_NEAR(g.height, step.z, 1e-5) << where;
    const double dz = g.height - z_previous[stance];
    EXPECT_LE(dz, model.limits.max_step_up + 1e-6) << where;
    EXPECT_GE(dz, -model.limits.max_step_down - 1e-6) << where;
    EXPECT_GE(g.supported_fraction, parameters.min_supported_fraction) << where;
    EXPECT_LE(g.tilt, parameters.max_tilt) << where;
    EXPECT_LE(s.safety_cost, parameters.max_safety_cost) << where;
    EXPECT_FLOAT_EQ(s.safety_cost, static_cast<float>(step.safety_cost)) << where;
    EXPECT_EQ(s.known, step.known) << where;
    previous[static_cast<std::size_t>(step.leg)] = step.pose;
    z_previous[static_cast<std::size_t>(step.leg)] = g.height;
    last = step.leg;
  }
  if (result.status == PlanStatus::kOk) {
    // Both feet end within tolerance of the goal stance.
    for (Leg leg : {Leg::kLeft, Leg::kRight}) {
      const FootPose2D goal = stanceFoot(request.goal, leg, model.nominal_separation);
      const FootPose2D& end = previous[static_cast<std::size_t>(leg)];
      EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), parameters.goal_position_tolerance + 1e-9) << name;
      EXPECT_LE(std::abs(wrapAngle(end.yaw - goal.yaw)), parameters.goal_yaw_tolerance + 1e-9) << name;
    }
  }
}

}  // namespace planner_test
