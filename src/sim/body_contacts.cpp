// Whole-body contact: the collision primitives of every robot link (urdf/chidori.urdf) against the
// environment, and the two legs against each other. The soles keep their grid of points
// (contact_generation.cpp); the foot plate's box starts foot_clearance above the sole plane and
// ignores what its own sole points touch, so it only adds the foot's sides and top (a toe against a
// riser). Spring-damper contacts like the soles', from body_contact_stiffness/damping in series with
// the material's, shared by the points of one primitive pair.
#include "ode_world.hpp"

#include <algorithm>
#include <set>

namespace safe_locomotion::sim::detail {
namespace {

bool overlaps(const double* p, const double* q) {
  return !(p[1] < q[0] || q[1] < p[0] || p[3] < q[2] || q[3] < p[2] || p[5] < q[4] || q[5] < p[4]);
}

dGeomID createGeom(dSpaceID space, const LinkGeometry& g) {
  switch (g.type) {
    case LinkGeometry::Type::kBox:
      return dCreateBox(space, g.size.x(), g.size.y(), g.size.z());
    case LinkGeometry::Type::kCylinder:
      return dCreateCylinder(space, g.size.x(), g.size.z());
    case LinkGeometry::Type::kSphere:
      return dCreateSphere(space, g.size.x());
  }
  return nullptr;
}

void setGeomPose(dGeomID geom, const Eigen::Isometry3d& pose) {
  dMatrix3 r;
  toOde(pose.linear(), r);
  dGeomSetRotation(geom, r);
  dGeomSetPosition(geom, pose.translation().x(), pose.translation().y(), pose.translation().z());
}

}  // namespace

void buildBodyGeoms(OdeWorld& world, const RobotModel& model, const SimConfig& config) {
  world.body_geoms.clear();
  world.self_pairs.clear();
  world.sole_touched_env.assign(world.sensors.size(), {});
  world.body_feedback.assign(256, dJointFeedback{});
  world.body_joints.reserve(world.body_feedback.size());
  if (!config.body_contacts) return;
  const std::vector<LinkInfo>& links = model.links();
  const std::vector<JointInfo>& joints = model.joints();
  // A link belongs to a leg when it is above that leg's sole and above no other sole.
  std::vector<std::set<int>> chain(world.sensors.size());
  for (std::size_t s = 0; s < world.sensors.size(); ++s) {
    for (int link = model.linkIndex(config.robot.force_sensors[s].sole_frame); link >= 0;) {
      chain[s].insert(link);
      const int j = links[static_cast<std::size_t>(link)].parent_joint;
      link = j < 0 ? -1 : joints[static_cast<std::size_t>(j)].parent_link;
    }
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    int leg = -1, legs = 0, foot = -1;
    for (std::size_t s = 0; s < chain.size(); ++s) {
      if (chain[s].count(static_cast<int>(i))) leg = static_cast<int>(s), ++legs;
      if (world.link_group[i] == world.sensors[s].below_group) foot = static_cast<int>(s);
    }
    if (legs != 1) leg = -1;
    for (LinkGeometry g : links[i].collisions) {
      if (foot >= 0) {
        // The foot plate above its sole grid: only a box, its bottom raised by foot_clearance.
        if (g.type != LinkGeometry::Type::kBox || g.size.z() <= config.foot_clearance) continue;
        g.size.z() -= config.foot_clearance;
        g.origin.translation() += g.origin.linear().col(2) * (0.5 * config.foot_clearance);
      }
      OdeWorld::BodyGeom b;
      b.geom = createGeom(world.space, g);
      b.link = static_cast<int>(i);
      b.group = world.link_group[i];
      b.placed = world.mid_links.count(static_cast<int>(i)) > 0;
      b.in_link = g.origin;
      b.leg = leg;
      b.foot = foot;
      if (b.placed) {
        setGeomPose(b.geom, world.linkPose(b.link) * b.in_link);
      } else {
        dGeomSetBody(b.geom, world.bodies[static_cast<std::size_t>(b.group)]);
        // Offset in the body frame: the body sits at its group's COM, axes of the group's root link.
        Eigen::Isometry3d in_body = world.link_in_group[i] * g.origin;
        in_body.translation() -= world.group_com[static_cast<std::size_t>(b.group)];
        dMatrix3 r;
        toOde(in_body.linear(), r);
        dGeomSetOffsetRotation(b.geom, r);
        dGeomSetOffsetPosition(b.geom, in_body.translation().x(), in_body.translation().y(), in_body.translation().z());
      }
      world.body_geoms.push_back(b);
    }
  }
  if (!config.self_collision) return;
  for (std::size_t a = 0; a < world.body_geoms.size(); ++a) {
    for (std::size_t b = a + 1; b < world.body_geoms.size(); ++b) {
      const int la = world.body_geoms[a].leg, lb = world.body_geoms[b].leg;
      if (la >= 0 && lb >= 0 && la != lb) world.self_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
    }
  }
}

void generateBodyContacts(OdeWorld& world, const SimConfig& config) {
  world.body_joints.clear();
  if (world.body_geoms.empty()) return;
  const double h = config.time_step;
  // The robot's bounding box first: only the environment geoms inside it are tested per primitive.
  double robot[6] = {dInfinity, -dInfinity, dInfinity, -dInfinity, dInfinity, -dInfinity};
  for (OdeWorld::BodyGeom& b : world.body_geoms) {
    if (b.placed) setGeomPose(b.geom, world.linkPose(b.link) * b.in_link);
    dGeomGetAABB(b.geom, b.aabb);
    for (int k = 0; k < 3; ++k) {
      robot[2 * k] = std::min(robot[2 * k], b.aabb[2 * k]);
      robot[2 * k + 1] = std::max(robot[2 * k + 1], b.aabb[2 * k + 1]);
    }
  }
  world.body_candidates.clear();
  for (std::size_t i = 0; i < world.env.size(); ++i) {
    if (!world.env[i].collapsed && overlaps(robot, world.env[i].aabb)) world.body_candidates.push_back(static_cast<int>(i));
  }
  constexpr int kMaxPoints = 4;
  dContact contact[kMaxPoints];
  const auto add = [&](int geom, int env, int other, int n, double kp, double kd, double mu) {
    const SoftConstraint soft = softConstraint(kp / n, kd / n, h);
    dBodyID own = world.bodies[static_cast<std::size_t>(world.body_geoms[static_cast<std::size_t>(geom)].group)];
    dBodyID them = other >= 0 ? world.bodies[static_cast<std::size_t>(world.body_geoms[static_cast<std::size_t>(other)].group)]
                              : world.env[static_cast<std::size_t>(env)].body;
    for (int i = 0; i < n; ++i) {
      dContact& c = contact[i];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = mu;
      c.surface.soft_erp = soft.erp;
      c.surface.soft_cfm = soft.cfm;
      // The joint's bodies in the order of the contact's geoms (a middle link's geom has no body of
      // its own: it acts on its group's).
      const bool own_first = c.geom.g1 == world.body_geoms[static_cast<std::size_t>(geom)].geom;
      dJointID j = dJointCreateContact(world.world, world.contacts, &c);
      if (own_first) {
        dJointAttach(j, own, them);
      } else {
        dJointAttach(j, them, own);
      }
      OdeWorld::BodyContactJoint record;
      record.own_first = own_first || them == nullptr;  // ODE puts a lone body first
      record.geom = geom;
      record.env = env;
      record.other = other;
      record.position = toEigen3(c.geom.pos);
      if (world.body_joints.size() < world.body_feedback.size()) {
        record.feedback = static_cast<int>(world.body_joints.size());
        dJointSetFeedback(j, &world.body_feedback[world.body_joints.size()]);
      }
      world.body_joints.push_back(record);
    }
  };
  for (std::size_t g = 0; g < world.body_geoms.size(); ++g) {
    const OdeWorld::BodyGeom& b = world.body_geoms[g];
    for (const int e : world.body_candidates) {
      const OdeWorld::EnvGeom& env = world.env[static_cast<std::size_t>(e)];
      if (!overlaps(b.aabb, env.aabb)) continue;
      // What the foot's own sole points stand on is theirs to carry (a sole sunk into a sponge).
      if (b.foot >= 0) {
        const std::vector<int>& touched = world.sole_touched_env[static_cast<std::size_t>(b.foot)];
        if (std::find(touched.begin(), touched.end(), e) != touched.end()) continue;
      }
      const int n = dCollide(b.geom, env.geom, kMaxPoints, &contact[0].geom, sizeof(dContact));
      if (n == 0) continue;
      const scenario::Material& m = world.materials[static_cast<std::size_t>(env.material)];
      const double kd = m.damping > 0.0 ? series(m.damping, config.body_contact_damping) : 0.0;
      add(static_cast<int>(g), e, -1, n, series(m.stiffness, config.body_contact_stiffness), kd,
          std::min(m.friction, config.body_contact_friction));
    }
  }
  for (const auto& [a, b] : world.self_pairs) {
    const OdeWorld::BodyGeom& ga = world.body_geoms[static_cast<std::size_t>(a)];
    const OdeWorld::BodyGeom& gb = world.body_geoms[static_cast<std::size_t>(b)];
    if (!overlaps(ga.aabb, gb.aabb)) continue;
    const int n = dCollide(ga.geom, gb.geom, kMaxPoints, &contact[0].geom, sizeof(dContact));
    if (n == 0) continue;
    add(a, -1, b, n, 0.5 * config.body_contact_stiffness, 0.5 * config.body_contact_damping, config.body_contact_friction);
  }
}

void readBodyContacts(const OdeWorld& world, const RobotModel& model, std::vector<BodyContact>& contacts) {
  contacts.clear();
  for (const OdeWorld::BodyContactJoint& j : world.body_joints) {
    const std::string& link = model.links()[static_cast<std::size_t>(world.body_geoms[static_cast<std::size_t>(j.geom)].link)].name;
    const std::string& object =
        j.other >= 0 ? model.links()[static_cast<std::size_t>(world.body_geoms[static_cast<std::size_t>(j.other)].link)].name
                     : world.env_names[static_cast<std::size_t>(j.env)];
    auto it = std::find_if(contacts.begin(), contacts.end(),
                           [&](const BodyContact& c) { return c.link == link && c.object == object; });
    if (it == contacts.end()) {
      contacts.push_back(BodyContact{link, object, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0});
      it = contacts.end() - 1;
    }
    if (j.feedback >= 0) {
      const dJointFeedback& fb = world.body_feedback[static_cast<std::size_t>(j.feedback)];
      it->force += toEigen3(j.own_first ? fb.f1 : fb.f2);
    }
    it->position = (it->position * it->points + j.position) / (it->points + 1);
    ++it->points;
  }
}

}  // namespace safe_locomotion::sim::detail
