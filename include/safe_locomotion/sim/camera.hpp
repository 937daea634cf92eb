// Simulated RGBD camera: analytic ray casting against the scene's floor and primitives, producing
// depth, RGB with per-material appearance and a ground-truth label image. ROS-free, no display.
#pragma once

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/robot_model.hpp"
#include "safe_locomotion/sim/sim_config.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace safe_locomotion::sim {

/// Pinhole intrinsics of an undistorted camera (REP 103 optical frame: z forward, x right, y down).
struct CameraIntrinsics {
  int width{0};    ///< [px]
  int height{0};   ///< [px]
  double fx{0.0};  ///< [px]
  double fy{0.0};  ///< [px]
  double cx{0.0};  ///< [px]
  double cy{0.0};  ///< [px]
};

/// Intrinsics from resolution and horizontal field of view (square pixels, centred principal point).
CameraIntrinsics intrinsicsFrom(const CameraConfig& config);

/// Label of pixels that hit nothing.
constexpr std::uint8_t kNoLabel = 255;
/// Label of pixels that see the robot's own links (never a scenario label_id: those are < 254).
constexpr std::uint8_t kRobotLabel = 254;
/// Name of the material the robot's links are drawn with.
inline constexpr const char* kRobotMaterialName = "robot";

/// One rendered frame. Images are row-major, `width * height` pixels.
struct CameraFrame {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d world_from_optical{Eigen::Isometry3d::Identity()};  ///< camera pose at capture [m]
  double stamp{0.0};                  ///< simulated time of capture [s]
  std::uint64_t sequence{0};          ///< frames rendered so far by this camera
  std::vector<float> depth;           ///< z in the optical frame [m]; NaN where no valid return (REP 118)
  std::vector<std::uint8_t> rgb;      ///< 3 bytes per pixel, R G B
  std::vector<std::uint8_t> label;    ///< material label_id per pixel; kNoLabel for no hit
};

/// A shape of the scene as the camera sees it.
struct ScenePrimitive {
  scenario::Shape shape{scenario::Shape::kBox};
  Eigen::Vector3d size{0.1, 0.1, 0.1};  ///< as scenario::Object::size [m]
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< centre in the world [m]
  int material{0};                      ///< index into SceneView::materials
};

/// Lambert shading of every surface: brightness = ambient + diffuse * max(0, n . direction).
struct Lighting {
  Eigen::Vector3d direction{0.3, 0.2, 1.0};  ///< towards the light, world frame (normalized on use)
  double ambient{0.35};                      ///< [0, 1]
  double diffuse{0.65};                      ///< [0, 1]
};

/// What the cameras see: a bounded floor rectangle and primitives.
struct SceneView {
  double floor_height{0.0};                        ///< [m]
  Eigen::Vector2d floor_min{-5.0, -5.0};           ///< [m]
  Eigen::Vector2d floor_max{5.0, 5.0};             ///< [m]
  int floor_material{0};                           ///< index into materials
  std::vector<scenario::Material> materials;
  std::vector<ScenePrimitive> primitives;
  Lighting lighting;
};

/// Scene view of a scenario with every object at its file pose.
SceneView sceneViewOf(const scenario::Scenario& scenario);

/// Appends the collision primitives of every link of `model` at `link_poses` (world frame,
/// RobotModel::links() order) [m] to `view`, drawn in a "robot" material labelled kRobotLabel, so
/// the cameras see the robot's own body. Throws std::invalid_argument on a size mismatch.
void addRobotLinks(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_poses, SceneView& view);

/// Renders frames; ray directions are precomputed per pixel column and row.
class RayCastCamera {
 public:
  /// Throws ConfigError on a non-positive size, field of view or range.
  explicit RayCastCamera(const CameraConfig& config);

  const CameraConfig& config() const { return config_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  /// Renders `scene` from `world_from_optical` into `frame` (resized as needed); noise is a pure
  /// function of `noise_seed` and the pixel, so equal seeds give equal frames. Uses per-camera
  /// scratch buffers: one render at a time per camera.
  void render(const SceneView& scene, const Eigen::Isometry3d& world_from_optical, std::uint64_t noise_seed,
              CameraFrame& frame) const;

 private:
  CameraConfig config_;
  CameraIntrinsics intrinsics_;
  std::vector<double> ray_x_;  ///< (u - cx) / fx per column
  std::vector<double> ray_y_;  ///< (v - cy) / fy per row
  // Scratch buffers reused between frames (no allocation per frame).
  mutable std::vector<double> t_hit_;
  mutable std::vector<int> hit_material_;
  mutable std::vector<int> hit_primitive_;
  mutable std::vector<Eigen::Vector3f> hit_normal_;
  mutable std::vector<std::uint8_t> depth_missing_;  ///< 1: a hit the camera returns no depth for
};

}  // namespace safe_locomotion::sim
