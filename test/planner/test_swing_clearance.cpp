// Swing clearance: a step is planned only if its swing can clear the terrain between its two
// footholds within the controller's highest apex, and each footstep carries the apex it needs.
#include "planner_test_support.hpp"

#include "safe_locomotion/terrain/swing_corridor.hpp"

#include <gtest/gtest.h>

using namespace planner_test;

namespace {

/// A 2.8 m x 2 m floor with a thin wall across the way at x = 1 (0.04 m deep, too thin to stand on):
/// `height` tall, across y in [-1.5, wall_end] (a gap beyond it when wall_end < 1.5).
struct WallWorld {
  WallWorld(double height, double wall_end) {
    scene = planner_scenes::floorOnly(2.8, 2.0, 1.0, 0.0);
    scene.materials["wall"].name = "wall";
    const double length = wall_end + 1.0;
    scene.objects.push_back(planner_scenes::box("wall", "wall", 1.0, -1.0 + 0.5 * length, 0.04, length, height));
    scene.robot_start = {0.0, 0.0, 0.0};
    scene.goal = scenario::Pose2D{2.0, 0.0, 0.0};
    map = terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2});
    costs.set("floor", 0.0);
    costs.set("wall", 0.0);
    request = requestFor(scene, model);
  }
  scenario::Scenario scene;
  terrain::TerrainMap map;
  terrain::SafetyCostTable costs;
  FootstepModel model = chidori();
  PlanRequest request;
};

PlannerParameters patient() {
  PlannerParameters p;
  p.time_limit = 60.0;
  p.max_expansions = 2000000;
  return p;
}

/// Every step's apex covers the terrain along its corridor (checked with a corridor of its own),
/// within the model's limits; returns the largest apex.
double checkApexes(const PlanResult& r, const WallWorld& w) {
  terrain::SwingCorridor corridor(w.model.sole);
  corridor.setMap(&w.map);
  FootPose2D foot[2] = {w.request.start_left, w.request.start_right};
  double z[2] = {0.0, 0.0};
  double largest = 0.0;
  for (const PlannedFootstep& s : r.full_plan) {
    const auto i = static_cast<std::size_t>(s.leg);
    const double top = corridor.highest(foot[i].x, foot[i].y, foot[i].yaw, s.pose.x, s.pose.y, s.pose.yaw);
    const double base = std::max(z[i], s.z);
    EXPECT_GE(s.swing_height, top - base + w.model.swing.clearance - 1e-6) << "step to " << s.pose.x << ", " << s.pose.y;
    EXPECT_GE(s.swing_height, w.model.swing.min_apex - 1e-9);
    EXPECT_LE(s.swing_height, w.model.swing.max_apex + 1e-9);
    largest = std::max(largest, s.swing_height);
    foot[i] = s.pose;
    z[i] = s.z;
  }
  return largest;
}

/// The largest |y| of the plan's footholds [m].
double widestY(const PlanResult& r) {
  double y = 0.0;
  for (const PlannedFootstep& s : r.full_plan) y = std::max(y, std::abs(s.pose.y));
  return y;
}

}  // namespace

TEST(SwingClearance, ModelFileHasTheSwingLimits) {
  const FootstepModel m = chidori();
  EXPECT_DOUBLE_EQ(m.swing.max_apex, 0.15);
  EXPECT_DOUBLE_EQ(m.swing.min_apex, 0.05);
  EXPECT_DOUBLE_EQ(m.swing.clearance, 0.03);
  EXPECT_THROW(parseFootstepModel("sole: {length: 0.22, width: 0.13}\nnominal_separation: 0.2\n"
                                  "limits: {max_forward: 0.3, max_backward: 0.15, min_lateral: 0.16, max_lateral: 0.32,"
                                  " max_turn_out_deg: 20, max_turn_in_deg: 20, max_step_up: 0.1, max_step_down: 0.1}\n"
                                  "swing: {max_apex: 0.04, min_apex: 0.05}\n"
                                  "successors: {dx: [0.1], lateral: [0.2], turn_deg: [0]}\n"),
               std::runtime_error);
}

