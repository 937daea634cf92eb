// The robot's own links as camera primitives: a real waist camera sees its feet and shins, so the
// simulated one does too, and labels them kRobotLabel for perception to keep out of the terrain.
#include "safe_locomotion/sim/camera.hpp"

#include <stdexcept>
#include <string>

namespace safe_locomotion::sim {
namespace {

// A dark grey plastic, plain: the robot's covers look alike on every link.
scenario::Material robotMaterial() {
  scenario::Material m;
  m.name = kRobotMaterialName;
  m.label_id = kRobotLabel;
  m.appearance.color = {0.22, 0.24, 0.27};
  m.appearance.texture = "plain";
  return m;
}

ScenePrimitive primitiveOf(const LinkGeometry& g, const Eigen::Isometry3d& world_from_link, int material) {
  ScenePrimitive p;
  p.pose = world_from_link * g.origin;
  p.material = material;
  switch (g.type) {
    case LinkGeometry::Type::kBox:
      p.shape = scenario::Shape::kBox;
      p.size = g.size;
      break;
    case LinkGeometry::Type::kCylinder:  // link: radius, -, length; scene: radius, radius, height
      p.shape = scenario::Shape::kCylinder;
      p.size = {g.size.x(), g.size.x(), g.size.z()};
      break;
    case LinkGeometry::Type::kSphere:
      p.shape = scenario::Shape::kSphere;
      p.size = Eigen::Vector3d::Constant(g.size.x());
      break;
  }
  return p;
}

}  // namespace

void addRobotLinks(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_poses, SceneView& view) {
  const std::vector<LinkInfo>& links = model.links();
  if (link_poses.size() != links.size()) {
    throw std::invalid_argument("addRobotLinks: " + std::to_string(link_poses.size()) + " poses for " +
                                std::to_string(links.size()) + " links");
  }
  const int material = static_cast<int>(view.materials.size());
  view.materials.push_back(robotMaterial());
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (const LinkGeometry& g : links[i].collisions) view.primitives.push_back(primitiveOf(g, link_poses[i], material));
  }
}

}  // namespace safe_locomotion::sim
