// Ray-cast RGBD camera: depth of known faces, labels of known objects, intrinsics, noise level,
// and the robot's cameras seeing the scenario where the URDF mounts them.
#include "safe_locomotion/sim/camera.hpp"
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace safe_locomotion::sim {
namespace {

// Optical frame at `position` looking straight down (z down), x along world x.
Eigen::Isometry3d lookingDown(const Eigen::Vector3d& position) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  t.translation() = position;
  return t;
}

// Exact geometry: no noise and no missing depth.
CameraConfig exactCamera() {
  CameraConfig c;
  c.name = "test";
  c.depth_noise = 0.0;
  c.rgb_noise = 0.0;
  c.depth_max_incidence = 0.0;
  c.depth_baseline = 0.0;
  c.depth_edge_jump = 0.0;
  return c;
}

scenario::Scenario sceneWithShapes() {
  scenario::Scenario s = test::flatScenario();
  s.materials["metal_frame"] = test::material("metal_frame", 1, 1e5, 1e3, 0.6, {0.7, 0.7, 0.75});
  s.materials["sponge"] = test::material("sponge", 3, 1e4, 1e2, 0.9, {0.9, 0.8, 0.1});
  s.materials["sponge"].appearance.texture = "noise";
  s.objects.push_back(test::box("frame", "metal_frame", {0.30, 0.20, 0.10}, {0.0, 0.0, 0.05}));
  scenario::Object cyl = test::box("drum", "sponge", {0.10, 0.0, 0.25}, {0.4, 0.3, 0.125});
  cyl.shape = scenario::Shape::kCylinder;
  s.objects.push_back(cyl);
  scenario::Object ball = test::box("ball", "sponge", {0.08, 0.0, 0.0}, {-0.4, -0.3, 0.08});
  ball.shape = scenario::Shape::kSphere;
  s.objects.push_back(ball);
  return s;
}

// Pixel where a world point projects.
std::pair<int, int> project(const CameraIntrinsics& k, const Eigen::Isometry3d& pose, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = pose.inverse() * p;
  return {static_cast<int>(std::lround(k.fx * c.x() / c.z() + k.cx)),
          static_cast<int>(std::lround(k.fy * c.y() / c.z() + k.cy))};
}

struct FaceCase {
  const char* name;
  Eigen::Vector3d point;  // a point on the top of the shape [m]
  double top;             // its height [m]
  std::uint8_t label;
};

std::ostream& operator<<(std::ostream& os, const FaceCase& c) { return os << c.name; }

class KnownFaces : public ::testing::TestWithParam<FaceCase> {};

TEST_P(KnownFaces, DepthWithin5mmAndLabelRight) {
  const FaceCase& c = GetParam();
  const RayCastCamera camera(exactCamera());
  const Eigen::Isometry3d pose = lookingDown({0.0, 0.0, 1.2});
  CameraFrame frame;
  camera.render(sceneViewOf(sceneWithShapes()), pose, 1, frame);
  const auto [u, v] = project(camera.intrinsics(), pose, c.point);
  ASSERT_TRUE(u >= 0 && u < frame.intrinsics.width && v >= 0 && v < frame.intrinsics.height) << c.name;
  const std::size_t i = static_cast<std::size_t>(v) * frame.intrinsics.width + u;
  EXPECT_NEAR(frame.depth[i], 1.2 - c.top, 0.005) << c.name << " at pixel " << u << "," << v;
  EXPECT_EQ(frame.label[i], c.label) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Shapes, KnownFaces,
                         ::testing::Values(FaceCase{"box_top", {0.05, 0.03, 0.10}, 0.10, 1},
                                           FaceCase{"cylinder_cap", {0.42, 0.28, 0.25}, 0.25, 3},
                                           FaceCase{"sphere_top", {-0.4, -0.3, 0.16}, 0.16, 3},
                                           FaceCase{"floor", {0.3, -0.3, 0.0}, 0.0, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

// Every pixel back-projects onto the surface its label names: floor pixels onto z = 0, box
// pixels onto the box; the box covers the pixels its outline should.
TEST(Camera, EveryPixelLiesOnItsLabelledSurface) {
  const RayCastCamera camera(exactCamera());
  Eigen::Isometry3d pose = lookingDown({0.1, 0.05, 1.0});
  pose.linear() = pose.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();  // oblique
  scenario::Scenario scene = test::flatScenario();
  scene.materials["metal_frame"] = test::material("metal_frame", 1, 1e5, 1e3, 0.6);
  scene.objects.push_back(test::box("frame", "metal_frame", {0.30, 0.20, 0.10}, {0.0, 0.0, 0.05}));
  scene.objects.back().pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CameraFrame frame;
  camera.render(sceneViewOf(scene), pose, 7, frame);
  const CameraIntrinsics& k = frame.intrinsics;
  const Eigen::Isometry3d box_inv = scene.objects.back().pose.inverse();
  int box_pixels = 0, floor_pixels = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const double z = frame.depth[i];
      ASSERT_TRUE(std::isfinite(z)) << "pixel " << u << "," << v << " should hit the floor or the box";
      const Eigen::Vector3d p = pose * Eigen::Vector3d((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
      if (frame.label[i] == 0) {
        ++floor_pixels;
        ASSERT_NEAR(p.z(), 0.0, 0.005) << "floor pixel " << u << "," << v;
      } else {
        ASSERT_EQ(frame.label[i], 1) << "pixel " << u << "," << v;
        ++box_pixels;
        const Eigen::Vector3d l = (box_inv * p).cwiseAbs();
        const Eigen::Vector3d e(0.15, 0.10, 0.05);
        ASSERT_TRUE((l.array() <= e.array() + 0.005).all())
            << "box pixel " << u << "," << v << " off the box: " << l.transpose();
        ASSERT_LT((e - l).minCoeff(), 0.005) << "box pixel " << u << "," << v << " not on a face";
      }
    }
  }
  EXPECT_GT(box_pixels, 1000);
  EXPECT_GT(floor_pixels, 10000);
}

TEST(Camera, IntrinsicsAndNoiseLevel) {
  CameraConfig config = exactCamera();
  config.depth_noise = 0.002;  // sigma at 1 m [m]
  const RayCastCamera camera(config);
  const CameraIntrinsics& k = camera.intrinsics();
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 256);
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.width / k.fx), config.horizontal_fov, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 159.5);
  // A flat floor 1 m below a downward camera: depth 1 m everywhere, noise std 2 mm.
  CameraFrame a, b;
  camera.render(sceneViewOf(test::flatScenario()), lookingDown({0, 0, 1.0}), 3, a);
  camera.render(sceneViewOf(test::flatScenario()), lookingDown({0, 0, 1.0}), 3, b);
  double sum = 0, sum2 = 0;
  for (float z : a.depth) {
    sum += z - 1.0;
    sum2 += (z - 1.0) * (z - 1.0);
  }
  const double n = static_cast<double>(a.depth.size());
  EXPECT_NEAR(sum / n, 0.0, 1e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.002, 0.0002);
  EXPECT_EQ(a.depth, b.depth) << "same seed, same noise";
  EXPECT_EQ(a.rgb, b.rgb);
  CameraFrame c;
  camera.render(sceneViewOf(test::flatScenario()), lookingDown({0, 0, 1.0}), 4, c);
  EXPECT_NE(a.depth, c.depth) << "another seed, other noise";
}

TEST(Camera, OutOfRangeIsNaNAndMissIsNoLabel) {
  CameraConfig config = exactCamera();
  config.max_range = 0.5;
  const RayCastCamera camera(config);
  CameraFrame frame;
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();  // optical z along world z: sees the sky
  up.translation() = Eigen::Vector3d(0, 0, 1.0);
  camera.render(sceneViewOf(test::flatScenario()), up, 1, frame);
  for (std::size_t i = 0; i < frame.depth.size(); ++i) {
    ASSERT_TRUE(std::isnan(frame.depth[i]));
    ASSERT_EQ(frame.label[i], kNoLabel);
  }
  camera.render(sceneViewOf(test::flatScenario()), lookingDown({0, 0, 1.0}), 1, frame);  // floor beyond 0.5 m
  for (std::size_t i = 0; i < frame.depth.size(); ++i) {
    ASSERT_TRUE(std::isnan(frame.depth[i]));
    ASSERT_EQ(frame.label[i], 0) << "the label is ground truth even beyond the depth range";
  }
}

// The shipped depth model loses depth where a structured-light camera does: beside a nearer edge
// on the projector's side (a band f b (1/z_near - 1/z_far) wide), on both pixels of an outline, and
// at grazing incidence; everywhere else it is the exact depth.
TEST(Camera, DepthIsMissingInTheShadowOnOutlinesAndAtGrazingIncidence) {
  CameraConfig config = exactCamera();
  const CameraConfig shipped;
  config.depth_max_incidence = shipped.depth_max_incidence;
  // The shadow and outline models are off by default (config/chidori_sim.yaml); their figures:
  config.depth_baseline = 0.075;
  config.depth_edge_jump = 0.05;
  const RayCastCamera camera(config);
  const CameraIntrinsics& k = camera.intrinsics();
  // A 0.3 m tall block under a camera 1.2 m up: its top at 0.9 m, the floor at 1.2 m.
  scenario::Scenario scene = test::flatScenario();
  scene.objects.push_back(test::box("block", "floor", {0.2, 0.2, 0.3}, {0.0, 0.0, 0.15}));
  CameraFrame frame;
  const Eigen::Isometry3d pose = lookingDown({0.0, 0.0, 1.2});
  camera.render(sceneViewOf(scene), pose, 1, frame);
  const int v = 128;
  const auto depth = [&](int u) { return frame.depth[static_cast<std::size_t>(v) * k.width + u]; };
  const double left = k.cx - k.fx * 0.1 / 0.9;   // the top's left outline [px]
  const double right = k.cx + k.fx * 0.1 / 0.9;
  const double shadow = k.fx * config.depth_baseline * (1.0 / 0.9 - 1.0 / 1.2);  // 5.8 px
  EXPECT_NEAR(depth(static_cast<int>(k.cx)), 0.9, 1e-3) << "the block's top";
  for (int u = static_cast<int>(std::ceil(left - shadow + 0.5)); u < left; ++u)
    EXPECT_TRUE(std::isnan(depth(u))) << "pixel " << u << " is in the projector's shadow";
  EXPECT_NEAR(depth(static_cast<int>(left - shadow - 2)), 1.2, 1e-3) << "floor left of the shadow";
  EXPECT_TRUE(std::isnan(depth(static_cast<int>(std::floor(right))))) << "the top's right outline";
  EXPECT_TRUE(std::isnan(depth(static_cast<int>(std::floor(right)) + 1))) << "the floor's pixel at that outline";
  EXPECT_NEAR(depth(static_cast<int>(right) + 3), 1.2, 1e-3) << "no shadow on the side away from the projector";

  // Looking along the floor: 82 deg at the image centre (missing), 57 deg at the bottom row (seen).
  Eigen::Isometry3d oblique = lookingDown({0.0, 0.0, 0.5});
  oblique.linear() = oblique.linear() * Eigen::AngleAxisd(1.43, Eigen::Vector3d::UnitX()).toRotationMatrix();
  camera.render(sceneViewOf(test::flatScenario()), oblique, 1, frame);
  const auto at = [&](int u, int row) { return frame.depth[static_cast<std::size_t>(row) * k.width + u]; };
  EXPECT_TRUE(std::isnan(at(160, 128))) << "grazing floor at the image centre";
  EXPECT_TRUE(std::isfinite(at(160, k.height - 1))) << "the floor at 57 deg";
  const RayCastCamera exact(exactCamera());
  exact.render(sceneViewOf(test::flatScenario()), oblique, 1, frame);
  EXPECT_NEAR(at(160, 128), 0.5 / std::cos(1.43 - std::atan(0.5 / k.fy)), 0.05) << "without the model: seen";
}

TEST(Camera, BadConfigurationIsRejected) {
  CameraConfig c = exactCamera();
  c.width = 0;
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
  c = exactCamera();
  c.horizontal_fov = std::nan("");
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
  c = exactCamera();
  c.max_range = c.min_range;
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
  c = exactCamera();
  c.depth_max_incidence = 2.0;
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
  c = exactCamera();
  c.depth_edge_jump = std::nan("");
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
  c = exactCamera();
  c.depth_baseline = std::nan("");
  EXPECT_THROW(RayCastCamera{c}, ConfigError);
}

// The robot's down camera sees a block placed in front of its feet, with the block's label, at the
// depth its URDF mount implies; the front camera sees farther.
TEST(Camera, RobotCamerasSeeTheScenario) {
  SimConfig config = test::quietConfig();
  for (CameraConfig& c : config.robot.cameras) c.depth_noise = 0.0;
  scenario::Scenario scene = test::flatScenario();
  scene.materials["sponge"] = test::material("sponge", 3, 1e4, 1e2, 0.9, {0.9, 0.8, 0.1});
  scene.objects.push_back(test::box("sponge_block", "sponge", {0.3, 0.4, 0.05}, {0.45, 0.0, 0.025}));
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, scene);
  ASSERT_EQ(sim.cameraCount(), 2u);
  sim.renderCamera(0);
  sim.renderCamera(1);
  const CameraFrame& down = sim.cameraFrame(0);
  const CameraFrame& front = sim.cameraFrame(1);
  EXPECT_EQ(down.world_from_optical.matrix(), sim.linkPose("camera_down_optical_frame").matrix());
  // The block's top centre, seen by the down camera.
  const auto [u, v] = project(down.intrinsics, down.world_from_optical, {0.45, 0.0, 0.05});
  ASSERT_TRUE(u >= 0 && u < down.intrinsics.width && v >= 0 && v < down.intrinsics.height);
  const std::size_t i = static_cast<std::size_t>(v) * down.intrinsics.width + u;
  EXPECT_EQ(down.label[i], 3);
  const double expected = (down.world_from_optical.inverse() * Eigen::Vector3d(0.45, 0.0, 0.05)).z();
  EXPECT_NEAR(down.depth[i], expected, 0.005);
  // Median depth: the front camera looks farther than the down camera.
  auto median = [](std::vector<float> d) {
    d.erase(std::remove_if(d.begin(), d.end(), [](float x) { return !std::isfinite(x); }), d.end());
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d.empty() ? 0.0f : d[d.size() / 2];
  };
  EXPECT_GT(median(front.depth), median(down.depth) + 0.5);
}

