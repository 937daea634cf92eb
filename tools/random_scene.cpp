// Layouts follow the paper's scenes: footholds of a few centimetres inside a band or a scatter of
// debris, planks leaning in it, seen by the robot's down or front camera at a random stance.
#include "random_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace safe_locomotion::tools {
namespace {

constexpr double kPi = 3.14159265358979323846;

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  /// Uniform in [lo, hi] on either side of zero (a shift away from the nominal value).
  double eitherSide(double lo, double hi) { return (chance(0.5) ? 1.0 : -1.0) * uniform(lo, hi); }

 private:
  std::mt19937_64 rng_;
};

Eigen::Isometry3d poseOf(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return p;
}

sim::ScenePrimitive box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, int material) {
  sim::ScenePrimitive p;
  p.shape = scenario::Shape::kBox;
  p.size = size;
  p.pose = pose;
  p.material = material;
  return p;
}

// Appearance jitter: nominal look within the training ranges, or outside them when shifted.
scenario::Material jittered(scenario::Material m, bool shifted, Draw& draw) {
  scenario::Appearance& a = m.appearance;
  for (int c = 0; c < 3; ++c) {
    const double j = shifted ? draw.eitherSide(0.10, 0.16) : draw.uniform(-0.07, 0.07);
    a.color[c] = std::clamp(a.color[c] * (1.0 + j), 0.0, 1.0);
  }
  a.texture_scale *= shifted ? (draw.chance(0.5) ? draw.uniform(0.55, 0.7) : draw.uniform(1.45, 1.8))
                             : draw.uniform(0.8, 1.25);
  a.texture_contrast = std::clamp(a.texture_contrast * draw.uniform(0.8, 1.2), 0.0, 1.0);
  return m;
}

// Legs in a random stance: soles flat (ankle = -(hip + knee)); in a third of the scenes one leg
// swings far forward and up, into the down camera's view (the lower sole stays on the floor).
Eigen::VectorXd randomPosture(const sim::RobotModel& robot, Draw& draw) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot.dofNames().size()));
  auto set = [&](const std::string& joint, double value) {
    const int i = robot.dofIndex(joint);
    if (i >= 0) q[i] = value;
  };
  const double knee = draw.uniform(0.3, 1.0);
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const double k = knee + draw.uniform(-0.1, 0.3);
    const double hip = -0.5 * k + draw.uniform(-0.25, 0.25);
    set(s + "_hip_pitch_joint", hip);
    set(s + "_knee_joint", k);
    set(s + "_ankle_pitch_joint", -(hip + k));
    set(s + "_hip_roll_joint", draw.uniform(-0.06, 0.06));
    set(s + "_hip_yaw_joint", draw.uniform(-0.15, 0.15));
  }
  if (draw.chance(0.35)) {
    const std::string s = draw.chance(0.5) ? "l" : "r";
    const double hip = draw.uniform(-1.4, -0.6);
    const double k = draw.uniform(0.6, 1.6);
    set(s + "_hip_pitch_joint", hip);
    set(s + "_knee_joint", k);
    set(s + "_ankle_pitch_joint", -(hip + k) + draw.uniform(-0.25, 0.25));
  }
  return q;
}

}  // namespace

const std::vector<std::string>& datasetClasses() {
  static const std::vector<std::string> classes{"floor", "metal_frame", "board", "sponge", "debris", "robot", "unknown"};
  return classes;
}

