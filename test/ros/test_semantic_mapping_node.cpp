// rostest of semantic_mapping behind material_segmentation (test/ros/semantic_mapping.test): the
// down camera's frames of the Fig. 9 scene (robot 0.6 m in, its left foot swung into view, the
// right sole loaded) go into the real segmentation node, whose labelled clouds feed the real
// mapping node. Its terrain cloud is in the map frame with a current stamp; the sponge ahead is
// terrain at its height and label; no terrain point lies on the robot (the swung foot is never
// terrain, the loaded sole's ground is); then the sponge is taken away and its cells are cleared
// down to the floor.
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace {

namespace sl = safe_locomotion;
const char* kCamera = "camera_down_optical_frame";
std::string package_root = ".";

struct Scene {
  sl::sim::CameraFrame frame;
  Eigen::Isometry3d left_foot, left_sole, right_sole;
};

// The down camera's frame with the left foot swung forward, robot 0.6 m into the Fig. 9 scene;
// `with_sponge` false takes the sponge away.
Scene render(bool with_sponge) {
  sl::scenario::Scenario scene = sl::scenario::loadScenario(package_root + "/config/worlds/fig9.yaml");
  scene.robot_start.x = 0.6;
  if (!with_sponge) {
    scene.objects.erase(std::remove_if(scene.objects.begin(), scene.objects.end(),
                                       [](const sl::scenario::Object& o) { return o.material == "sponge"; }),
                        scene.objects.end());
  }
  sl::sim::SimConfig config;
  config.cameras_enabled = false;
  sl::sim::Simulator sim(sl::sim::RobotModel::fromFile(package_root + "/urdf/chidori.urdf"), config, scene);
  sim.setBaseFixed(true);
  sim.setJointReference("l_hip_pitch_joint", -1.2);
  sim.setJointReference("l_knee_joint", 1.4);
  sim.setJointReference("l_ankle_pitch_joint", -0.2);
  sim.run(0.5);
  sim.renderCamera(0);
  return {sim.cameraFrame(0), sim.linkPose("l_foot"), sim.linkPose("l_sole"), sim.linkPose("r_sole")};
}

struct Terrain {
  struct Point {
    float x, y, z;
    std::uint32_t label;
  };
  std::mutex mutex;
  sensor_msgs::PointCloud2::ConstPtr msg;
  std::vector<Point> points;
  int received{0};
  void receive(const sensor_msgs::PointCloud2::ConstPtr& m) {
    std::vector<Point> p;
    sensor_msgs::PointCloud2ConstIterator<float> x(*m, "x"), y(*m, "y"), z(*m, "z");
    sensor_msgs::PointCloud2ConstIterator<std::uint32_t> label(*m, "label");
    for (; x != x.end(); ++x, ++y, ++z, ++label) p.push_back({*x, *y, *z, *label});
    std::lock_guard<std::mutex> lock(mutex);
    msg = m;
    points = std::move(p);
    ++received;
  }
  // The terrain point of the cell holding (x, y), if any (cells are 0.02 m).
  bool at(double x, double y, Point* out) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const Point& p : points) {
      if (std::abs(p.x - x) <= 0.01 && std::abs(p.y - y) <= 0.01) {
        *out = p;
        return true;
      }
    }
    return false;
  }
};

class Feeder {
 public:
  explicit Feeder(ros::NodeHandle& nh)
      : rgb_(nh.advertise<sensor_msgs::Image>("/camera_down/rgb/image_raw", 2)),
        depth_(nh.advertise<sensor_msgs::Image>("/camera_down/depth/image_raw", 2)),
        info_(nh.advertise<sensor_msgs::CameraInfo>("/camera_down/rgb/camera_info", 2)),
        left_(nh.advertise<geometry_msgs::WrenchStamped>("/lfsensor", 2)),
        right_(nh.advertise<geometry_msgs::WrenchStamped>("/rfsensor", 2)) {}

  // Publishes `scene`'s frame (and the soles' forces: left swinging, right loaded) until `done`.
  bool feed(const Scene& scene, const std::function<bool()>& done, double timeout) {
    const sl::sim::CameraFrame& f = scene.frame;
    const int w = f.intrinsics.width, h = f.intrinsics.height;
    sensor_msgs::Image rgb;
    rgb.header.frame_id = kCamera;
    rgb.width = w, rgb.height = h, rgb.encoding = sensor_msgs::image_encodings::RGB8, rgb.step = 3 * w;
    rgb.data = f.rgb;
    sensor_msgs::Image depth;
    depth.header.frame_id = kCamera;
    depth.width = w, depth.height = h, depth.encoding = sensor_msgs::image_encodings::TYPE_32FC1, depth.step = 4 * w;
    depth.data.resize(4u * w * h);
    std::memcpy(depth.data.data(), f.depth.data(), depth.data.size());
    sensor_msgs::CameraInfo info;
    info.header.frame_id = kCamera;
    info.width = w, info.height = h;
    info.K = {f.intrinsics.fx, 0, f.intrinsics.cx, 0, f.intrinsics.fy, f.intrinsics.cy, 0, 0, 1};
    geometry_msgs::WrenchStamped left, right;
    left.header.frame_id = "l_sole";
    right.header.frame_id = "r_sole";
    right.wrench.force.z = 650.0;  // the whole robot on the right sole
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < deadline) {
      if (done()) return true;
      const ros::Time stamp = ros::Time::now();
      rgb.header.stamp = depth.header.stamp = info.header.stamp = left.header.stamp = right.header.stamp = stamp;
      left_.publish(left);
      right_.publish(right);
      info_.publish(info);
      rgb_.publish(rgb);
      depth_.publish(depth);
      ros::WallDuration(0.25).sleep();
    }
    return done();
  }

 private:
  ros::Publisher rgb_, depth_, info_, left_, right_;
};

