// The body-point bound of the heuristic's lattice search (body_bound.hpp) and the one sole query
// for headings h and h + pi: table-style checks that print the step or cell that is wrong.
#include "planner_test_support.hpp"

#include "safe_locomotion/planner/body_bound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <map>
#include <tuple>

namespace planner_test {
namespace {

struct Fig6Graph {
  FootstepModel model = chidori();
  PlannerParameters parameters = loadPlannerParameters("config/footstep_planner.yaml");
  scenario::Scenario scene = planner_scenes::fig6();
  terrain::TerrainMap map = terrain::rasterizeScenario(scene, terrain::RasterOptions{0.02, 0.2});
  terrain::SafetyCostTable costs = planner_scenes::fig6Costs();
  FootstepGraph graph{model, parameters};
  Fig6Graph() { graph.setTerrain(&map, costs); }
};

TEST(BodyBound, NoLatticeStepMovesTheBoundByMoreThanOneLanding) {
  Fig6Graph f;
  BodyBound bound;
  bound.configure(f.graph);
  const PlanRequest request = requestFor(f.scene, f.model);
  bound.setStart(f.graph, {request.start_left, request.start_right});
  EXPECT_LT(bound.hop(), f.graph.successors().oneStepReach()) << "no tighter than the foot centres' hop";
  const int headings = f.parameters.heading_count;
  int checked = 0;
  for (int iy = 10; iy < f.map.sizeY() - 10; iy += 7) {
    for (int ix = 10; ix < f.map.sizeX() - 10; ix += 7) {
      for (int h = 0; h < headings; ++h) {
        for (Leg swing : {Leg::kLeft, Leg::kRight}) {
          const float from = bound.max(ix, iy, h, otherLeg(swing), 0.0f);
          for (const LatticeStep& s : f.graph.successors().steps(h, swing)) {
            const int h2 = ((h + s.dheading) % headings + headings) % headings;
            const float to = bound.max(ix + s.dx, iy + s.dy, h2, swing, 0.0f);
            ASSERT_LE(std::abs(to - from), 1.0f + 1e-5f)
                << "cell " << ix << "," << iy << " heading " << h << " step " << s.dx << "," << s.dy << "," << s.dheading;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

TEST(BodyBound, NeverAboveTheLandingsFromTheStart) {
  // Breadth-first over the real first steps and then lattice steps: a node first reached after n
  // landings has a bound of at most n.
  Fig6Graph f;
  BodyBound bound;
  bound.configure(f.graph);
  const PlanRequest request = requestFor(f.scene, f.model);
  const std::array<FootPose2D, 2> start{request.start_left, request.start_right};
  bound.setStart(f.graph, start);
  std::map<std::tuple<int, int, int, int>, int> depth;
  std::deque<LatticeState> frontier;
  for (Leg stance : {Leg::kLeft, Leg::kRight}) {
    f.graph.forEachStartSuccessor(start[static_cast<std::size_t>(stance)], stance, 0.0f,
                                  [&](const LatticeState& s, const Foothold&, double) {
                                    if (depth.emplace(std::make_tuple(s.ix, s.iy, s.heading, static_cast<int>(s.leg)), 1).second) {
                                      frontier.push_back(s);
                                    }
                                  });
  }
  ASSERT_FALSE(frontier.empty());
  int checked = 0;
  while (!frontier.empty()) {
    const LatticeState s = frontier.front();
    frontier.pop_front();
    const int n = depth[std::make_tuple(s.ix, s.iy, s.heading, static_cast<int>(s.leg))];
    ASSERT_LE(bound.max(s.ix, s.iy, s.heading, s.leg, 0.0f), static_cast<float>(n) + 1e-5f)
        << "cell " << s.ix << "," << s.iy << " heading " << s.heading << " after " << n << " landings";
    ++checked;
    if (n >= 3) continue;
    const float z = f.graph.foothold(s.ix, s.iy, s.heading).z;
    f.graph.forEachSuccessor(s, z, [&](const LatticeState& t, const Foothold&, double) {
      if (depth.emplace(std::make_tuple(t.ix, t.iy, t.heading, static_cast<int>(t.leg)), n + 1).second) frontier.push_back(t);
    });
  }
  EXPECT_GT(checked, 10000);
}

TEST(SoleQuery, HeadingsHalfATurnApartAreTheSameFoothold) {
  // The graph asks one query for h and h + pi; a fresh sole query at h + pi must agree.
  Fig6Graph f;
  const terrain::SoleFootprintTable footprints(f.model.sole, f.map.resolution(), f.parameters.heading_count);
  terrain::SoleEvaluator evaluator(footprints, f.parameters.support);
  evaluator.setMap(&f.map);
  evaluator.setCosts(f.costs);
  const int half = f.parameters.heading_count / 2;
  ASSERT_EQ(f.graph.distinctHeadings(), half);
  int compared = 0, valid = 0;
  for (int iy = 0; iy < f.map.sizeY(); iy += 3) {
    for (int ix = 0; ix < f.map.sizeX(); ix += 3) {
      for (int h = half; h < f.parameters.heading_count; h += 3) {
        const Foothold& cached = f.graph.foothold(ix, iy, h);
        const terrain::SoleGeometry g = evaluator.geometry(ix, iy, h);
        if (!g.observed) {
          EXPECT_EQ(cached.verdict, FootholdVerdict::kUnobserved) << ix << "," << iy << " heading " << h;
          continue;
        }
        const terrain::SoleSafety s = evaluator.safety();
        ++compared;
        if (!cached.valid()) continue;
        ++valid;
        EXPECT_NEAR(cached.z, g.height, 1e-6) << ix << "," << iy << " heading " << h;
        EXPECT_NEAR(cached.supported_fraction, g.supported_fraction, 1e-6) << ix << "," << iy << " heading " << h;
        EXPECT_FLOAT_EQ(cached.safety_cost, s.safety_cost) << ix << "," << iy << " heading " << h;
      }
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(valid, 5000);
}

}  // namespace
}  // namespace planner_test
