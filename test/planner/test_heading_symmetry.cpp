// One sole query serves headings h and h + pi (FootstepGraph::distinctHeading): a fresh query at
// h + pi must give the same foothold. Prints the cell and heading that differ.
#include "planner_test_support.hpp"

#include <gtest/gtest.h>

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
