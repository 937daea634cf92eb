// Gap filling of a perceived terrain: a short shadow behind a low step takes the floor's height and
// label, a long one or one behind a tall step stays unobserved, fills never chain, bad input refused.
#include "safe_locomotion/mapping/terrain_gap_fill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace safe_locomotion::mapping {
namespace {

terrain::TerrainMap strip(int nx, int ny) {
  terrain::GridGeometry g;
  g.resolution = 0.02;
  g.size_x = nx;
  g.size_y = ny;
  return terrain::TerrainMap(g);
}

void set(terrain::TerrainMap& map, int ix, int iy, float z, terrain::LabelId label) {
  const std::size_t i = map.index(ix, iy);
  map.height()[i] = z;
  map.label()[i] = label;
  map.confidence()[i] = 0.9f;
  map.observations()[i] = 3;
}

bool observed(const terrain::TerrainMap& map, int ix, int iy) { return !std::isnan(map.height()[map.index(ix, iy)]); }

TEST(TerrainGapFill, ShortShadowBehindALowStepTakesTheFloor) {
  terrain::TerrainMap map = strip(20, 1);
  const terrain::LabelId sponge = map.labelId("sponge"), floor = map.labelId("floor");
  for (int ix = 0; ix < 5; ++ix) set(map, ix, 0, 0.06f, sponge);  // the top of a foothold
  for (int ix = 11; ix < 20; ++ix) set(map, ix, 0, 0.0f, floor);  // the floor behind its shadow (6 cells)
  EXPECT_EQ(fillShortGaps(map, 6, 0.1), 6u);
  for (int ix = 5; ix < 11; ++ix) {
    const std::size_t i = map.index(ix, 0);
    EXPECT_FLOAT_EQ(map.height()[i], 0.0f) << ix;
    EXPECT_EQ(map.label()[i], floor) << ix;
    EXPECT_FLOAT_EQ(map.confidence()[i], 0.9f) << ix;
    EXPECT_EQ(map.observations()[i], 0u) << ix << ": nothing saw it";
  }
}

TEST(TerrainGapFill, LongGapsTallStepsAndOpenEndsStay) {
  terrain::TerrainMap map = strip(30, 1);
  const terrain::LabelId debris = map.labelId("debris"), floor = map.labelId("floor");
  set(map, 0, 0, 0.0f, floor);
  set(map, 8, 0, 0.0f, floor);     // 7 cells apart: longer than 6
  set(map, 10, 0, 0.25f, debris);  // a tall piece: its shadow to 14 stays
  set(map, 14, 0, 0.0f, floor);
  set(map, 20, 0, 0.0f, floor);    // nothing beyond 20: an open end is not a gap
  EXPECT_EQ(fillShortGaps(map, 6, 0.1), 5u) << "only 15-19";
  for (int ix = 1; ix < 8; ++ix) EXPECT_FALSE(observed(map, ix, 0)) << ix;
  for (int ix = 11; ix < 14; ++ix) EXPECT_FALSE(observed(map, ix, 0)) << ix;
  for (int ix = 15; ix < 20; ++ix) EXPECT_TRUE(observed(map, ix, 0)) << ix;
  for (int ix = 21; ix < 30; ++ix) EXPECT_FALSE(observed(map, ix, 0)) << ix;
}

TEST(TerrainGapFill, SkippedRowsAreFilledWithoutChaining) {
  terrain::TerrainMap map = strip(6, 9);
  const terrain::LabelId floor = map.labelId("floor");
  for (int iy = 0; iy < 9; iy += 2) {
    for (int ix = 0; ix < 6; ++ix) set(map, ix, iy, 0.01f * iy, floor);  // every other row seen
  }
  EXPECT_EQ(fillShortGaps(map, 1, 0.05), 4u * 6u);
  EXPECT_FLOAT_EQ(map.height()[map.index(3, 1)], 0.0f) << "the lower neighbour";
  EXPECT_FLOAT_EQ(map.height()[map.index(3, 7)], 0.06f);
  terrain::TerrainMap sparse = strip(10, 1);
  set(sparse, 0, 0, 0.0f, floor);
  set(sparse, 3, 0, 0.0f, floor);
  set(sparse, 9, 0, 0.0f, floor);
  EXPECT_EQ(fillShortGaps(sparse, 2, 0.05), 2u) << "the gap 4-8 is longer than 2, even after 1-2 are filled";
}

TEST(TerrainGapFill, BadArgumentsAreRefusedAndChangeNothing) {
  terrain::TerrainMap map = strip(5, 1);
  set(map, 0, 0, 0.0f, map.labelId("floor"));
  set(map, 4, 0, 0.0f, map.labelId("floor"));
  EXPECT_THROW(fillShortGaps(map, -1, 0.1), std::invalid_argument);
  EXPECT_THROW(fillShortGaps(map, 3, -0.1), std::invalid_argument);
  EXPECT_THROW(fillShortGaps(map, 3, std::nan("")), std::invalid_argument);
  EXPECT_FALSE(observed(map, 2, 0));
  EXPECT_EQ(fillShortGaps(map, 0, 0.1), 0u) << "0 cells: off";
}

}  // namespace
}  // namespace safe_locomotion::mapping

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