RandomScene randomScene(std::uint64_t seed, bool shifted, const std::map<std::string, scenario::Material>& materials,
                        const sim::RobotModel& robot, const sim::CameraConfig& camera_template) {
  Draw draw(seed * 0x9E3779B97F4A7C15ULL + 12345);
  RandomScene out;
  sim::SceneView& view = out.view;
  std::map<std::string, int> index;
  for (std::size_t c = 0; c < 5; ++c) {
    const std::string& name = datasetClasses()[c];
    const auto it = materials.find(name);
    if (it == materials.end()) throw std::invalid_argument("randomScene: no material '" + name + "'");
    index[name] = static_cast<int>(view.materials.size());
    view.materials.push_back(jittered(it->second, shifted, draw));
  }
  view.floor_material = index["floor"];
  view.floor_height = 0.0;
  // The floor ends somewhere ahead or to a side now and then, so the model sees "unknown".
  view.floor_min = {-draw.uniform(1.0, 4.0), -draw.uniform(1.0, 4.0)};
  view.floor_max = {draw.uniform(1.2, 5.0), draw.uniform(1.0, 4.0)};

  // Lighting: the shifted split is darker or brighter and more grazing than any training scene.
  const double elevation = shifted ? draw.uniform(0.35, 0.6) : draw.uniform(0.75, 1.5);
  const double azimuth = draw.uniform(-kPi, kPi);
  view.lighting.direction = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                             std::sin(elevation)};
  view.lighting.ambient = shifted ? (draw.chance(0.5) ? draw.uniform(0.18, 0.24) : draw.uniform(0.48, 0.55))
                                  : draw.uniform(0.27, 0.44);
  view.lighting.diffuse = draw.uniform(0.5, 0.75);

  // Footholds ahead of the robot; a debris band across the view, or a scatter.
  const bool band = draw.chance(0.6);
  const double band_near = draw.uniform(0.25, 1.3);
  const double band_depth = draw.uniform(0.5, 1.0);
  std::vector<Eigen::Vector4d> foothold_boxes;  // x, y, half x, half y (axis-aligned bound) [m]
  const int footholds = draw.integer(1, 4);
  const char* foothold_materials[] = {"sponge", "metal_frame", "board"};
  for (int i = 0; i < footholds; ++i) {
    const std::string m = foothold_materials[draw.integer(0, 2)];
    const Eigen::Vector3d size(draw.uniform(0.25, 0.9), draw.uniform(0.2, 0.9), draw.uniform(0.015, 0.08));
    const double x = band ? band_near + 0.5 * band_depth + draw.uniform(-0.1, 0.1) : draw.uniform(0.3, 2.2);
    const double y = draw.uniform(-1.2, 1.2);
    const double yaw = draw.chance(0.6) ? draw.uniform(-0.15, 0.15) : draw.uniform(-kPi, kPi);
    view.primitives.push_back(box(size, poseOf(x, y, 0.5 * size.z(), 0, 0, yaw), index[m]));
    const double r = 0.5 * std::hypot(size.x(), size.y());
    foothold_boxes.push_back({x, y, r, r});
  }
  const int pieces = band ? draw.integer(40, 110) : draw.integer(5, 40);
  for (int i = 0; i < pieces; ++i) {
    const double x = band ? band_near + draw.uniform(0.0, band_depth) : draw.uniform(0.2, 3.0);
    const double y = draw.uniform(-1.8, 1.8);
    bool on_foothold = false;
    for (const Eigen::Vector4d& f : foothold_boxes) {
      on_foothold = on_foothold || (std::abs(x - f[0]) < 0.8 * f[2] && std::abs(y - f[1]) < 0.8 * f[3]);
    }
    if (on_foothold && draw.chance(0.85)) continue;  // mostly clear footholds, as the paper's scenes
    const Eigen::Vector3d size(draw.uniform(0.05, 0.11), draw.uniform(0.05, 0.11), draw.uniform(0.06, 0.3));
    view.primitives.push_back(box(size,
                                  poseOf(x, y, 0.5 * size.z() - 0.01, draw.uniform(-0.45, 0.45),
                                         draw.uniform(-0.45, 0.45), draw.uniform(-kPi, kPi)),
                                  index["debris"]));
  }
  const int planks = draw.integer(0, 2);
  for (int i = 0; i < planks; ++i) {
    const Eigen::Vector3d size(draw.uniform(0.2, 0.5), draw.uniform(0.15, 0.35), 0.02);
    const double pitch = draw.uniform(0.25, 0.8);
    const double z = 0.5 * size.x() * std::sin(pitch) + 0.01;
    view.primitives.push_back(box(size,
                                  poseOf(draw.uniform(0.4, 2.5), draw.uniform(-1.5, 1.5), z, 0, pitch,
                                         draw.uniform(-kPi, kPi)),
                                  index["board"]));
  }

  // The robot: a random stance with its lower sole on the floor, a small waist tilt.
  const Eigen::VectorXd q = randomPosture(robot, draw);
  const std::vector<Eigen::Isometry3d> in_root = robot.forwardKinematics(q);
  const Eigen::Isometry3d tilt = poseOf(0, 0, 0, draw.uniform(-0.04, 0.04), draw.uniform(-0.12, 0.12), 0);
  double lowest = 1e9;
  for (const char* sole : {"l_sole", "r_sole"}) {
    const int i = robot.linkIndex(sole);
    if (i >= 0) lowest = std::min(lowest, (tilt * in_root[i]).translation().z());
  }
  if (lowest > 1e8) lowest = -0.7;
  const Eigen::Isometry3d world_from_root = poseOf(0, 0, -lowest, 0, 0, 0) * tilt;
  std::vector<Eigen::Isometry3d> links;
  for (const Eigen::Isometry3d& l : in_root) links.push_back(world_from_root * l);
  sim::addRobotLinks(robot, links, view);

  const std::string frame = draw.chance(0.7) ? "camera_down_optical_frame" : "camera_front_optical_frame";
  const int camera_link = robot.linkIndex(frame);
  if (camera_link < 0) throw std::invalid_argument("randomScene: the robot has no frame '" + frame + "'");
  out.world_from_optical = links[camera_link];
  out.camera = camera_template;
  out.camera.rgb_noise = shifted ? draw.uniform(0.02, 0.05) : draw.uniform(0.0, 0.04);
  return out;
}

std::vector<std::uint8_t> classIndices(const std::vector<std::uint8_t>& labels, const sim::SceneView& view) {
  std::uint8_t of_label[256];
  const auto unknown = static_cast<std::uint8_t>(datasetClasses().size() - 1);
  std::fill(std::begin(of_label), std::end(of_label), unknown);
  for (const scenario::Material& m : view.materials) {
    for (std::size_t c = 0; c < datasetClasses().size(); ++c) {
      if (datasetClasses()[c] == m.name) of_label[m.label_id] = static_cast<std::uint8_t>(c);
    }
  }
  std::vector<std::uint8_t> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) out[i] = of_label[labels[i]];
  return out;
}

}  // namespace safe_locomotion::tools
