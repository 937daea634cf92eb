// The robot's first look at the Fig. 9 scene from its start stance, through the whole perception
// chain: simulated RGBD frames of both cameras -> the shipped segmentation model -> labelled clouds
// (robot pixels excluded) -> the semantic OctoMap -> the planner's 2.5D terrain. The foothold cells
// (sponge and metal frame in the scenario) that the map holds carry their true label for >= 95 %.
#include "first_look.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace safe_locomotion {
namespace {

TEST(Fig9FirstLook, FootholdCellsCarryTheirTrueLabel) {
  const scenario::Scenario scene = scenario::loadScenario("config/worlds/fig9.yaml");
  const mapping_test::FirstLook look = mapping_test::lookFromStart(scene);
  const mapping::SemanticOctoMap& map = *look.map;
  double insert_ms = 0.0;
  for (const mapping::InsertReport& r : look.inserts) insert_ms += r.milliseconds;

  const terrain::TerrainMap truth = terrain::rasterizeScenario(scene);
  terrain::GridGeometry g;
  g.origin = {-0.2, -1.6};
  g.resolution = 0.02;
  g.size_x = 150;
  g.size_y = 160;
  terrain::TerrainMap seen(g);
  map.extractTerrain(seen, -0.1, 0.6);

  std::map<std::string, std::pair<int, int>> per_label;  // truth label -> (matching, seen)
  int foothold_seen = 0, foothold_match = 0;
  double height_error = 0.0;
  for (int iy = 0; iy < seen.sizeY(); ++iy) {
    for (int ix = 0; ix < seen.sizeX(); ++ix) {
      const std::size_t i = seen.index(ix, iy);
      if (std::isnan(seen.height()[i])) continue;
      const Eigen::Vector2d c = seen.cellCenter(ix, iy);
      int tx, ty;
      if (!truth.cellAt(c.x(), c.y(), &tx, &ty)) continue;
      const std::size_t t = truth.index(tx, ty);
      const std::string& true_label = truth.labelName(truth.label()[t]);
      const bool match = seen.labelName(seen.label()[i]) == true_label;
      auto& entry = per_label[true_label];
      entry.first += match;
      entry.second += 1;
      if (true_label == "sponge" || true_label == "metal_frame") {
        ++foothold_seen;
        foothold_match += match;
        height_error += std::abs(seen.height()[i] - truth.height()[t]);
      }
    }
  }
  for (const auto& [label, counts] : per_label) {
    std::printf("truth %-12s cells seen %5d, label right %.3f\n", label.c_str(), counts.second,
                static_cast<double>(counts.first) / counts.second);
  }
  ASSERT_GT(per_label["sponge"].second, 200) << "the sponge should be in view from the start";
  ASSERT_GT(foothold_seen, 300);
  const double share = static_cast<double>(foothold_match) / foothold_seen;
  std::printf("foothold cells seen %d, label right %.4f, mean height error %.4f m, insertion %.1f ms\n",
              foothold_seen, share, height_error / foothold_seen, insert_ms);
  EXPECT_GE(share, 0.95);
  EXPECT_LT(height_error / foothold_seen, 0.015);
}

}  // namespace
}  // namespace safe_locomotion

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
