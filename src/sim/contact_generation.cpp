// Contact generation of one step: a fixed grid of sole points against the environment (per
// material ERP/CFM from the series stiffness), and free objects against everything else.
#include "ode_world.hpp"

#include <algorithm>

namespace safe_locomotion::sim::detail {

void generateContacts(OdeWorld& world, const SimConfig& config) {
  const double h = config.time_step;
  // Contacts: each sole point against the environment, then free objects against the rest.
  const int max_contacts = 8;
  dContact contact[max_contacts];
  for (OdeWorld::EnvGeom& e : world.env) {
    if (e.body) dGeomGetAABB(e.geom, e.aabb);
  }
  const double r = config.robot.sole.point_radius;
  for (std::size_t s = 0; s < world.sensors.size(); ++s) {
    int touching = 0;
    for (dGeomID point : world.sensors[s].points) {
      const dReal* p = dGeomGetPosition(point);
      bool touched = false;
      for (const OdeWorld::EnvGeom& e : world.env) {
        if (p[0] + r < e.aabb[0] || p[0] - r > e.aabb[1] || p[1] + r < e.aabb[2] || p[1] - r > e.aabb[3] ||
            p[2] + r < e.aabb[4] || p[2] - r > e.aabb[5]) {
          continue;
        }
        if (dCollide(point, e.geom, 1, &contact[0].geom, sizeof(dContact)) == 0) continue;
        const SoftConstraint& soft = world.sole_soft[e.material];
        contact[0].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        contact[0].surface.mu = world.sole_mu[e.material];
        contact[0].surface.soft_erp = soft.erp;
        contact[0].surface.soft_cfm = soft.cfm;
        dJointID c = dJointCreateContact(world.world, world.contacts, &contact[0]);
        dJointAttach(c, dGeomGetBody(contact[0].geom.g1), dGeomGetBody(contact[0].geom.g2));
        touched = true;
      }
      touching += touched ? 1 : 0;
    }
    world.touching[s] = touching;
  }
  for (std::size_t a = 0; a < world.env.size(); ++a) {
    for (std::size_t b = 0; b < world.env.size(); ++b) {
      // Each unordered pair once, only where something moves.
      if (b == a || !world.env[a].body || (world.env[b].body && b < a)) continue;
      const double* p = world.env[a].aabb;
      const double* q = world.env[b].aabb;
      if (p[1] < q[0] || q[1] < p[0] || p[3] < q[2] || q[3] < p[2] || p[5] < q[4] || q[5] < p[4]) continue;
      const int n = dCollide(world.env[a].geom, world.env[b].geom, max_contacts, &contact[0].geom, sizeof(dContact));
      if (n == 0) continue;
      const scenario::Material& ma = world.materials[world.env[a].material];
      const scenario::Material& mb = world.materials[world.env[b].material];
      // Object on object: the two materials in series, shared by a nominal 4 points of a resting face.
      const double kp = series(ma.stiffness, mb.stiffness) / 4.0;
      const double kd = (ma.damping > 0.0 && mb.damping > 0.0) ? series(ma.damping, mb.damping) / 4.0 : 0.0;
      const SoftConstraint soft = softConstraint(kp, kd, h);
      for (int i = 0; i < n; ++i) {
        contact[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        contact[i].surface.mu = std::min(ma.friction, mb.friction);
        contact[i].surface.soft_erp = soft.erp;
        contact[i].surface.soft_cfm = soft.cfm;
        dJointID c = dJointCreateContact(world.world, world.contacts, &contact[i]);
        dJointAttach(c, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
      }
    }
  }
}

}  // namespace safe_locomotion::sim::detail
