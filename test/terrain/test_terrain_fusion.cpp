// Fusion of labelled point clouds into the terrain map.
#include "safe_locomotion/terrain/sole_evaluator.hpp"
#include "safe_locomotion/terrain/terrain_fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace safe_locomotion;
using terrain::LabelledPoint;
using terrain::TerrainFusion;
using terrain::TerrainMap;

namespace {

const std::vector<std::string> kClasses = {"floor", "sponge", "metal_frame"};

TerrainMap emptyMap() {
  terrain::GridGeometry g;
  g.origin = Eigen::Vector2d(-1.0, -1.0);
  g.resolution = 0.02;
  g.size_x = g.size_y = 100;
  return TerrainMap(g);
}

/// Points of a floor at z = 0 (class 0) and of a box x, y in [0.2, 0.6], top z = 0.05 (class 1) with
/// its side faces; `noise` [m] alternates in sign; every `mislabel`-th top point gets class 2.
std::vector<LabelledPoint> scene(double noise, int mislabel, double box_x = 0.2) {
  std::vector<LabelledPoint> points;
  int k = 0;
  for (double y = -0.995; y < 1.0; y += 0.01) {
    for (double x = -0.995; x < 1.0; x += 0.01, ++k) {
      const float n = static_cast<float>((k % 2 ? 1.0 : -1.0) * noise);
      const bool on_box = x >= box_x && x <= box_x + 0.4 && y >= 0.2 && y <= 0.6;
      const std::uint32_t label = on_box ? (mislabel > 0 && k % mislabel == 0 ? 2u : 1u) : 0u;
      points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>((on_box ? 0.05 : 0.0) + n), label});
      if (on_box && std::abs(x - box_x) < 0.006) {
        for (double z = 0.0; z < 0.045; z += 0.01) {  // the side face below the top
          points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 0u});
        }
      }
    }
  }
  return points;
}

struct Probe {
  const char* name;
  double x, y;
  float height;
  const char* label;
};

void expectCells(const TerrainMap& map, const Probe* probes, std::size_t n, float tolerance) {
  for (std::size_t i = 0; i < n; ++i) {
    int ix, iy;
    ASSERT_TRUE(map.cellAt(probes[i].x, probes[i].y, &ix, &iy)) << probes[i].name;
    const std::size_t c = map.index(ix, iy);
    EXPECT_NEAR(map.height()[c], probes[i].height, tolerance) << probes[i].name;
    EXPECT_EQ(map.labelName(map.label()[c]), probes[i].label) << probes[i].name;
  }
}

}  // namespace

TEST(TerrainFusion, OneCloudGivesHeightsLabelsAndRoughness) {
  TerrainMap map = emptyMap();
  TerrainFusion fusion(&map, {});
  const auto report = fusion.integrate(scene(0.002, 7), kClasses);
  EXPECT_GT(report.points_used, 30000u);
  EXPECT_EQ(report.points_dropped, 0u);
  EXPECT_EQ(report.cells_updated, 10000u);
  const Probe probes[] = {{"floor", -0.5, -0.5, 0.0f, "floor"},
                          {"box top", 0.4, 0.4, 0.05f, "sponge"},
                          {"box edge cell (side points below the top band)", 0.205, 0.4, 0.05f, "sponge"}};
  expectCells(map, probes, 3, 0.003f);
  int ix, iy;
  ASSERT_TRUE(map.cellAt(0.4, 0.4, &ix, &iy));
  const std::size_t c = map.index(ix, iy);
  EXPECT_NEAR(map.roughness()[c], 0.004, 0.0011) << "spread of +-2 mm noise";
  EXPECT_EQ(map.observations()[c], 1);
  EXPECT_GT(map.confidence()[c], 0.5f);
}

TEST(TerrainFusion, RepeatedCloudsRaiseConfidenceAndAMovedObjectReplaces) {
  TerrainMap map = emptyMap();
  TerrainFusion fusion(&map, {});
  int ix, iy;
  ASSERT_TRUE(map.cellAt(0.4, 0.4, &ix, &iy));
  const std::size_t c = map.index(ix, iy);
  float previous = 0.0f;
  for (int i = 0; i < 5; ++i) {
    fusion.integrate(scene(0.002, 0), kClasses);
    EXPECT_GT(map.confidence()[c], previous) << "cloud " << i;
    previous = map.confidence()[c];
  }
  EXPECT_EQ(map.observations()[c], 5);
  EXPECT_LE(map.confidence()[c], 1.0f);
  // The box moves 0.3 m along -x: its old far end becomes floor, its new near end box.
  const auto version = map.version();
  fusion.integrate(scene(0.0, 0, -0.1), kClasses);
  EXPECT_GT(map.version(), version);
  const Probe probes[] = {{"old box end, now floor", 0.5, 0.4, 0.0f, "floor"},
                          {"new box end", -0.05, 0.4, 0.05f, "sponge"},
                          {"still box", 0.2, 0.4, 0.05f, "sponge"}};
  expectCells(map, probes, 3, 0.003f);
}

