// rostest of material_segmentation (test/ros/material_segmentation.test): one simulated RGBD frame
// of the Fig. 9 scene with the robot's swung foot in view goes in; labels, confidence, cost (from
// the published table: known sponge, unknown metal frame) and the labelled cloud come out with the
// image's stamp and frame, and no cloud point lies on a pixel that shows the robot. The inputs are
// not subscribed before an output is.
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <safe_locomotion/MaterialCostArray.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include <mutex>

namespace {

const char* kFrame = "camera_down_optical_frame";
std::string package_root = ".";  // first argument: the package directory (worlds, URDF)

template <typename M>
struct Latest {
  std::mutex mutex;
  typename M::ConstPtr msg;
  void receive(const typename M::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    msg = m;
  }
  typename M::ConstPtr get() {
    std::lock_guard<std::mutex> lock(mutex);
    return msg;
  }
};

// The down camera's frame with the left foot swung forward, robot 0.6 m into the Fig. 9 scene.
safe_locomotion::sim::CameraFrame renderFrame() {
  using namespace safe_locomotion;
  scenario::Scenario scene = scenario::loadScenario(package_root + "/config/worlds/fig9.yaml");
  scene.robot_start.x = 0.6;
  sim::SimConfig config;
  config.cameras_enabled = false;
  sim::Simulator sim(sim::RobotModel::fromFile(package_root + "/urdf/chidori.urdf"), config, scene);
  sim.setBaseFixed(true);
  sim.setJointReference("l_hip_pitch_joint", -1.2);
  sim.setJointReference("l_knee_joint", 1.4);
  sim.setJointReference("l_ankle_pitch_joint", -0.2);
  sim.run(0.5);
  sim.renderCamera(0);
  return sim.cameraFrame(0);
}

TEST(MaterialSegmentationNode, ImageInGivesLabelsCostAndCloudWithoutRobotPoints) {
  ros::NodeHandle nh;
  const safe_locomotion::sim::CameraFrame f = renderFrame();
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  ASSERT_GT(std::count(f.label.begin(), f.label.end(), safe_locomotion::sim::kRobotLabel), 500);

  ros::Publisher rgb_pub = nh.advertise<sensor_msgs::Image>("/camera_down/rgb/image_raw", 2);
  ros::Publisher depth_pub = nh.advertise<sensor_msgs::Image>("/camera_down/depth/image_raw", 2);
  ros::Publisher info_pub = nh.advertise<sensor_msgs::CameraInfo>("/camera_down/rgb/camera_info", 2);
  ros::Publisher table_pub = nh.advertise<safe_locomotion::MaterialCostArray>("/safety_cost_db/table", 1, true);
  safe_locomotion::MaterialCostArray table;
  table.header.stamp = ros::Time::now();
  safe_locomotion::MaterialCost sponge;
  sponge.label = "sponge";
  sponge.known = true;
  sponge.safety_cost = 0.8;
  table.materials.push_back(sponge);
  safe_locomotion::MaterialCost metal;
  metal.label = "metal_frame";
  metal.known = false;  // listed, never ascertained
  table.materials.push_back(metal);
  table_pub.publish(table);

  // Lazy: with no output subscribed, the node does not listen to the camera.
  ros::WallDuration(2.0).sleep();
  EXPECT_EQ(rgb_pub.getNumSubscribers(), 0u) << "inputs subscribed before any output was";

  Latest<sensor_msgs::Image> label, cost, confidence;
  Latest<sensor_msgs::PointCloud2> cloud;
  ros::Subscriber s1 = nh.subscribe("/material_segmentation/label", 2, &Latest<sensor_msgs::Image>::receive, &label);
  ros::Subscriber s2 = nh.subscribe("/material_segmentation/cost", 2, &Latest<sensor_msgs::Image>::receive, &cost);
  ros::Subscriber s3 =
      nh.subscribe("/material_segmentation/confidence", 2, &Latest<sensor_msgs::Image>::receive, &confidence);
  ros::Subscriber s4 =
      nh.subscribe("/material_segmentation/cloud", 2, &Latest<sensor_msgs::PointCloud2>::receive, &cloud);

  sensor_msgs::Image rgb;
  rgb.header.frame_id = kFrame;
  rgb.width = w, rgb.height = h, rgb.encoding = sensor_msgs::image_encodings::RGB8, rgb.step = 3 * w;
  rgb.data = f.rgb;
  sensor_msgs::Image depth;
  depth.header.frame_id = kFrame;
  depth.width = w, depth.height = h, depth.encoding = sensor_msgs::image_encodings::TYPE_32FC1, depth.step = 4 * w;
  depth.data.resize(4u * w * h);
  std::memcpy(depth.data.data(), f.depth.data(), depth.data.size());
  sensor_msgs::CameraInfo info;
  info.header.frame_id = kFrame;
  info.width = w, info.height = h;
  info.K = {f.intrinsics.fx, 0, f.intrinsics.cx, 0, f.intrinsics.fy, f.intrinsics.cy, 0, 0, 1};

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(40.0);
  ros::Time stamp;
  while (ros::WallTime::now() < deadline && (!label.get() || !cost.get() || !cloud.get() || !confidence.get())) {
    stamp = ros::Time::now();
    rgb.header.stamp = depth.header.stamp = info.header.stamp = stamp;
    info_pub.publish(info);
    rgb_pub.publish(rgb);
    depth_pub.publish(depth);
    ros::WallDuration(0.3).sleep();
  }
  ASSERT_TRUE(label.get() && cost.get() && cloud.get() && confidence.get()) << "no output within 40 s";
  EXPECT_GT(rgb_pub.getNumSubscribers(), 0u);

  // Class names on the parameter server, jsk-style too.
  std::vector<std::string> names, target_names;
  ASSERT_TRUE(nh.getParam("/material_segmentation/class_names", names));
  ASSERT_TRUE(nh.getParam("/material_segmentation/target_names", target_names));
  EXPECT_EQ(names, target_names);
  ASSERT_EQ(names.size(), 7u);
  const int sponge_class = static_cast<int>(std::find(names.begin(), names.end(), "sponge") - names.begin());
  const int metal_class = static_cast<int>(std::find(names.begin(), names.end(), "metal_frame") - names.begin());
  const int robot_class = static_cast<int>(std::find(names.begin(), names.end(), "robot") - names.begin());

  const auto l = label.get();
  const auto c = cost.get();
  EXPECT_EQ(l->header.frame_id, kFrame);
  EXPECT_EQ(c->header.frame_id, kFrame);
  EXPECT_EQ(cloud.get()->header.frame_id, kFrame);
  EXPECT_EQ(l->header.stamp, c->header.stamp);
  EXPECT_EQ(cloud.get()->header.stamp, l->header.stamp);
  EXPECT_EQ(confidence.get()->encoding, sensor_msgs::image_encodings::TYPE_32FC1);
  ASSERT_EQ(l->encoding, sensor_msgs::image_encodings::MONO8);
  ASSERT_EQ(c->encoding, sensor_msgs::image_encodings::TYPE_32FC1);
  ASSERT_EQ(l->width, static_cast<std::uint32_t>(w));
  ASSERT_EQ(l->height, static_cast<std::uint32_t>(h));

  // Costs follow the labels: sponge 0.8, the unknown metal frame -1 (never 0), the robot NaN.
  int sponge_px = 0, robot_px = 0;
  for (int i = 0; i < w * h; ++i) {
    float v;
    std::memcpy(&v, &c->data[4 * i], 4);
    const int k = l->data[i];
    if (k == sponge_class) {
      ++sponge_px;
      ASSERT_FLOAT_EQ(v, 0.8f);
    }
    if (k == metal_class) {
      ASSERT_EQ(v, -1.0f);
    }
    if (k == robot_class) {
      ++robot_px;
      ASSERT_TRUE(std::isnan(v));
    }
  }
  EXPECT_GT(sponge_px, 1000) << "the sponge is in view";
  EXPECT_GT(robot_px, 500) << "the robot's foot is in view";

  // What the model makes of the robot's pixels (ground truth), for the log.
  std::vector<int> robot_as(names.size() + 1, 0);
  for (int i = 0; i < w * h; ++i) {
    if (f.label[i] == safe_locomotion::sim::kRobotLabel) ++robot_as[std::min<std::size_t>(l->data[i], names.size())];
  }
  for (std::size_t k = 0; k < names.size(); ++k) std::printf("robot pixels labelled %s: %d\n", names[k].c_str(), robot_as[k]);

  // No cloud point lies on a pixel that shows the robot (ground truth).
  const auto pc = cloud.get();
  ASSERT_GT(pc->width * pc->height, 10000u);
  sensor_msgs::PointCloud2ConstIterator<float> x(*pc, "x"), y(*pc, "y"), z(*pc, "z");
  std::size_t on_robot = 0, points = 0;
  for (; x != x.end(); ++x, ++y, ++z, ++points) {
    const int u = static_cast<int>(std::lround(f.intrinsics.fx * *x / *z + f.intrinsics.cx));
    const int v = static_cast<int>(std::lround(f.intrinsics.fy * *y / *z + f.intrinsics.cy));
    ASSERT_TRUE(u >= 0 && u < w && v >= 0 && v < h);
    on_robot += f.label[static_cast<std::size_t>(v) * w + u] == safe_locomotion::sim::kRobotLabel;
  }
  std::printf("cloud: %zu points, %zu on robot pixels\n", points, on_robot);
  EXPECT_EQ(on_robot, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_material_segmentation_node");
  if (argc > 1) package_root = argv[1];
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
