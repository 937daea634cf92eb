// Semantic OctoMap: a seen floor becomes terrain at its height with its label, a foothold that
// disappears is cleared by the rays that now pass through it, the robot's voxels are not terrain,
// labels follow the majority of votes, a grazing view keeps the floor, a stance sole is support,
// and bad input is refused.
#include "safe_locomotion/mapping/semantic_octomap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::mapping {
namespace {

const std::vector<std::string> kClasses{"floor", "metal_frame", "board", "sponge", "debris", "robot", "unknown"};
constexpr std::uint32_t kFloor = 0, kSponge = 3, kRobot = 5;

// Points on a horizontal square [x0, x1] x [y0, y1] at height z, every `step` [m].
void addSquare(pcl::PointCloud<pcl::PointXYZL>& cloud, double x0, double x1, double y0, double y1, double z,
               std::uint32_t label, double step = 0.01) {
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    for (double y = y0; y <= y1 + 1e-9; y += step) {
      pcl::PointXYZL p;
      p.x = static_cast<float>(x), p.y = static_cast<float>(y), p.z = static_cast<float>(z), p.label = label;
      cloud.push_back(p);
    }
  }
}

terrain::TerrainMap region() {
  terrain::GridGeometry g;
  g.origin = {0.0, -0.5};
  g.resolution = 0.02;
  g.size_x = 75;  // 1.5 m
  g.size_y = 50;  // 1 m
  return terrain::TerrainMap(g);
}

double heightAt(const terrain::TerrainMap& map, double x, double y) {
  int ix, iy;
  if (!map.cellAt(x, y, &ix, &iy)) return std::nan("");
  return map.height()[map.index(ix, iy)];
}

std::string labelAt(const terrain::TerrainMap& map, double x, double y) {
  int ix, iy;
  if (!map.cellAt(x, y, &ix, &iy)) return "?";
  return map.labelName(map.label()[map.index(ix, iy)]);
}

const Eigen::Vector3d kSensor(0.0, 0.0, 0.8);

