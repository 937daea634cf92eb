// Semantic OctoMap: a seen floor becomes terrain at its height with its label, a foothold that
// disappears is cleared by the rays that now pass through it, the robot's voxels are not terrain,
// labels follow the majority of votes, and bad input is refused.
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
  SemanticOctoMap map({}, kClasses);
  pcl::PointCloud<pcl::PointXYZL> before;
  addSquare(before, 0.8, 1.0, -0.1, 0.1, 0.11, kSponge);
  addSquare(before, 1.05, 1.4, -0.4, 0.4, 0.0, kFloor);
  map.insert(before, kSensor);
  terrain::TerrainMap terrain = region();
  map.extractTerrain(terrain, -0.2, 0.5);
  ASSERT_EQ(labelAt(terrain, 0.9, 0.0), "sponge");
  pcl::PointCloud<pcl::PointXYZL> after;
  addSquare(after, 0.3, 1.4, -0.4, 0.4, 0.0, kFloor);
  for (int frame = 0; frame < 4; ++frame) map.insert(after, kSensor);
  map.extractTerrain(terrain, -0.2, 0.5);
  EXPECT_NEAR(heightAt(terrain, 0.9, 0.0), 0.0, 0.005);
  EXPECT_EQ(labelAt(terrain, 0.9, 0.0), "floor");
  EXPECT_EQ(map.labelsAt({0.9, 0.0, 0.11}), nullptr);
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

TEST(SemanticOctoMap, BadInputIsRefused) {
  SemanticMapParameters bad;
  bad.resolution = 0.0;
  EXPECT_THROW(SemanticOctoMap(bad, kClasses), std::invalid_argument);
  bad = {};
  bad.hit_probability = 0.4;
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
  const InsertReport report = map.insert(cloud, kSensor);
  EXPECT_EQ(report.dropped, 2u);
  EXPECT_EQ(report.points, cloud.size() - 2);
}

}  // namespace
}  // namespace safe_locomotion::mapping

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