TEST(SwingClearance, CorridorSeesTheWallBetweenTwoFootholds) {
  const WallWorld w(0.10, 1.0);
  terrain::SwingCorridor corridor(w.model.sole);
  corridor.setMap(&w.map);
  EXPECT_NEAR(corridor.mapTop(), 0.10, 1e-6);
  // Over the wall, and beside it on the floor.
  EXPECT_NEAR(corridor.highest(0.85, 0.1, 0.0, 1.15, 0.1, 0.0), 0.10, 1e-6);
  EXPECT_NEAR(corridor.highest(0.40, 0.1, 0.0, 0.70, 0.1, 0.0), 0.0, 1e-6);
}

TEST(SwingClearance, CorridorReadsTheSameSquaresWithAndWithoutItsFilter) {
  // Before its max filter is built (a plan's few swing apexes) a corridor reads the squares off the
  // map; after it, off the filter: the same cells, so exactly the same heights, at the map's
  // borders too, for the sole and for the grown sole of the obstacle margin.
  const WallWorld w(0.10, 0.5);
  for (const terrain::SoleShape& sole : {w.model.sole, terrain::SoleShape{w.model.sole.length + 0.04, w.model.sole.width + 0.04}}) {
    terrain::SwingCorridor lazy(sole), built(sole);
    lazy.setMap(&w.map);
    built.setMap(&w.map);
    built.buildFilter();
    for (double x0 = -0.5; x0 <= 2.5; x0 += 0.13) {
      for (double y0 = -1.1; y0 <= 1.1; y0 += 0.17) {
        const double x1 = x0 + 0.27, y1 = y0 - 0.11, yaw0 = 0.3 * x0, yaw1 = yaw0 + 0.35;
        EXPECT_EQ(lazy.highest(x0, y0, yaw0, x1, y1, yaw1), built.highest(x0, y0, yaw0, x1, y1, yaw1))
            << x0 << ", " << y0;
        EXPECT_EQ(lazy.highest(x0, y0, yaw0, x0, y0, yaw0), built.highest(x0, y0, yaw0, x0, y0, yaw0));
      }
    }
    EXPECT_EQ(lazy.roughTop(0.8, 0.0, 1.2, 0.1), built.roughTop(0.8, 0.0, 1.2, 0.1));
  }
}

TEST(SwingClearance, ALowWallIsSteppedOverWithARaisedSwing) {
  const WallWorld w(0.10, 1.0);  // across the whole floor: 0.10 + 0.03 <= 0.15, the swing can clear it
  FootstepPlanner planner(w.model, patient());
  const PlanResult r = planner.plan(w.map, w.costs, w.request);
  ASSERT_EQ(r.status, PlanStatus::kOk) << describe(r);
  expectValidPlan(r, w.request, w.model, patient(), w.map, w.costs, "low wall");
  // The steps over the wall ask for 0.13 m; the others for the default.
  EXPECT_NEAR(checkApexes(r, w), 0.13, 0.005);
  int raised = 0;
  for (const PlannedFootstep& s : r.full_plan) raised += s.swing_height > w.model.swing.min_apex + 1e-9;
  EXPECT_GE(raised, 2);  // both feet cross it
  EXPECT_LT(raised, static_cast<int>(r.full_plan.size()));
}