TEST(SemanticOctoMap, SeenFloorAndFootholdBecomeTerrain) {
  SemanticOctoMap map({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  addSquare(cloud, 0.3, 1.4, -0.4, 0.4, 0.0, kFloor);
  pcl::PointCloud<pcl::PointXYZL> with_sponge;
  for (const auto& p : cloud) {  // the sponge's top hides the floor under it
    if (!(p.x > 0.8 && p.x < 1.0 && p.y > -0.1 && p.y < 0.1)) with_sponge.push_back(p);
  }
  addSquare(with_sponge, 0.8, 1.0, -0.1, 0.1, 0.05, kSponge);
  const InsertReport report = map.insert(with_sponge, kSensor);
  EXPECT_EQ(report.points, with_sponge.size());
  EXPECT_GT(report.milliseconds, 0.0);
  terrain::TerrainMap terrain = region();
  const std::size_t filled = map.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_GT(filled, 1500u);
  EXPECT_NEAR(heightAt(terrain, 0.5, 0.2), 0.0, 0.005);
  EXPECT_EQ(labelAt(terrain, 0.5, 0.2), "floor");
  EXPECT_NEAR(heightAt(terrain, 0.9, 0.0), 0.05, 0.005);
  EXPECT_EQ(labelAt(terrain, 0.9, 0.0), "sponge");
  EXPECT_TRUE(std::isnan(heightAt(terrain, 0.1, 0.0))) << "never seen: unobserved";
  int ix, iy;
  ASSERT_TRUE(terrain.cellAt(0.9, 0.0, &ix, &iy));
  EXPECT_FLOAT_EQ(terrain.confidence()[terrain.index(ix, iy)], 1.0f);
  ASSERT_NE(map.labelsAt({0.9, 0.0, 0.05}), nullptr);
  EXPECT_EQ(map.labelsAt({0.9, 0.0, 0.3}), nullptr) << "free space holds no labels";
}

// The sponge is taken away (it collapsed or was moved): the rays to the floor behind and under it
// clear its voxels within a few frames, and the terrain shows the floor there.
TEST(SemanticOctoMap, VanishedFootholdIsClearedByRayCasting) {
  for (const double top : {0.11, 0.06}) {  // 0.06 m: the Fig. 9 sponge, its voxels 5 cm above the floor
    SemanticOctoMap map({}, kClasses);
    pcl::PointCloud<pcl::PointXYZL> before;
    addSquare(before, 0.8, 1.0, -0.1, 0.1, top, kSponge);
    addSquare(before, 1.05, 1.4, -0.4, 0.4, 0.0, kFloor);
    map.insert(before, kSensor);
    terrain::TerrainMap terrain = region();
    map.extractTerrain(terrain, -0.2, 0.5);
    ASSERT_EQ(labelAt(terrain, 0.9, 0.0), "sponge") << top;
    pcl::PointCloud<pcl::PointXYZL> after;
    addSquare(after, 0.3, 1.4, -0.4, 0.4, 0.0, kFloor);
    std::size_t cleared = 0;
    for (int frame = 0; frame < 4; ++frame) cleared += map.insert(after, kSensor).cleared_voxels;
    EXPECT_GT(cleared, 100u) << top << ": the sponge's ~110 voxels get misses";
    map.extractTerrain(terrain, -0.2, 0.5);
    EXPECT_NEAR(heightAt(terrain, 0.9, 0.0), 0.0, 0.005) << top;
    EXPECT_EQ(labelAt(terrain, 0.9, 0.0), "floor") << top;
    EXPECT_EQ(map.labelsAt({0.9, 0.0, top}), nullptr) << top;
  }
}

// Later scans that see the floor at a grazing angle (and hit only some of its voxels) pass through
// the voxels of the floor they end on: none of those may be cleared.
TEST(SemanticOctoMap, FloorSeenAtAGrazingAngleStays) {
  SemanticOctoMap map({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> near;
  addSquare(near, 0.0, 1.45, -0.45, 0.45, 0.0, kFloor);
  map.insert(near, kSensor);
  terrain::TerrainMap terrain = region();
  const std::size_t before = map.extractTerrain(terrain, -0.2, 0.5);
  ASSERT_GT(before, 3000u);
  pcl::PointCloud<pcl::PointXYZL> sparse;  // every 5 cm: most voxels get no hit from these scans
  addSquare(sparse, 0.0, 1.45, -0.45, 0.45, 0.0, kFloor, 0.05);
  std::size_t cleared = 0;
  for (const Eigen::Vector3d& sensor : {Eigen::Vector3d(-2.0, 0.0, 0.5), Eigen::Vector3d(-1.0, 0.3, 0.35)}) {
    for (int frame = 0; frame < 3; ++frame) cleared += map.insert(sparse, sensor).cleared_voxels;
  }
  EXPECT_EQ(cleared, 0u);
  EXPECT_EQ(map.extractTerrain(terrain, -0.2, 0.5), before);
  EXPECT_NEAR(heightAt(terrain, 1.0, 0.2), 0.0, 0.005);
}

TEST(SemanticOctoMap, RobotVoxelsAreNotTerrainAndMajorityLabelWins) {
  SemanticOctoMap map({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  addSquare(cloud, 0.3, 0.6, -0.2, 0.2, 0.0, kFloor);
  addSquare(cloud, 0.4, 0.5, -0.05, 0.05, 0.2, kRobot);  // a foot above the floor
  map.insert(cloud, kSensor);
  terrain::TerrainMap terrain = region();
  map.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_NEAR(heightAt(terrain, 0.45, 0.0), 0.0, 0.005) << "the robot's foot is not the terrain's top";
  EXPECT_EQ(labelAt(terrain, 0.45, 0.0), "floor");
  // Votes: 2 x sponge, 1 x board in the same voxel -> sponge, confidence 2/3.
  SemanticOctoMap votes({}, kClasses);
  for (std::uint32_t label : {3u, 3u, 2u}) {
    pcl::PointCloud<pcl::PointXYZL> one;
    addSquare(one, 0.905, 0.905, 0.005, 0.005, 0.01, label);
    votes.insert(one, kSensor);
  }
  votes.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_EQ(labelAt(terrain, 0.905, 0.005), "sponge");
  int ix, iy;
  ASSERT_TRUE(terrain.cellAt(0.905, 0.005, &ix, &iy));
  EXPECT_NEAR(terrain.confidence()[terrain.index(ix, iy)], 2.0 / 3.0, 1e-5);
}

// The ground under a stance sole is support of the material seen around it (none seen: no
// material); a later scan of it adds its own label.
TEST(SemanticOctoMap, StanceSoleIsSupportOfTheMaterialAroundIt) {
  SemanticOctoMap map({}, kClasses);
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
  sole.translate(Eigen::Vector3d(0.5, 0.1, 0.0));
  sole.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  EXPECT_GT(map.addStanceSole(sole, 0.22, 0.13), 60u);
  EXPECT_EQ(map.labelledVoxels(), 0u) << "nothing seen around it: no material";
  terrain::TerrainMap terrain = region();
  const std::size_t cells = map.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_NEAR(static_cast<double>(cells), 0.22 * 0.13 / (0.02 * 0.02), 20.0);
  EXPECT_NEAR(heightAt(terrain, 0.5, 0.1), 0.0, 1e-6) << "the top of the voxels below the sole plane";
  EXPECT_EQ(labelAt(terrain, 0.5, 0.1), "");
  const Eigen::Vector3d toe = sole * Eigen::Vector3d(0.10, 0.0, 0.0);
  EXPECT_FALSE(std::isnan(heightAt(terrain, toe.x(), toe.y())));
  EXPECT_TRUE(std::isnan(heightAt(terrain, 0.5, 0.3))) << "beside the sole";
  pcl::PointCloud<pcl::PointXYZL> seen;
  addSquare(seen, 0.4, 0.6, 0.0, 0.2, 0.0, kFloor);
  map.insert(seen, kSensor);
  map.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_EQ(labelAt(terrain, 0.5, 0.1), "floor");
  // Standing in the middle of seen sponge: the sole's unseen voxels take the sponge's material.
  SemanticOctoMap on_sponge({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> around;
  addSquare(around, 0.2, 0.8, -0.3, 0.3, 0.05, kSponge);
  on_sponge.insert(around, kSensor);
  Eigen::Isometry3d raised = Eigen::Isometry3d::Identity();
  raised.translate(Eigen::Vector3d(0.5, -0.3, 0.05));  // half of it beyond the seen square
  on_sponge.addStanceSole(raised, 0.22, 0.13);
  on_sponge.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_EQ(labelAt(terrain, 0.5, -0.33), "sponge");
  EXPECT_NEAR(heightAt(terrain, 0.5, -0.33), 0.05, 1e-6) << "where the sole stands";
  sole(0, 3) = NAN;
  EXPECT_THROW(map.addStanceSole(sole, 0.22, 0.13), std::invalid_argument);
  EXPECT_THROW(map.addStanceSole(Eigen::Isometry3d::Identity(), 0.0, 0.13), std::invalid_argument);
  EXPECT_THROW(map.addStanceSole(Eigen::Isometry3d::Identity(), 0.22, 2.0), std::invalid_argument);
}

TEST(SemanticOctoMap, BadInputIsRefused) {
  SemanticMapParameters bad;
  bad.resolution = 0.0;
  EXPECT_THROW(SemanticOctoMap(bad, kClasses), std::invalid_argument);
  bad = {};
  bad.hit_probability = 0.4;
  EXPECT_THROW(SemanticOctoMap(bad, kClasses), std::invalid_argument);
  bad = {};
  bad.clearing_angle = 0.0;
  EXPECT_THROW(SemanticOctoMap(bad, kClasses), std::invalid_argument);
  bad = {};
  bad.clearing_margin = 0.01;  // below the resolution
  EXPECT_THROW(SemanticOctoMap(bad, kClasses), std::invalid_argument);
  EXPECT_THROW(SemanticOctoMap({}, {}), std::invalid_argument);
  SemanticOctoMap map({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  addSquare(cloud, 0.3, 0.4, 0.0, 0.1, 0.0, kFloor);
  EXPECT_THROW(map.insert(cloud, Eigen::Vector3d(NAN, 0, 1)), std::invalid_argument);
  EXPECT_EQ(map.labelledVoxels(), 0u) << "a refused insertion changes nothing";
  pcl::PointXYZL odd;
  odd.x = 0.5f, odd.y = 0.0f, odd.z = NAN, odd.label = 0;
  cloud.push_back(odd);
  odd.z = 0.0f, odd.label = 99;  // no such class
  cloud.push_back(odd);
  odd.x = 1e30f, odd.label = 0;  // outside the octree
  cloud.push_back(odd);
  const InsertReport report = map.insert(cloud, kSensor);
  EXPECT_EQ(report.dropped, 3u);
  EXPECT_EQ(report.points, cloud.size() - 3);
}

}  // namespace
}  // namespace safe_locomotion::mapping

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