TEST(TerrainFusion, DropsBadPointsAndChangesNothingForThem) {
  TerrainMap map = emptyMap();
  TerrainFusion fusion(&map, {});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<LabelledPoint> bad = {{nan, 0.0f, 0.0f, 0u},    {0.0f, 0.0f, nan, 0u},    {5.0f, 0.0f, 0.0f, 0u},
                                          {0.0f, 0.0f, 3.0f, 0u},   {0.0f, 0.0f, -2.0f, 0u}};
  const auto version = map.version();
  const auto report = fusion.integrate(bad, kClasses);
  EXPECT_EQ(report.points_dropped, bad.size());
  EXPECT_EQ(report.points_used, 0u);
  EXPECT_TRUE(map.isEmpty());
  EXPECT_EQ(map.version(), version);
  // An out-of-range class index is "no label", not a crash.
  fusion.integrate({{0.0f, 0.0f, 0.0f, 99u}}, kClasses);
  int ix, iy;
  ASSERT_TRUE(map.cellAt(0.0, 0.0, &ix, &iy));
  EXPECT_EQ(map.label()[map.index(ix, iy)], terrain::kNoLabel);
}

TEST(TerrainFusion, RejectsBadParameters) {
  TerrainMap map = emptyMap();
  struct Case {
    const char* name;
    terrain::FusionParameters p;
  };
  std::vector<Case> cases;
  terrain::FusionParameters p;
  p.min_z = 1.0;
  p.max_z = 0.0;
  cases.push_back({"min_z >= max_z", p});
  p = {};
  p.top_band = 0.0;
  cases.push_back({"top_band 0", p});
  p = {};
  p.max_weight = 0;
  cases.push_back({"max_weight 0", p});
  p = {};
  p.label_rate = 1.5;
  cases.push_back({"label_rate > 1", p});
  for (const Case& c : cases) {
    EXPECT_FALSE(terrain::validate(c.p).empty()) << c.name;
    EXPECT_THROW(TerrainFusion(&map, c.p), std::invalid_argument) << c.name;
  }
  EXPECT_THROW(TerrainFusion(nullptr, {}), std::invalid_argument);
}

TEST(TerrainFusion, FusedMapSupportsSolesLikeTheTruth) {
  TerrainMap map = emptyMap();
  TerrainFusion fusion(&map, {});
  for (int i = 0; i < 3; ++i) fusion.integrate(scene(0.002, 7), kClasses);
  const terrain::SoleFootprintTable table({0.22, 0.13}, 0.02, 36);
  terrain::SafetyCostTable costs;
  costs.set("floor", 0.0);
  costs.set("sponge", 8.59);
  terrain::SoleEvaluator evaluator(table, {});
  evaluator.setMap(&map);
  evaluator.setCosts(costs);
  struct Case {
    const char* name;
    double x, y;
    double height, support;
    bool known;
    float cost;
  };
  const Case cases[] = {{"floor", -0.5, -0.5, 0.0, 1.0, true, 0.0f},
                        {"box top", 0.4, 0.4, 0.05, 1.0, true, 8.59f},
                        {"box edge: half on top", 0.21, 0.4, 0.05, 6.0 / 11.0, true, 8.59f}};
  for (const Case& c : cases) {
    int ix, iy;
    ASSERT_TRUE(map.cellAt(c.x, c.y, &ix, &iy));
    const auto g = evaluator.geometry(ix, iy, 0);
    const auto s = evaluator.safety();
    EXPECT_NEAR(g.height, c.height, 0.003) << c.name;
    EXPECT_NEAR(g.supported_fraction, c.support, 0.06) << c.name;
    EXPECT_LT(g.tilt, 0.05) << c.name;
    EXPECT_EQ(s.known, c.known) << c.name;
    EXPECT_FLOAT_EQ(s.safety_cost, c.cost) << c.name;
  }
}