TEST(SwingClearance, ATallWallIsWalkedAroundOrRefused) {
  // 0.20 m: no apex within 0.15 m clears it. With a gap at y > 0.3 the plan goes round it.
  const WallWorld gap(0.20, 0.3);
  FootstepPlanner planner(gap.model, patient());
  const PlanResult around = planner.plan(gap.map, gap.costs, gap.request);
  ASSERT_EQ(around.status, PlanStatus::kOk) << describe(around);
  expectValidPlan(around, gap.request, gap.model, patient(), gap.map, gap.costs, "tall wall, gap");
  checkApexes(around, gap);
  EXPECT_GT(widestY(around), 0.3);  // through the gap
  // A controller that could swing 0.3 m high would step straight over it.
  FootstepModel high = gap.model;
  high.swing.max_apex = 0.3;
  FootstepPlanner over_planner(high, patient());
  const PlanResult over = over_planner.plan(gap.map, gap.costs, gap.request);
  ASSERT_EQ(over.status, PlanStatus::kOk) << describe(over);
  double highest_swing = 0.0;
  for (const PlannedFootstep& s : over.full_plan) highest_swing = std::max(highest_swing, s.swing_height);
  EXPECT_NEAR(highest_swing, 0.23, 0.005);  // over the wall: 0.20 + 0.03
  EXPECT_LT(over.statistics.path_cost, around.statistics.path_cost);
}

TEST(SwingClearance, AClosedTallWallIsNeverSteppedOver) {

  // Across the whole floor: the search finds no step over it (the heuristic, which knows nothing
  // of swings, keeps offering one, so a bounded search ends PARTIAL_PLAN short of the wall).
  const WallWorld closed(0.20, 1.0);
  PlannerParameters bounded = patient();
  bounded.max_expansions = 3000;
  FootstepPlanner closed_planner(closed.model, bounded);
  const PlanResult none = closed_planner.plan(closed.map, closed.costs, closed.request);
  EXPECT_EQ(none.status, PlanStatus::kPartialPlan) << describe(none);
  for (const PlannedFootstep& s : none.full_plan) EXPECT_LT(s.pose.x, 1.0) << describe(none);
  checkApexes(none, closed);
}

TEST(SwingClearance, AFootholdKeepsItsMarginFromAHigherSurface) {
  WallWorld w(0.10, 1.0);  // the wall's face at x = 0.98
  const auto verdictAt = [&](double x, double margin) {
    PlannerParameters p = patient();
    p.obstacle_margin = margin;
    FootstepGraph graph(w.model, p);
    graph.setTerrain(&w.map, w.costs);
    return graph.footholdAt({x, 0.1, 0.0}).verdict;
  };
  // The toe 2 cm (+- a cell's snapping) from the wall: a foothold without margin, not with 4 cm.
  EXPECT_EQ(verdictAt(0.85, 0.0), FootholdVerdict::kValid);
  EXPECT_EQ(verdictAt(0.85, 0.04), FootholdVerdict::kObstructed);
  // 12 cm away it is a foothold either way.
  EXPECT_EQ(verdictAt(0.75, 0.04), FootholdVerdict::kValid);
  PlannerParameters bad = patient();
  bad.obstacle_margin = -0.01;
  EXPECT_FALSE(validate(bad).empty());
}

TEST(SwingClearance, AHeadingInvariantCellIsTheSameFootholdAtEveryHeading) {
  // The heuristic lands on such cells without sole queries: near the wall the sole's window may be
  // flat while the margin's grown sole already reaches the wall at some headings.
  WallWorld w(0.10, 1.0);
  for (const double margin : {0.0, 0.02, 0.04}) {
    PlannerParameters p = patient();
    p.obstacle_margin = margin;
    FootstepGraph graph(w.model, p);
    graph.setTerrain(&w.map, w.costs);
    int invariant = 0, mismatches = 0;
    for (int iy = 0; iy < w.map.sizeY(); iy += 3) {
      for (int ix = 0; ix < w.map.sizeX(); ++ix) {
        if (!graph.headingInvariant(ix, iy)) continue;
        ++invariant;
        for (int h = 0; h < p.heading_count; ++h) {
          const Foothold& f = graph.foothold(ix, iy, h);
          mismatches += !f.valid() || f.safety_cost != graph.foothold(ix, iy, 0).safety_cost;
        }
      }
    }
    EXPECT_GT(invariant, 1000) << "margin " << margin;  // the open floor
    EXPECT_EQ(mismatches, 0) << "margin " << margin;
  }
}
