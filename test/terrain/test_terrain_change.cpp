// What changed between two map versions, and whether a cost table change only raised costs.
#include "safe_locomotion/terrain/terrain_change.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace safe_locomotion::terrain;

namespace {

TerrainMap flatMap() {
  GridGeometry g;
  g.size_x = 20;
  g.size_y = 10;
  TerrainMap map(g);
  const LabelId floor = map.labelId("floor");
  for (std::size_t i = 0; i < map.cellCount(); ++i) {
    map.height()[i] = 0.0f;
    map.label()[i] = floor;
    map.confidence()[i] = 1.0f;
  }
  map.height()[map.index(19, 9)] = std::numeric_limits<float>::quiet_NaN();  // one unobserved cell
  map.touch();
  return map;
}

}  // namespace

TEST(TerrainSnapshot, FindsExactlyTheEditedCells) {
  TerrainMap map = flatMap();
  TerrainSnapshot snapshot;
  std::vector<std::size_t> changed;
  EXPECT_FALSE(snapshot.changedCells(map, &changed)) << "nothing taken yet";
  snapshot.take(map);
  ASSERT_TRUE(snapshot.changedCells(map, &changed));
  EXPECT_TRUE(changed.empty()) << "an unobserved (NaN) cell equals itself";
  map.height()[map.index(3, 4)] += 0.01f;
  map.label()[map.index(7, 2)] = map.labelId("sponge");
  map.confidence()[map.index(1, 1)] = 0.4f;
  map.roughness()[map.index(5, 5)] = 0.002f;
  map.flags()[map.index(0, 9)] = kFlagFreeObject;
  map.touch();
  ASSERT_TRUE(snapshot.changedCells(map, &changed));
  const std::vector<std::size_t> expected = {map.index(1, 1), map.index(7, 2), map.index(3, 4), map.index(5, 5),
                                             map.index(0, 9)};
  EXPECT_EQ(changed, expected);
}

TEST(TerrainSnapshot, AnotherGridOrAnotherLabelDictionaryCannotBeCompared) {
  const TerrainMap map = flatMap();
  TerrainSnapshot snapshot;
  snapshot.take(map);
  std::vector<std::size_t> changed;
  GridGeometry shifted = map.geometry();
  shifted.origin.x() += 0.02;
  EXPECT_FALSE(snapshot.changedCells(TerrainMap(shifted), &changed));
  GridGeometry bigger = map.geometry();
  bigger.size_x += 1;
  EXPECT_FALSE(snapshot.changedCells(TerrainMap(bigger), &changed));
  // Same cells, but label id 1 names another material.
  GridGeometry g = map.geometry();
  TerrainMap relabelled(g);
  const LabelId board = relabelled.labelId("board");
  for (std::size_t i = 0; i < relabelled.cellCount(); ++i) {
    relabelled.height()[i] = map.height()[i];
    relabelled.label()[i] = board;
    relabelled.confidence()[i] = 1.0f;
  }
  EXPECT_FALSE(snapshot.changedCells(relabelled, &changed));
  snapshot.clear();
  EXPECT_FALSE(snapshot.changedCells(map, &changed));
}

TEST(CostsOnlyRose, RaisesAndNewLabelsAboveTheUnknownCostKeepBoundsOthersDoNot) {
  const std::map<std::string, double> before = {{"floor", 0.0}, {"metal_frame", 2.35}};
  SafetyCostTable now;
  now.set("floor", 0.0);
  now.set("metal_frame", 2.35);
  EXPECT_TRUE(costsOnlyRose(before, now.entries(), 0.0)) << "unchanged";
  now.set("metal_frame", 2.36);
  EXPECT_TRUE(costsOnlyRose(before, now.entries(), 0.0)) << "raised";
  now.set("sponge", 8.59);
  EXPECT_TRUE(costsOnlyRose(before, now.entries(), 0.0)) << "newly known above the unknown cost";
  EXPECT_FALSE(costsOnlyRose(before, now.entries(), 9.0)) << "newly known below the unknown cost";
  now.set("metal_frame", 2.0);
  EXPECT_FALSE(costsOnlyRose(before, now.entries(), 0.0)) << "lowered";
  now.set("metal_frame", 2.35);
  now.erase("floor");
  EXPECT_FALSE(costsOnlyRose(before, now.entries(), 0.0)) << "forgotten: its cells count as noise now";
}