geometry_msgs::TransformStamped transform(const Eigen::Isometry3d& pose, const std::string& child) {
  geometry_msgs::TransformStamped t = tf2::eigenToTransform(pose);
  t.header.frame_id = "map";
  t.header.stamp = ros::Time::now();
  t.child_frame_id = child;
  return t;
}

TEST(SemanticMappingNode, TerrainFromTheCamerasWithoutTheRobotAndAVanishedFootholdCleared) {
  ros::NodeHandle nh;
  const Scene with = render(true), without = render(false);
  ASSERT_TRUE(with.frame.world_from_optical.isApprox(without.frame.world_from_optical, 1e-6));
  ASSERT_GT(with.left_foot.translation().z(), 0.1) << "the left foot is swung up";

  tf2_ros::StaticTransformBroadcaster tf;
  tf.sendTransform(std::vector<geometry_msgs::TransformStamped>{
      transform(with.frame.world_from_optical, kCamera), transform(with.left_sole, "l_sole"),
      transform(with.right_sole, "r_sole")});

  std::vector<std::string> names;
  ASSERT_TRUE(nh.getParam("/semantic_mapping/class_names", names));
  const auto index = [&](const char* name) {
    return static_cast<std::uint32_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  Terrain terrain;
  ros::Subscriber sub = nh.subscribe("/semantic_mapping/terrain_cloud", 2, &Terrain::receive, &terrain);
  Feeder feeder(nh);

  // The sponge ahead (x 1.2-1.85 m, top 0.06 m) becomes terrain.
  const double probe_x = 1.3, probe_y = 0.0;
  Terrain::Point p{};
  const bool seen = feeder.feed(
      with, [&] { return terrain.at(probe_x, probe_y, &p) && std::abs(p.z - 0.06f) < 0.01f && p.label == index("sponge"); },
      60.0);
  ASSERT_TRUE(seen) << "no sponge in the terrain within 60 s (" << terrain.received << " terrain clouds)";
  sensor_msgs::PointCloud2::ConstPtr msg;
  std::vector<Terrain::Point> points;
  {
    std::lock_guard<std::mutex> lock(terrain.mutex);
    msg = terrain.msg;
    points = terrain.points;
  }
  EXPECT_EQ(msg->header.frame_id, "map");
  EXPECT_GT(msg->header.stamp.toSec(), 0.0);
  EXPECT_LT(std::abs((ros::Time::now() - msg->header.stamp).toSec()), 5.0) << "a current stamp";
  EXPECT_EQ(msg->height, 1u);
  EXPECT_EQ(msg->width, points.size());
  ASSERT_GT(points.size(), 1000u);

  // No terrain point on the robot: nothing labelled robot, nothing at the swung foot's height
  // anywhere under it, and the loaded right sole's ground is terrain at the sole's height.
  const Eigen::Vector3d foot = with.left_foot.translation();
  int under_foot = 0;
  for (const Terrain::Point& q : points) {
    ASSERT_NE(q.label, index("robot"));
    if (std::hypot(q.x - foot.x(), q.y - foot.y()) < 0.15) {
      ++under_foot;
      EXPECT_LT(q.z, 0.03f) << "a terrain point at (" << q.x << ", " << q.y << ") is " << q.z << " m high: the foot";
    }
  }
  std::printf("terrain: %zu points, %d under the swung foot (at z %.3f m)\n", points.size(), under_foot, foot.z());
  ASSERT_TRUE(terrain.at(with.right_sole.translation().x(), with.right_sole.translation().y(), &p))
      << "the loaded sole's ground is support";
  EXPECT_NEAR(p.z, with.right_sole.translation().z(), 0.01);
  if (terrain.at(with.left_sole.translation().x(), with.left_sole.translation().y(), &p)) {
    EXPECT_LT(p.z, 0.03f) << "the swinging sole marks nothing in the air";
  }

  // The sponge is taken away: its cells go down to the floor.
  const bool cleared = feeder.feed(
      without, [&] { return terrain.at(probe_x, probe_y, &p) && std::abs(p.z) < 0.01f && p.label == index("floor"); },
      60.0);
  EXPECT_TRUE(cleared) << "the vanished sponge is still terrain after 60 s: z " << p.z << ", label " << p.label;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_semantic_mapping_node");
  if (argc > 1) package_root = argv[1];
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