// The down camera sees the robot's own foot when it swings forward (waist welded to the world, the
// left hip forward): the pixel where the toe projects is labelled robot, no deeper than the toe, and the
// robot's pixels are a visible share of the image but never most of it.
TEST(Camera, RobotPixelsAreLabelledRobot) {
  SimConfig config = test::quietConfig();
  for (CameraConfig& c : config.robot.cameras) {
    c.depth_noise = 0.0;
    c.depth_max_incidence = c.depth_baseline = c.depth_edge_jump = 0.0;  // the toe's pixel is on an outline
  }
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
  sim.setBaseFixed(true);
  ASSERT_TRUE(sim.setJointReference("l_hip_pitch_joint", -1.2));
  ASSERT_TRUE(sim.setJointReference("l_knee_joint", 1.4));
  ASSERT_TRUE(sim.setJointReference("l_ankle_pitch_joint", -0.2));
  sim.run(0.5);
  sim.renderCamera(0);
  const CameraFrame& down = sim.cameraFrame(0);
  // Top of the left foot's cover near its toe: foot box 0.22 x 0.13 x 0.03 centred (0.02, 0, -0.045).
  const Eigen::Vector3d toe = sim.linkPose("l_foot") * Eigen::Vector3d(0.11, 0.0, -0.031);
  const auto [u, v] = project(down.intrinsics, down.world_from_optical, toe);
  ASSERT_TRUE(u >= 0 && u < down.intrinsics.width && v >= 0 && v < down.intrinsics.height)
      << "the left toe should be in the down camera's view, projects at " << u << "," << v;
  const std::size_t i = static_cast<std::size_t>(v) * down.intrinsics.width + u;
  EXPECT_EQ(down.label[i], kRobotLabel);
  // The toe or the shin in front of it: never anything behind the toe.
  EXPECT_LE(down.depth[i], (down.world_from_optical.inverse() * toe).z() + 0.005);
  EXPECT_GT(down.depth[i], 0.2);
  const auto robot_pixels = std::count(down.label.begin(), down.label.end(), kRobotLabel);
  EXPECT_GT(robot_pixels, 500);
  EXPECT_LT(robot_pixels, static_cast<long>(down.label.size() / 2));
  // A scenario may not take the cameras' reserved labels.
  scenario::Scenario bad = test::flatScenario();
  bad.materials["clash"] = test::material("clash", kRobotLabel, 1e5, 1e3, 0.6);
  EXPECT_THROW(sceneViewOf(bad), ConfigError);
}

