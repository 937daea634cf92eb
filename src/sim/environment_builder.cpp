// Floor, objects and per-material contact parameters of the ODE world.
#include "ode_world.hpp"

#include <cmath>

#include <algorithm>
#include <map>
#include <string>

namespace safe_locomotion::sim::detail {

void buildEnvironment(OdeWorld& world, const scenario::Scenario& scenario, const SimConfig& config) {
  const double h = config.time_step;
  const RobotConfig& rc = config.robot;
  // Materials: the floor and the objects must name known ones.
  std::map<std::string, int> material_index;
  for (const auto& [name, material] : scenario.materials) {
    material_index[name] = static_cast<int>(world.materials.size());
    world.materials.push_back(material);
  }
  const auto materialOf = [&](const std::string& name, const std::string& who) {
    const auto it = material_index.find(name);
    if (it == material_index.end()) {
      throw ConfigError("scenario '" + scenario.name + "': " + who + " has unknown material '" + name + "'");
    }
    return it->second;
  };
  const int sole_points = rc.sole.grid_x * rc.sole.grid_y;
  world.corner_points = (rc.sole.grid_x > 1 ? 2 : 1) * (rc.sole.grid_y > 1 ? 2 : 1);
  // RMS of the grid coordinates in [-1, 1] along each axis (3 points: sqrt(2/3)).
  const int grid[2] = {rc.sole.grid_x, rc.sole.grid_y};
  for (int axis = 0; axis < 2; ++axis) {
    double sum = 0.0;
    for (int i = 0; i < grid[axis]; ++i) {
      const double f = grid[axis] == 1 ? 0.0 : -1.0 + 2.0 * i / (grid[axis] - 1);
      sum += f * f;
    }
    world.corner_inset[axis] = grid[axis] == 1 ? 1.0 : std::sqrt(sum / grid[axis]);
  }
  for (const scenario::Material& m : world.materials) {
    if (!(m.stiffness > 0.0) || !(m.damping >= 0.0) || !(m.friction >= 0.0)) {
      throw ConfigError("material '" + m.name + "': need stiffness > 0, damping >= 0, friction >= 0");
    }
    const PointContact pc =
        solePointContact(m.stiffness, m.damping, rc.sole.rubber_stiffness, rc.sole.rubber_damping, sole_points);
    world.sole_soft.push_back(softConstraint(pc.stiffness, pc.damping, h));
    const PointContact corner = solePointContact(m.stiffness, m.damping, rc.sole.rubber_stiffness,
                                                 rc.sole.rubber_damping, world.corner_points);
    world.sole_soft_corners.push_back(softConstraint(corner.stiffness, corner.damping, h));
    world.sole_mu.push_back(m.friction);
  }

  // Floor: a slab whose top is the floor surface.
  {
    OdeWorld::EnvGeom floor;
    floor.material = materialOf(scenario.floor.material, "the floor");
    const double thickness = 1.0;
    floor.geom = dCreateBox(world.space, scenario.floor.size.x(), scenario.floor.size.y(), thickness);
    dGeomSetPosition(floor.geom, scenario.floor.center.x(), scenario.floor.center.y(),
                     scenario.floor.height - 0.5 * thickness);
    world.env.push_back(floor);
    world.env_names.push_back("floor");
  }
  for (const scenario::Object& object : scenario.objects) {
    OdeWorld::EnvGeom e;
    e.material = materialOf(object.material, "object '" + object.name + "'");
    dMass mass;
    switch (object.shape) {
      case scenario::Shape::kBox:
        e.geom = dCreateBox(world.space, object.size.x(), object.size.y(), object.size.z());
        dMassSetBoxTotal(&mass, std::max(object.mass, 1e-3), object.size.x(), object.size.y(), object.size.z());
        break;
      case scenario::Shape::kCylinder:
        e.geom = dCreateCylinder(world.space, object.size.x(), object.size.z());
        dMassSetCylinderTotal(&mass, std::max(object.mass, 1e-3), 3, object.size.x(), object.size.z());
        break;
      case scenario::Shape::kSphere:
        e.geom = dCreateSphere(world.space, object.size.x());
        dMassSetSphereTotal(&mass, std::max(object.mass, 1e-3), object.size.x());
        break;
    }
    if (!object.fixed) {
      if (!(object.mass > 0.0)) throw ConfigError("object '" + object.name + "': a free object needs mass > 0");
      e.body = dBodyCreate(world.world);
      dBodySetMass(e.body, &mass);
      setBodyPose(e.body, object.pose);
      dGeomSetBody(e.geom, e.body);
    } else {
      dMatrix3 r;
      toOde(object.pose.linear(), r);
      dGeomSetRotation(e.geom, r);
      const Eigen::Vector3d& p = object.pose.translation();
      dGeomSetPosition(e.geom, p.x(), p.y(), p.z());
    }
    world.env.push_back(e);
    world.env_names.push_back(object.name);
  }
  for (OdeWorld::EnvGeom& e : world.env) dGeomGetAABB(e.geom, e.aabb);
  world.free_env.clear();
  for (std::size_t i = 0; i < world.env.size(); ++i) {
    if (world.env[i].body) world.free_env.push_back(static_cast<int>(i));
  }
  world.sole_candidates.reserve(world.env.size());
}

}  // namespace safe_locomotion::sim::detail
