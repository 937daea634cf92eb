// Sole footprints and sole queries: support, plane, tilt, and the safety cost under the sole.
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"
#include "safe_locomotion/terrain/sole_evaluator.hpp"
#include "safe_locomotion/terrain/sole_footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace safe_locomotion;
using terrain::SoleEvaluator;
using terrain::SoleFootprintTable;
using terrain::TerrainMap;

namespace {

const terrain::SoleShape kSole{0.22, 0.13};

scenario::Object box(const std::string& material, double x, double y, double sx, double sy, double sz,
                     double pitch = 0.0) {
  scenario::Object o;
  o.name = material;
  o.size = Eigen::Vector3d(sx, sy, sz);
  o.pose = Eigen::Isometry3d(Eigen::Translation3d(x, y, 0.5 * sz));
  o.pose.rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  o.material = material;
  return o;
}

TerrainMap scene(const std::vector<scenario::Object>& objects) {
  scenario::Scenario s;
  s.floor.material = "floor";
  s.floor.size = Eigen::Vector2d(2.0, 2.0);
  s.floor.center = Eigen::Vector2d(0.0, 0.0);
  s.materials["floor"].name = "floor";
  for (const auto& o : objects) {
    s.materials[o.material].name = o.material;
    s.objects.push_back(o);
  }
  return terrain::rasterizeScenario(s);
}

void cellOf(const TerrainMap& map, double x, double y, int* ix, int* iy) {
  ASSERT_TRUE(map.cellAt(x, y, ix, iy)) << x << ", " << y;
}

}  // namespace

TEST(SoleFootprint, AreaMatchesTheSoleAtEveryHeading) {
  const SoleFootprintTable table(kSole, 0.02, 36);
  const double cells_expected = kSole.length * kSole.width / (0.02 * 0.02);
  for (int h = 0; h < table.headingCount(); ++h) {
    const double n = static_cast<double>(table.cells(h).size());
    EXPECT_NEAR(n, cells_expected, 0.15 * cells_expected) << "heading " << h;
    for (const auto& c : table.cells(h)) {
      EXPECT_LE(std::hypot(c.ox, c.oy), 0.5 * std::hypot(kSole.length, kSole.width) + 1e-6) << "heading " << h;
      EXPECT_LE(std::max(std::abs(c.dx), std::abs(c.dy)), table.radiusCells());
    }
  }
  // Heading 0: 11 cells along x (|x| <= 0.11), 7 across (|y| <= 0.065).
  EXPECT_EQ(table.cells(0).size(), 11u * 7u);
  EXPECT_THROW(SoleFootprintTable(terrain::SoleShape{0.0, 0.1}, 0.02, 36), std::invalid_argument);
  EXPECT_THROW(SoleFootprintTable(kSole, 0.02, 0), std::invalid_argument);
}

TEST(SoleEvaluator, FlatFloorIsFullySupportedAtEveryHeading) {
  const TerrainMap map = scene({});
  const SoleFootprintTable table(kSole, 0.02, 36);
  SoleEvaluator evaluator(table, {});
  evaluator.setMap(&map);
  int ix, iy;
  cellOf(map, 0.0, 0.0, &ix, &iy);
  for (int h = 0; h < 36; ++h) {
    const auto g = evaluator.geometry(ix, iy, h);
    EXPECT_TRUE(g.observed) << h;
    EXPECT_NEAR(g.height, 0.0, 1e-6) << h;
    EXPECT_NEAR(g.tilt, 0.0, 1e-6) << h;
    EXPECT_FLOAT_EQ(g.supported_fraction, 1.0f) << h;
  }
  // Half off the floor's edge (x = 1): half of the sole is unobserved.
  cellOf(map, 0.99, 0.0, &ix, &iy);
  const auto edge = evaluator.geometry(ix, iy, 0);
  EXPECT_NEAR(edge.supported_fraction, 6.0 / 11.0, 0.01);
}