// Frames rendered on the worker thread: they appear at the camera rate, stamped camera_latency
// earlier, posed where the camera was at that capture time, and two runs give the same images
// whatever the thread timing; with no latency they appear in the step, stamped then.
TEST(Camera, LatentFramesAreDeterministicAndStampedAtCapture) {
  struct Case {
    const char* name;
    double latency;   // [s]
    double stamp;     // expected stamp of the first frame [s]
  };
  for (const Case c : {Case{"in_step", 0.0, 0.1}, Case{"latency_50ms", 0.05, 0.05}, Case{"latency_capped", 0.5, 0.001}}) {
    SimConfig config = test::quietConfig();
    config.cameras_enabled = true;
    config.camera_latency = c.latency;
    scenario::Scenario scene = test::flatScenario();
    scene.materials["sponge"] = test::material("sponge", 3, 1e4, 1e2, 0.9, {0.9, 0.8, 0.1});
    scene.objects.push_back(test::box("sponge_block", "sponge", {0.3, 0.4, 0.05}, {0.45, 0.0, 0.025}));
    const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
    Simulator a(model, config, scene);
    Simulator b(model, config, scene);
    std::vector<Eigen::Isometry3d> camera_at;  // camera pose after every step of run a
    for (int i = 0; i < 100; ++i) {
      ASSERT_EQ(a.cameraFrame(0).sequence, 0u) << c.name << " step " << i;
      a.step();
      camera_at.push_back(a.linkPose("camera_down_optical_frame"));
    }
    b.run(0.1);
    for (std::size_t cam = 0; cam < a.cameraCount(); ++cam) {
      const CameraFrame& fa = a.cameraFrame(cam);
      const CameraFrame& fb = b.cameraFrame(cam);
      EXPECT_EQ(fa.sequence, 1u) << c.name << " camera " << cam << ": one frame at 10 Hz after 0.1 s";
      EXPECT_NEAR(fa.stamp, c.stamp, 1e-9) << c.name << " camera " << cam;
      EXPECT_EQ(fa.rgb, fb.rgb) << c.name << " camera " << cam;
      EXPECT_EQ(fa.label, fb.label) << c.name << " camera " << cam;
      ASSERT_EQ(fa.depth.size(), fb.depth.size()) << c.name;
      EXPECT_EQ(0, std::memcmp(fa.depth.data(), fb.depth.data(), fa.depth.size() * sizeof(float))) << c.name;
    }
    const auto capture_step = static_cast<std::size_t>(std::llround(c.stamp / config.time_step)) - 1;
    EXPECT_TRUE(a.cameraFrame(0).world_from_optical.isApprox(camera_at[capture_step], 1e-12)) << c.name;
    EXPECT_GT(a.cameraSeconds(), 0.0) << c.name;
  }
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
