// Terrain map geometry, label dictionary and the scenario rasteriser.
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"
#include "safe_locomotion/terrain/terrain_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace safe_locomotion;
using terrain::GridGeometry;
using terrain::TerrainMap;

namespace {

scenario::Scenario floorScenario() {
  scenario::Scenario s;
  s.floor.material = "floor";
  s.floor.size = Eigen::Vector2d(2.0, 1.0);
  s.floor.center = Eigen::Vector2d(1.0, 0.0);
  s.floor.height = 0.1;
  return s;
}

scenario::Object makeObject(scenario::Shape shape, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                            bool fixed = true) {
  scenario::Object o;
  o.name = "o";
  o.shape = shape;
  o.size = size;
  o.pose = pose;
  o.material = "thing";
  o.fixed = fixed;
  o.mass = fixed ? 0.0 : 1.0;
  return o;
}

double heightAt(const TerrainMap& map, double x, double y) {
  int ix, iy;
  if (!map.cellAt(x, y, &ix, &iy)) return -1e9;
  return map.height()[map.index(ix, iy)];
}

}  // namespace

TEST(GridGeometry, RejectsBadGeometry) {
  struct Case {
    const char* name;
    double resolution;
    int sx, sy;
    double ox;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {{"zero resolution", 0.0, 10, 10, 0.0}, {"coarser than 0.02", 0.05, 10, 10, 0.0},
                        {"NaN resolution", nan, 10, 10, 0.0},  {"no cells in x", 0.02, 0, 10, 0.0},
                        {"negative y", 0.02, 10, -1, 0.0},      {"NaN origin", 0.02, 10, 10, nan},
                        {"too many cells", 0.02, 100000, 100000, 0.0}};
  for (const Case& c : cases) {
    GridGeometry g;
    g.resolution = c.resolution;
    g.size_x = c.sx;
    g.size_y = c.sy;
    g.origin.x() = c.ox;
    EXPECT_FALSE(terrain::validate(g).empty()) << c.name;
    EXPECT_THROW(TerrainMap{g}, std::invalid_argument) << c.name;
  }
  GridGeometry good;
  good.size_x = good.size_y = 10;
  EXPECT_TRUE(terrain::validate(good).empty());
}

TEST(TerrainMap, CellLookupAndCentresAgree) {
  GridGeometry g;
  g.origin = Eigen::Vector2d(-1.0, 2.0);
  g.resolution = 0.02;
  g.size_x = 50;
  g.size_y = 30;
  TerrainMap map(g);
  EXPECT_TRUE(map.isEmpty());
  for (int iy = 0; iy < map.sizeY(); iy += 7) {
    for (int ix = 0; ix < map.sizeX(); ix += 9) {
      const Eigen::Vector2d c = map.cellCenter(ix, iy);
      int jx = -1, jy = -1;
      ASSERT_TRUE(map.cellAt(c.x(), c.y(), &jx, &jy)) << ix << "," << iy;
      EXPECT_EQ(jx, ix);
      EXPECT_EQ(jy, iy);
    }
  }
  int ix = 7, iy = 7;
  EXPECT_FALSE(map.cellAt(-1.0001, 2.1, &ix, &iy));
  EXPECT_FALSE(map.cellAt(0.0, 2.1, &ix, &iy));  // x = origin + 50 * 0.02 is past the last cell
  EXPECT_FALSE(map.cellAt(std::nan(""), 2.1, &ix, &iy));
  EXPECT_EQ(ix, 7) << "a failed lookup must not change the output";
  map.height()[map.index(3, 4)] = 0.5f;
  EXPECT_FALSE(map.isEmpty());
}

TEST(TerrainMap, LabelDictionary) {
  GridGeometry g;
  g.size_x = g.size_y = 4;
  TerrainMap map(g);
  EXPECT_EQ(map.labelId(""), terrain::kNoLabel);
  const auto sponge = map.labelId("sponge");
  const auto metal = map.labelId("metal_frame");
  EXPECT_NE(sponge, metal);
  EXPECT_NE(sponge, terrain::kNoLabel);
  EXPECT_EQ(map.labelId("sponge"), sponge);
  EXPECT_EQ(map.findLabel("metal_frame"), metal);
  EXPECT_EQ(map.findLabel("board"), terrain::kNoLabel);
  EXPECT_EQ(map.labelName(sponge), "sponge");
  EXPECT_EQ(map.labelName(999), "");
  const auto before = map.version();
  map.clear();
  EXPECT_GT(map.version(), before);
  EXPECT_EQ(map.findLabel("sponge"), sponge) << "clear keeps the dictionary";
}

TEST(ScenarioRasterizer, FloorAndMargin) {
  scenario::Scenario s = floorScenario();
  terrain::RasterOptions options;
  options.margin = 0.1;
  const TerrainMap map = terrain::rasterizeScenario(s, options);
  EXPECT_EQ(map.sizeX(), 110);
  EXPECT_EQ(map.sizeY(), 60);
  EXPECT_NEAR(heightAt(map, 1.0, 0.0), 0.1, 1e-6);
  EXPECT_NEAR(heightAt(map, 0.01, 0.49), 0.1, 1e-6);
  EXPECT_TRUE(std::isnan(heightAt(map, -0.05, 0.0))) << "the margin is unobserved";
  int ix, iy;
  ASSERT_TRUE(map.cellAt(1.0, 0.0, &ix, &iy));
  EXPECT_EQ(map.labelName(map.label()[map.index(ix, iy)]), "floor");
  EXPECT_FLOAT_EQ(map.confidence()[map.index(ix, iy)], 1.0f);
  EXPECT_THROW(terrain::rasterizeScenario(s, terrain::RasterOptions{0.05, 0.0}), std::invalid_argument);
  EXPECT_THROW(terrain::rasterizeScenario(s, terrain::RasterOptions{0.02, -1.0}), std::invalid_argument);
}

TEST(ScenarioRasterizer, ObjectTopSurfaces) {
  using scenario::Shape;
  struct Case {
    const char* name;
    scenario::Object object;
    double x, y;
    double expected;  // NaN = misses
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d at(Eigen::Translation3d(1.0, 0.0, 0.05));
  Eigen::Isometry3d turned = at * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  Eigen::Isometry3d pitched(Eigen::Translation3d(1.0, 0.0, 0.2));
  pitched.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  Eigen::Isometry3d sphere_at(Eigen::Translation3d(1.0, 0.0, 0.1));
  Eigen::Isometry3d lying(Eigen::Translation3d(1.0, 0.0, 0.1));
  lying.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d cube(0.2, 0.2, 0.1);
  const Case cases[] = {
      {"box centre", makeObject(Shape::kBox, cube, at), 1.0, 0.0, 0.1},
      {"box outside", makeObject(Shape::kBox, cube, at), 1.15, 0.0, nan},
      {"turned box corner region", makeObject(Shape::kBox, cube, turned), 1.13, 0.0, 0.1},
      {"turned box misses", makeObject(Shape::kBox, cube, turned), 1.095, 0.095, nan},
      // A box pitched by 0.2 rad: its top plane rises towards -x.
      {"pitched box", makeObject(Shape::kBox, Eigen::Vector3d(0.4, 0.2, 0.1), pitched), 1.05, 0.0,
       0.2 + 0.05 / std::cos(0.2) - 0.05 * std::tan(0.2)},
      {"upright cylinder", makeObject(Shape::kCylinder, Eigen::Vector3d(0.1, 0.0, 0.1), at), 1.05, 0.05, 0.1},
      {"cylinder misses", makeObject(Shape::kCylinder, Eigen::Vector3d(0.1, 0.0, 0.1), at), 1.08, 0.08, nan},
      {"lying cylinder", makeObject(Shape::kCylinder, Eigen::Vector3d(0.1, 0.0, 0.3), lying), 1.06, 0.0,
       0.1 + std::sqrt(0.01 - 0.0036)},
      {"sphere", makeObject(Shape::kSphere, Eigen::Vector3d(0.1, 0.0, 0.0), sphere_at), 1.06, 0.0,
       0.1 + std::sqrt(0.01 - 0.0036)},
  };
  for (const Case& c : cases) {
    const auto top = terrain::objectTopHeight(c.object, c.x, c.y);
    if (std::isnan(c.expected)) {
      EXPECT_FALSE(top.has_value()) << c.name;
    } else {
      ASSERT_TRUE(top.has_value()) << c.name;
      EXPECT_NEAR(*top, c.expected, 1e-9) << c.name;
    }
  }
}

TEST(ScenarioRasterizer, HighestSurfaceWinsAndFreeObjectsAreFlagged) {
  scenario::Scenario s = floorScenario();
  s.materials["thing"].name = "thing";
  Eigen::Isometry3d low(Eigen::Translation3d(1.0, 0.0, 0.15));
  Eigen::Isometry3d high(Eigen::Translation3d(1.3, 0.0, 0.2));
  s.objects.push_back(makeObject(scenario::Shape::kBox, Eigen::Vector3d(0.4, 0.4, 0.1), low));
  s.objects.push_back(makeObject(scenario::Shape::kBox, Eigen::Vector3d(0.2, 0.2, 0.2), high, false));
  const TerrainMap map = terrain::rasterizeScenario(s);
  EXPECT_NEAR(heightAt(map, 1.0, 0.0), 0.2, 1e-6);
  EXPECT_NEAR(heightAt(map, 1.3, 0.0), 0.3, 1e-6) << "the taller (free) box covers the lower one";
  EXPECT_NEAR(heightAt(map, 1.6, 0.0), 0.1, 1e-6) << "floor";
  int ix, iy;
  ASSERT_TRUE(map.cellAt(1.3, 0.0, &ix, &iy));
  EXPECT_TRUE(map.flags()[map.index(ix, iy)] & terrain::kFlagFreeObject);
  ASSERT_TRUE(map.cellAt(1.0, 0.0, &ix, &iy));
  EXPECT_FALSE(map.flags()[map.index(ix, iy)] & terrain::kFlagFreeObject);
  EXPECT_EQ(map.labelName(map.label()[map.index(ix, iy)]), "thing");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