TEST(SoleEvaluator, TooFewObservedAgreesWithTheGeometryNearTheBorder) {
  // Every pose of a strip across the floor's edge (the map's unobserved margin beyond it) and its
  // corner: wherever the quick count says "too few observed", the sole query finds the sole
  // unsupported; and it says so for most poses whose sole lies mostly beyond the edge.
  const TerrainMap map = scene({});
  const SoleFootprintTable table(kSole, 0.02, 36);
  SoleEvaluator evaluator(table, {});
  evaluator.setMap(&map);
  const double min_fraction = 0.9;
  int rejected = 0, unsupported = 0, checked = 0;
  for (const auto& [x0, y0] : {std::pair<double, double>{0.8, 0.0}, {0.8, 0.8}}) {
    int cx, cy;
    cellOf(map, x0, y0, &cx, &cy);
    for (int iy = cy - 3; iy <= cy + 15; iy += 3) {
      for (int ix = cx; ix < map.sizeX(); ++ix) {
        for (int h = 0; h < 36; ++h) {
          const bool quick = evaluator.tooFewObserved(ix, iy, h, min_fraction);
          const auto g = evaluator.geometry(ix, iy, h);
          const bool below = !g.observed || g.supported_fraction < min_fraction;
          if (quick) {
            EXPECT_TRUE(below) << ix << ", " << iy << ", heading " << h;
          }
          rejected += quick;
          unsupported += below;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(unsupported, checked / 4);
  EXPECT_GT(rejected, unsupported * 9 / 10) << "gaps are what leaves these soles unsupported";
  EXPECT_TRUE(evaluator.tooFewObserved(-1, 0, 0, min_fraction)) << "off the map";
}

TEST(SoleEvaluator, StepEdgeAndSlope) {
  // A 5 cm block whose edge is at x = 0.3; a 10 deg pitched plate around x = -0.5.
  const double pitch = 10.0 * M_PI / 180.0;
  const TerrainMap map = scene({box("block", 0.55, 0.0, 0.5, 0.5, 0.05), box("ramp", -0.5, 0.0, 0.5, 0.5, 0.02, pitch)});
  const SoleFootprintTable table(kSole, 0.02, 36);
  SoleEvaluator evaluator(table, {});
  evaluator.setMap(&map);
  struct Case {
    const char* name;
    double x, y;
    double height, tilt, support;
  };
  const Case cases[] = {
      {"on the block", 0.55, 0.0, 0.05, 0.0, 1.0},
      {"straddling the edge: rests on the block's part", 0.31, 0.0, 0.05, 0.0, 6.0 / 11.0},
      {"on the floor next to the block", 0.15, 0.0, 0.0, 0.0, 1.0},
      {"on the slope", -0.5, 0.0, 0.02 / std::cos(pitch), pitch, 1.0},
  };
  for (const Case& c : cases) {
    int ix, iy;
    cellOf(map, c.x, c.y, &ix, &iy);
    const auto g = evaluator.geometry(ix, iy, 0);
    EXPECT_NEAR(g.height, c.height, 0.004) << c.name;
    EXPECT_NEAR(g.tilt, c.tilt, 0.01) << c.name;
    EXPECT_NEAR(g.supported_fraction, c.support, 0.05) << c.name;
  }
}

TEST(SoleEvaluator, SafetyIsWorstCaseAndUnknownWhenASignificantShareIsUnknown) {
  // Sponge left of x = 0, metal frame right of it, both 1 cm high; an unknown "debris" patch.
  TerrainMap map = scene({box("sponge", -0.5, 0.0, 1.0, 2.0, 0.01), box("metal_frame", 0.5, 0.0, 1.0, 2.0, 0.01),
                          box("debris", 0.5, 0.7, 0.4, 0.2, 0.012)});
  terrain::SafetyCostTable costs;
  ASSERT_TRUE(costs.set("sponge", 8.59));
  ASSERT_TRUE(costs.set("metal_frame", 2.35));
  EXPECT_FALSE(costs.set("", 1.0));
  EXPECT_FALSE(costs.set("board", -1.0));
  EXPECT_FALSE(costs.set("board", std::nan("")));
  const SoleFootprintTable table(kSole, 0.02, 36);
  terrain::SupportParameters parameters;
  parameters.unknown_cost = 3.0;
  parameters.unknown_fraction = 0.2;
  SoleEvaluator evaluator(table, parameters);
  evaluator.setMap(&map);
  evaluator.setCosts(costs);
  struct Case {
    const char* name;
    double x, y;
    bool known;
    float cost;
    const char* label;
  };
  const Case cases[] = {
      {"all metal", 0.5, 0.0, true, 2.35f, "metal_frame"},
      {"all sponge", -0.5, 0.0, true, 8.59f, "sponge"},
      {"straddling: the worst", 0.0, 0.0, true, 8.59f, "sponge"},
      {"on debris", 0.5, 0.7, false, 3.0f, "debris"},
      // Sole y in [0.535, 0.665]; debris starts at y = 0.6: about half unknown -> unknown.
      {"half debris", 0.5, 0.6, false, 3.0f, "debris"},
      // Sole y in [0.455, 0.585]: debris is not under it.
      {"next to debris", 0.5, 0.52, true, 2.35f, "metal_frame"},
      // One row of cells (1/7) on debris: below the unknown share, the known cost counts.
      {"one row on debris", 0.5, 0.54, true, 2.35f, "metal_frame"},
  };
  for (const Case& c : cases) {
    int ix, iy;
    cellOf(map, c.x, c.y, &ix, &iy);
    evaluator.geometry(ix, iy, 0);
    const auto s = evaluator.safety();
    EXPECT_EQ(s.known, c.known) << c.name;
    EXPECT_FLOAT_EQ(s.safety_cost, c.cost) << c.name;
    EXPECT_EQ(map.labelName(s.label), c.label) << c.name;
  }
  // Low label confidence makes a known material unknown.
  for (auto& confidence : map.confidence()) confidence = 0.3f;
  map.touch();
  evaluator.setMap(&map);
  int ix, iy;
  cellOf(map, 0.5, 0.0, &ix, &iy);
  evaluator.geometry(ix, iy, 0);
  EXPECT_FALSE(evaluator.safety().known);
  EXPECT_FLOAT_EQ(evaluator.safety().safety_cost, 3.0f);
}

TEST(SoleEvaluator, FastPathAgreesWithTheGeneralPath) {
  const TerrainMap map = scene({box("block", 0.3, 0.2, 0.5, 0.3, 0.05), box("sponge", -0.4, -0.3, 0.6, 0.6, 0.01)});
  terrain::SafetyCostTable costs;
  costs.set("floor", 0.0);
  costs.set("sponge", 8.59);
  const SoleFootprintTable table(kSole, 0.02, 36);
  terrain::SupportParameters slow_parameters;
  slow_parameters.use_flat_index = false;
  SoleEvaluator fast(table, {});
  SoleEvaluator slow(table, slow_parameters);
  for (SoleEvaluator* e : {&fast, &slow}) {
    e->setMap(&map);
    e->setCosts(costs);
  }
  int compared = 0;
  for (int iy = 0; iy < map.sizeY(); iy += 5) {
    for (int ix = 0; ix < map.sizeX(); ix += 5) {
      for (int h = 0; h < 36; h += 7) {
        const auto a = fast.geometry(ix, iy, h);
        const auto sa = fast.safety();
        const auto b = slow.geometry(ix, iy, h);
        const auto sb = slow.safety();
        ASSERT_EQ(a.observed, b.observed) << ix << "," << iy << "," << h;
        if (!a.observed) continue;
        ++compared;
        EXPECT_NEAR(a.height, b.height, 1e-5) << ix << "," << iy << "," << h;
        EXPECT_NEAR(a.tilt, b.tilt, 1e-4) << ix << "," << iy << "," << h;
        EXPECT_FLOAT_EQ(a.supported_fraction, b.supported_fraction) << ix << "," << iy << "," << h;
        EXPECT_EQ(sa.known, sb.known) << ix << "," << iy << "," << h;
        EXPECT_FLOAT_EQ(sa.safety_cost, sb.safety_cost) << ix << "," << iy << "," << h;
        EXPECT_EQ(sa.label, sb.label) << ix << "," << iy << "," << h;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(SoleEvaluator, RejectsBadParametersAndMismatchedMaps) {
  const SoleFootprintTable table(kSole, 0.02, 36);
  terrain::SupportParameters bad;
  bad.support_tolerance = 0.0;
  EXPECT_THROW(SoleEvaluator(table, bad), std::invalid_argument);
  bad = {};
  bad.unknown_cost = -1.0;
  EXPECT_THROW(SoleEvaluator(table, bad), std::invalid_argument);
  terrain::GridGeometry fine;
  fine.resolution = 0.01;
  fine.size_x = fine.size_y = 10;
  const TerrainMap map(fine);
  SoleEvaluator evaluator(table, {});
  EXPECT_THROW(evaluator.setMap(&map), std::invalid_argument);
  // Queries off the map are unobserved, not a crash.
  const TerrainMap floor = scene({});
  evaluator.setMap(&floor);
  EXPECT_FALSE(evaluator.geometry(-1, 5, 0).observed);
  EXPECT_FALSE(evaluator.geometry(5, 5, 99).observed);
}
