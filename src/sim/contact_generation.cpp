// Contact generation of one step: a fixed grid of sole points against the environment geoms near
// that sole (per material ERP/CFM from the series stiffness), and free objects against everything
// else. No allocation per step: the candidate list is reused, contacts go to the reused group.
#include "ode_world.hpp"

#include <algorithm>

namespace safe_locomotion::sim::detail {
namespace {

// True when each of the `points` sole points touches exactly one geom, the same for all, with
// the same contact normal: a flat face under the whole sole, whose pressure field is linear, so
// that the corners alone carry the same force and moment (contact reduction).
bool wholeSoleOnOneFace(const std::vector<OdeWorld::SoleHit>& hits, std::size_t points) {
  if (hits.size() != points || points == 0) return false;
  const dReal* n0 = hits[0].contact.geom.normal;
  for (std::size_t k = 0; k < hits.size(); ++k) {
    if (hits[k].point != static_cast<int>(k) || hits[k].env != hits[0].env) return false;
    const dReal* n = hits[k].contact.geom.normal;
    if (n[0] * n0[0] + n[1] * n0[1] + n[2] * n0[2] < 1.0 - 1e-9) return false;
  }
  return true;
}

// Moves the corner contacts of a reduced sole towards its centre (OdeWorld::corner_inset), with
// the depth of a plane through the corners there: for the linear pressure field of a flat face,
// the corners then carry the grid's force, moments and tilt stiffness, so the CoP is the grid's.
void insetCorners(std::vector<OdeWorld::SoleHit>& hits, const OdeWorld::Sensor& sensor, const double inset[2]) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_x = Eigen::Vector3d::Zero();  // centre -> +x edge
  Eigen::Vector3d half_y = Eigen::Vector3d::Zero();
  double depth = 0.0, slope_x = 0.0, slope_y = 0.0;
  int corners = 0;
  for (const OdeWorld::SoleHit& hit : hits) {
    if (!sensor.corner[hit.point]) continue;
    const Eigen::Vector3d p = toEigen3(hit.contact.geom.pos);
    const int sx = sensor.side_x[hit.point];
    const int sy = sensor.side_y[hit.point];
    centre += p;
    half_x += sx * p;
    half_y += sy * p;
    depth += hit.contact.geom.depth;
    slope_x += sx * hit.contact.geom.depth;
    slope_y += sy * hit.contact.geom.depth;
    ++corners;
  }
  centre /= corners;
  half_x /= corners;
  half_y /= corners;
  depth /= corners;
  slope_x /= corners;
  slope_y /= corners;
  for (OdeWorld::SoleHit& hit : hits) {
    if (!sensor.corner[hit.point]) continue;
    const double fx = inset[0] * sensor.side_x[hit.point];
    const double fy = inset[1] * sensor.side_y[hit.point];
    const Eigen::Vector3d p = centre + fx * half_x + fy * half_y;
    for (int k = 0; k < 3; ++k) hit.contact.geom.pos[k] = p[k];
    hit.contact.geom.depth = depth + fx * slope_x + fy * slope_y;
  }
}

// Stiction of a sole point: an iterative solver leaves the friction rows a little unconverged, so
// a loaded sole creeps (0.3 mm/s standing, ~1 mm per step at 20 iterations) where rubber on a floor
// holds. Each touching point remembers where it touched down; the contact's tangential rows then ask
// for the velocity that brings it back within `time` (still bounded by mu N, so a real slip slides;
// one beyond `slip` re-anchors where the point is).
void applyStiction(OdeWorld::SoleHit& hit, OdeWorld::Sensor& sensor, const SimConfig& config) {
  const std::size_t k = static_cast<std::size_t>(hit.point);
  const Eigen::Vector3d p = toEigen3(dGeomGetPosition(sensor.points[k]));
  const Eigen::Vector3d n = toEigen3(hit.contact.geom.normal);
  Eigen::Vector3d d = p - sensor.anchor[k];
  d -= d.dot(n) * n;
  if (sensor.anchor_env[k] != hit.env || d.norm() > config.stiction_slip) {
    sensor.anchor[k] = p;
    sensor.anchor_env[k] = hit.env;
    d.setZero();
  }
  // Friction directions: t1 along the world x projected on the contact plane (y if x is the normal),
  // t2 = n x t1 as ODE builds it.
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t1.norm() < 1e-3) t1 = Eigen::Vector3d::UnitY() - n.y() * n;
  t1.normalize();
  const Eigen::Vector3d t2 = n.cross(t1);
  hit.contact.surface.mode |= dContactFDir1 | dContactMotion1 | dContactMotion2;
  for (int i = 0; i < 3; ++i) hit.contact.fdir1[i] = t1[i];
  hit.contact.surface.motion1 = -d.dot(t1) / config.stiction_time;
  hit.contact.surface.motion2 = -d.dot(t2) / config.stiction_time;
}

}  // namespace

