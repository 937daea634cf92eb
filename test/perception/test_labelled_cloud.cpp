// Labelled cloud from a simulated RGBD frame with ground-truth labels: points lie on the surfaces
// their labels name, the robot's own pixels (and a margin around them) never become points,
// downsampling keeps real points and labels, and bad input is refused.
#include "safe_locomotion/perception/labelled_cloud.hpp"
#include "safe_locomotion/perception/perception_error.hpp"
#include "safe_locomotion/sim/camera.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace safe_locomotion::perception {
namespace {

scenario::Material material(const std::string& name, std::uint8_t label, Eigen::Vector3d color) {
  scenario::Material m;
  m.name = name;
  m.label_id = label;
  m.stiffness = 1e6;
  m.damping = 1e3;
  m.friction = 0.8;
  m.appearance.color = color;
  return m;
}

// The down camera of the robot with its left leg swung forward over a sponge block (waist welded).
struct Frame {
  sim::CameraFrame frame;
  cv::Mat depth, labels;
  PinholeIntrinsics k;
};

Frame renderedFrame() {
  scenario::Scenario s;
  s.name = "cloud_test";
  s.materials["floor"] = material("floor", 0, {0.6, 0.6, 0.6});
  s.materials["sponge"] = material("sponge", 3, {0.9, 0.8, 0.1});
  scenario::Object block;
  block.name = "sponge_block";
  block.size = {0.3, 0.4, 0.05};
  block.pose.translation() = Eigen::Vector3d(0.55, -0.15, 0.025);
  block.material = "sponge";
  s.objects.push_back(block);
  sim::SimConfig config;
  config.cameras_enabled = false;
  for (sim::CameraConfig& c : config.robot.cameras) c.depth_noise = 0.0;
  sim::Simulator sim(sim::RobotModel::fromFile("urdf/chidori.urdf"), config, s);
  sim.setBaseFixed(true);
  sim.setJointReference("l_hip_pitch_joint", -1.2);
  sim.setJointReference("l_knee_joint", 1.4);
  sim.setJointReference("l_ankle_pitch_joint", -0.2);
  sim.run(0.5);
  sim.renderCamera(0);
  Frame f;
  f.frame = sim.cameraFrame(0);
  const int w = f.frame.intrinsics.width, h = f.frame.intrinsics.height;
  f.depth = cv::Mat(h, w, CV_32FC1, f.frame.depth.data()).clone();
  f.labels = cv::Mat(h, w, CV_8UC1, f.frame.label.data()).clone();
  f.k = {f.frame.intrinsics.fx, f.frame.intrinsics.fy, f.frame.intrinsics.cx, f.frame.intrinsics.cy};
  return f;
}

CloudOptions robotExcluded() {
  CloudOptions o;
  o.excluded_classes = {sim::kRobotLabel, sim::kNoLabel};
  o.margin_classes = {sim::kRobotLabel};
  o.margin_px = 2;
  return o;
}

TEST(LabelledCloud, PointsOnTheirSurfacesAndNoRobotPoint) {
  const Frame f = renderedFrame();
  ASSERT_GT(cv::countNonZero(f.labels == sim::kRobotLabel), 500) << "the robot's leg should be in view";
  CloudReport report;
  const auto cloud = labelledCloud(f.depth, f.labels, cv::Mat(), f.k, robotExcluded(), &report);
  ASSERT_GT(cloud->size(), 20000u);
  EXPECT_EQ(report.points, cloud->size());
  EXPECT_EQ(report.pixels, f.depth.total());
  EXPECT_EQ(report.pixels, report.no_depth + report.excluded + report.uncertain + report.points);
  EXPECT_GT(report.excluded, static_cast<std::size_t>(cv::countNonZero(f.labels == sim::kRobotLabel)))
      << "the margin adds pixels around the robot";
  std::size_t sponge = 0;
  for (const pcl::PointXYZL& p : *cloud) {
    ASSERT_NE(p.label, sim::kRobotLabel);
    // Back into the image: the pixel there is not the robot's, nor next to it.
    const int u = static_cast<int>(std::lround(f.k.fx * p.x / p.z + f.k.cx));
    const int v = static_cast<int>(std::lround(f.k.fy * p.y / p.z + f.k.cy));
    for (int dv = -2; dv <= 2; ++dv) {
      for (int du = -2; du <= 2; ++du) {
        const int uu = std::clamp(u + du, 0, f.labels.cols - 1), vv = std::clamp(v + dv, 0, f.labels.rows - 1);
        ASSERT_NE(f.labels.at<std::uint8_t>(vv, uu), sim::kRobotLabel) << "point at pixel " << u << "," << v;
      }
    }
    const Eigen::Vector3d world = f.frame.world_from_optical * Eigen::Vector3d(p.x, p.y, p.z);
    if (p.label == 0) {
      ASSERT_NEAR(world.z(), 0.0, 0.005);
    }
    if (p.label == 3) {
      ++sponge;
      ASSERT_LT(world.z(), 0.05 + 0.005);
      ASSERT_GT(world.z(), -0.005);
    }
  }
  EXPECT_GT(sponge, 1000u);
}

TEST(LabelledCloud, ConfidenceStrideAndDownsampling) {
  const Frame f = renderedFrame();
  cv::Mat confidence(f.depth.size(), CV_32FC1, cv::Scalar(0.9f));
  confidence.rowRange(0, 64).setTo(0.3f);  // the top quarter is uncertain
  CloudReport full, strided, sampled;
  const auto all = labelledCloud(f.depth, f.labels, confidence, f.k, robotExcluded(), &full);
  EXPECT_GT(full.uncertain, 0u) << "the top rows are dropped";
  EXPECT_LE(full.uncertain, 64u * static_cast<std::size_t>(f.depth.cols));
  CloudOptions o = robotExcluded();
  o.stride = 2;
  const auto half = labelledCloud(f.depth, f.labels, confidence, f.k, o, &strided);
  EXPECT_NEAR(static_cast<double>(half->size()) / all->size(), 0.25, 0.03);
  o.stride = 1;
  o.leaf_size = 0.04;
  const auto thin = labelledCloud(f.depth, f.labels, confidence, f.k, o, &sampled);
  EXPECT_LT(thin->size(), all->size() / 10);
  EXPECT_GT(thin->size(), 50u);
  std::set<std::uint32_t> labels_in;
  for (const auto& p : *all) labels_in.insert(p.label);
  for (const auto& p : *thin) {
    EXPECT_TRUE(labels_in.count(p.label)) << "downsampling keeps real labels, got " << p.label;
  }
}

TEST(LabelledCloud, BadInputIsRefused) {
  const cv::Mat depth(4, 4, CV_32FC1, cv::Scalar(1.0f));
  const cv::Mat labels(4, 4, CV_8UC1, cv::Scalar(0));
  const PinholeIntrinsics k{100, 100, 2, 2};
  EXPECT_THROW(labelledCloud(cv::Mat(), labels, cv::Mat(), k, {}), PerceptionError);
  EXPECT_THROW(labelledCloud(depth, cv::Mat(3, 4, CV_8UC1), cv::Mat(), k, {}), PerceptionError);
  EXPECT_THROW(labelledCloud(depth, labels, cv::Mat(4, 4, CV_8UC1), k, {}), PerceptionError);
  EXPECT_THROW(labelledCloud(depth, labels, cv::Mat(), PinholeIntrinsics{0, 100, 2, 2}, {}), PerceptionError);
  EXPECT_THROW(labelledCloud(depth, labels, cv::Mat(), PinholeIntrinsics{NAN, 100, 2, 2}, {}), PerceptionError);
  CloudOptions bad;
  bad.stride = 0;
  EXPECT_THROW(labelledCloud(depth, labels, cv::Mat(), k, bad), PerceptionError);
  EXPECT_EQ(labelledCloud(depth, labels, cv::Mat(), k, {})->size(), 16u);
}

}  // namespace
}  // namespace safe_locomotion::perception

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