void generateContacts(OdeWorld& world, const SimConfig& config) {
  const double h = config.time_step;
  // Contacts: each sole point against the environment, then free objects against the rest.
  const int max_contacts = 8;
  dContact contact[max_contacts];
  for (const int i : world.free_env) dGeomGetAABB(world.env[i].geom, world.env[i].aabb);
  const double r = config.robot.sole.point_radius;
  const auto overlaps = [](const double* p, const double* q) {
    return !(p[1] < q[0] || q[1] < p[0] || p[3] < q[2] || q[3] < p[2] || p[5] < q[4] || q[5] < p[4]);
  };
  for (std::size_t s = 0; s < world.sensors.size(); ++s) {
    // Candidates: environment geoms whose box overlaps the sole's (its points' boxes together),
    // kept in environment order so that the contacts come in the same order as a full scan.
    double sole[6] = {dInfinity, -dInfinity, dInfinity, -dInfinity, dInfinity, -dInfinity};
    for (dGeomID point : world.sensors[s].points) {
      const dReal* p = dGeomGetPosition(point);
      for (int k = 0; k < 3; ++k) {
        sole[2 * k] = std::min(sole[2 * k], p[k] - r);
        sole[2 * k + 1] = std::max(sole[2 * k + 1], p[k] + r);
      }
    }
    world.sole_candidates.clear();
    for (std::size_t i = 0; i < world.env.size(); ++i) {
      if (overlaps(sole, world.env[i].aabb)) world.sole_candidates.push_back(static_cast<int>(i));
    }
    // Every point against the candidates, kept aside until it is known whether they reduce.
    world.sole_hits.clear();
    const std::vector<dGeomID>& points = world.sensors[s].points;
    int touching = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const dReal* p = dGeomGetPosition(points[k]);
      const double box[6] = {p[0] - r, p[0] + r, p[1] - r, p[1] + r, p[2] - r, p[2] + r};
      bool touched = false;
      for (const int i : world.sole_candidates) {
        if (world.env[i].collapsed || !overlaps(box, world.env[i].aabb)) continue;
        OdeWorld::SoleHit hit{};
        if (dCollide(points[k], world.env[i].geom, 1, &hit.contact.geom, sizeof(dContact)) == 0) continue;
        hit.env = i;
        hit.point = static_cast<int>(k);
        world.sole_hits.push_back(hit);
        touched = true;
      }
      touching += touched ? 1 : 0;
    }
    const bool reduce = config.contact_reduction && wholeSoleOnOneFace(world.sole_hits, points.size()) &&
                        world.corner_points < static_cast<int>(points.size());
    if (reduce) insetCorners(world.sole_hits, world.sensors[s], world.corner_inset);
    OdeWorld::Sensor& sensor = world.sensors[s];
    if (sensor.anchor.size() != points.size()) {
      sensor.anchor.assign(points.size(), Eigen::Vector3d::Zero());
      sensor.anchor_env.assign(points.size(), -1);
    }
    sensor.hit.assign(points.size(), false);
    sensor.collapsible_env = -1;
    std::vector<int>& touched_env = world.sole_touched_env[s];
    touched_env.clear();
    for (OdeWorld::SoleHit& hit : world.sole_hits) {
      sensor.hit[static_cast<std::size_t>(hit.point)] = true;
      if (std::find(touched_env.begin(), touched_env.end(), hit.env) == touched_env.end()) touched_env.push_back(hit.env);
      if (world.materials[world.env[hit.env].material].collapse_force > 0.0) sensor.collapsible_env = hit.env;
      if (reduce && !world.sensors[s].corner[hit.point]) continue;
      const int material = world.env[hit.env].material;
      const SoftConstraint& soft = reduce ? world.sole_soft_corners[material] : world.sole_soft[material];
      hit.contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      hit.contact.surface.mu = world.sole_mu[material];
      hit.contact.surface.soft_erp = soft.erp;
      hit.contact.surface.soft_cfm = soft.cfm;
      if (config.stiction_time > 0.0) applyStiction(hit, sensor, config);
      dJointID c = dJointCreateContact(world.world, world.contacts, &hit.contact);
      dJointAttach(c, dGeomGetBody(hit.contact.geom.g1), dGeomGetBody(hit.contact.geom.g2));
    }
    for (std::size_t k = 0; k < points.size(); ++k)
      if (!sensor.hit[k]) sensor.anchor_env[k] = -1;  // lifted: the next touch-down anchors anew
    world.touching[s] = touching;
  }
  // Free objects against everything else (the list of free objects is precomputed: most scenes
  // are all fixed, and a scan of all pairs cost more than the rest of the contact generation).
  for (const int free_index : world.free_env) {
    const auto a = static_cast<std::size_t>(free_index);
    for (std::size_t b = 0; b < world.env.size(); ++b) {
      // Each unordered pair once.
      if (b == a || (world.env[b].body && b < a)) continue;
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
