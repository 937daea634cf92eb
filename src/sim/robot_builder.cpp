// The robot in the ODE world: bodies (fixed-joint subtrees merged at their COM), hinges,
// universal and ball joints with servo motors, force-sensor joints with the leg compliance, sole points.
#include "ode_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

namespace safe_locomotion::sim::detail {

Eigen::VectorXd buildRobot(OdeWorld& world, const RobotModel& model, const SimConfig& config,
                           const scenario::Scenario& scenario) {
  const double h = config.time_step;
  const RobotConfig& rc = config.robot;
  // Robot: initial posture, clamped into the joint limits.
  const int dofs = static_cast<int>(model.dofNames().size());
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(dofs);
  for (const auto& [joint, angle] : rc.initial_posture) {
    const int k = model.dofIndex(joint);
    if (k < 0) throw ConfigError("initial_posture: '" + joint + "' is not a movable joint of the robot");
    if (!std::isfinite(angle)) throw ConfigError("initial_posture: '" + joint + "' is not finite");
    const JointInfo& info = model.joints()[model.jointIndex(joint)];
    q0[k] = std::clamp(angle, info.lower, info.upper);
  }
  const int root_link = model.linkIndex(rc.root_link);
  if (root_link != 0) throw ConfigError("root_link '" + rc.root_link + "' is not the URDF root");
  world.waist_link = model.linkIndex(rc.waist_link);
  world.imu_link = model.linkIndex(rc.imu_frame);
  if (world.waist_link < 0) throw ConfigError("waist_link '" + rc.waist_link + "' is not a link of the robot");
  if (world.imu_link < 0) throw ConfigError("imu_frame '" + rc.imu_frame + "' is not a link of the robot");

  // Sensor joints split bodies; every other fixed joint merges the child into its parent's body.
  std::map<int, std::size_t> sensor_of_joint;
  for (std::size_t s = 0; s < rc.force_sensors.size(); ++s) {
    const ForceSensorConfig& fs = rc.force_sensors[s];
    const int j = model.jointIndex(fs.joint);
    if (j < 0 || model.joints()[j].type != JointInfo::Type::kFixed) {
      throw ConfigError("force sensor '" + fs.name + "': '" + fs.joint + "' is not a fixed joint of the robot");
    }
    if (model.linkIndex(fs.frame) < 0) {
      throw ConfigError("force sensor '" + fs.name + "': unknown frame '" + fs.frame + "'");
    }
    if (model.linkIndex(fs.sole_frame) < 0) {
      throw ConfigError("force sensor '" + fs.name + "': unknown sole frame '" + fs.sole_frame + "'");
    }
    sensor_of_joint[j] = s;
  }
  const std::vector<LinkInfo>& links = model.links();
  const std::vector<JointInfo>& joints = model.joints();
  // Revolute pairs that meet at one point at right angles, through a link whose COM is that point
  // (hip roll-pitch, ankle pitch-roll): one ODE universal joint instead of two hinges and a body,
  // 6 constraint rows fewer; the middle link's mass moves with the parent (it sits on both axes).
  // Spherical joint triples (the hips) first; their joints are not paired into universal joints.
  const std::vector<int> ball_role =
      config.ball_joints ? findBallJoints(model) : std::vector<int>(joints.size(), -1);
  std::map<int, int> universal_second;  // second joint -> first joint
  if (config.universal_joints) {
    std::vector<int> children(links.size(), 0);
    for (const JointInfo& j : joints) ++children[j.parent_link];
    for (std::size_t b = 0; b < joints.size(); ++b) {
      const JointInfo& second = joints[b];
      const int mid = second.parent_link;
      const int a = links[mid].parent_joint;
      if (a < 0 || second.type != JointInfo::Type::kRevolute || joints[a].type != JointInfo::Type::kRevolute) continue;
      if (children[mid] != 1 || !second.origin.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) continue;
      if (std::abs(joints[a].axis.dot(second.axis)) > 1e-9 || links[mid].com.norm() > 1e-6) continue;
      if (universal_second.count(a)) continue;  // a chain of three: pair only the first two
      if (ball_role[a] >= 0 || ball_role[b] >= 0) continue;
      universal_second[static_cast<int>(b)] = a;
    }
  }
  std::set<int> universal_first;
  for (const auto& [second, first] : universal_second) universal_first.insert(first);
  std::vector<int> group_root;
  world.link_group.assign(links.size(), -1);
  world.link_in_group.assign(links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const int j = links[i].parent_joint;
    if (j >= 0 && (universal_first.count(j) || ball_role[j] == 0 || ball_role[j] == 1)) {
      // Middle link of a universal joint: rides with its parent's body (at q = 0 orientation).
      const int parent = joints[j].parent_link;
      world.link_group[i] = world.link_group[parent];
      world.link_in_group[i] = world.link_in_group[parent] * joints[j].origin;
      OdeWorld::MidLink mid;
      mid.parent_link = parent;
      mid.origin = joints[j].origin;
      mid.axis = joints[j].axis;
      world.mid_links[static_cast<int>(i)] = mid;
    } else if (j < 0 || joints[j].type != JointInfo::Type::kFixed || sensor_of_joint.count(j)) {
      world.link_group[i] = static_cast<int>(group_root.size());
      group_root.push_back(static_cast<int>(i));
    } else {
      const int parent = joints[j].parent_link;
      world.link_group[i] = world.link_group[parent];
      world.link_in_group[i] = world.link_in_group[parent] * joints[j].origin;
    }
  }
  const std::size_t groups = group_root.size();
  world.group_com.assign(groups, Eigen::Vector3d::Zero());
  world.group_mass.assign(groups, 0.0);
  for (std::size_t i = 0; i < links.size(); ++i) {
    const int g = world.link_group[i];
    world.group_mass[g] += links[i].mass;
    world.group_com[g] += links[i].mass * (world.link_in_group[i] * links[i].com);
  }
  std::vector<Eigen::Matrix3d> group_inertia(groups, Eigen::Matrix3d::Zero());
  for (std::size_t g = 0; g < groups; ++g) {
    if (world.group_mass[g] > 0.0) world.group_com[g] /= world.group_mass[g];
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const int g = world.link_group[i];
    const Eigen::Matrix3d r = world.link_in_group[i].linear();
    const Eigen::Vector3d d = world.link_in_group[i] * links[i].com - world.group_com[g];
    group_inertia[g] += r * links[i].inertia * r.transpose() +
                        links[i].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }

  // Root placement: the soles' mid-point at the start pose, soles `start_clearance` above the floor.
  const std::vector<Eigen::Isometry3d> fk0 = model.forwardKinematics(q0);
  Eigen::Vector2d sole_mid = Eigen::Vector2d::Zero();
  double sole_z = std::numeric_limits<double>::infinity();
  for (const ForceSensorConfig& fs : rc.force_sensors) {
    const Eigen::Vector3d p = fk0[model.linkIndex(fs.sole_frame)].translation();
    sole_mid += p.head<2>() / static_cast<double>(rc.force_sensors.size());
    sole_z = std::min(sole_z, p.z());
  }
  if (rc.force_sensors.empty()) sole_z = 0.0;
  Eigen::Isometry3d world_from_root =
      planarPose(scenario.robot_start, scenario.floor.height + config.start_clearance - sole_z);
  world_from_root.translation().head<2>() -= world_from_root.linear().topLeftCorner<2, 2>() * sole_mid;

  // Bodies and joints are created at q = 0 (ODE measures joint positions from there), then the
  // bodies are moved to the initial posture.
  const std::vector<Eigen::Isometry3d> fk_zero = model.forwardKinematics(Eigen::VectorXd::Zero(dofs));
  const auto bodyPoseAt = [&](const std::vector<Eigen::Isometry3d>& fk, std::size_t g) {
    Eigen::Isometry3d pose = world_from_root * fk[group_root[g]];
    pose.translation() += pose.linear() * world.group_com[g];
    return pose;
  };
  for (std::size_t g = 0; g < groups; ++g) {
    dBodyID body = dBodyCreate(world.world);
    dMass mass;
    const double m = std::max(world.group_mass[g], 1e-3);
    Eigen::Matrix3d inertia = group_inertia[g];
    if (world.group_mass[g] <= 0.0) inertia = 1e-6 * Eigen::Matrix3d::Identity();
    inertia += 1e-9 * Eigen::Matrix3d::Identity();
    dMassSetParameters(&mass, m, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2),
                       inertia(1, 2));
    dBodySetMass(body, &mass);
    dBodySetGyroscopicMode(body, 1);
    setBodyPose(body, bodyPoseAt(fk_zero, g));
    world.bodies.push_back(body);
  }
  world.dof_joints.assign(dofs, nullptr);
  world.dof_kind.assign(dofs, OdeWorld::DofKind::kHinge);
  world.dof_ball.assign(dofs, -1);
  world.dof_ball_axis.assign(dofs, 0);
  world.balls.clear();
  world.dof_lower.assign(dofs, 0.0);
  world.dof_upper.assign(dofs, 0.0);
  world.dof_effort.assign(dofs, 0.0);
  world.dof_velocity.assign(dofs, 0.0);
  world.sensors.resize(rc.force_sensors.size());
  world.feedback.resize(rc.force_sensors.size());
  world.touching.assign(rc.force_sensors.size(), 0);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointInfo& joint = joints[j];
    const bool movable = joint.type != JointInfo::Type::kFixed;
    const auto sensor = sensor_of_joint.find(static_cast<int>(j));
    if (!movable && sensor == sensor_of_joint.end()) continue;
    if (ball_role[j] == 0 || ball_role[j] == 1) continue;  // created with the triple's last joint
    if (ball_role[j] == 2) {
      createBallJoint(world, model, static_cast<int>(j), world_from_root, fk_zero);
      continue;
    }
    if (universal_first.count(static_cast<int>(j))) continue;  // created with its second joint
    const auto universal = universal_second.find(static_cast<int>(j));
    if (universal != universal_second.end()) {
      const JointInfo& first = joints[universal->second];
      dBodyID parent = world.bodies[world.link_group[first.parent_link]];
      dBodyID child = world.bodies[world.link_group[joint.child_link]];
      const Eigen::Isometry3d frame1 = world_from_root * fk_zero[first.parent_link] * first.origin;
      const Eigen::Vector3d axis1 = -(frame1.linear() * first.axis);  // reversed: ODE's angles are the URDF's q
      const Eigen::Vector3d axis2 = -(frame1.linear() * joint.origin.linear() * joint.axis);
      const Eigen::Vector3d anchor = frame1.translation();
      dJointID id = dJointCreateUniversal(world.world, nullptr);
      dJointAttach(id, parent, child);
      dJointSetUniversalAnchor(id, anchor.x(), anchor.y(), anchor.z());
      // Each axis setter recomputes the joint's reference frame from both axes, which must never be
      // parallel: move axis 2 out of the way (perpendicular to the target axis 1) first.
      dVector3 current;
      dJointGetUniversalAxis1(id, current);
      Eigen::Vector3d aside = axis1.cross(axis2).normalized();
      if (std::abs(aside.dot(toEigen3(current))) > 0.9) aside = axis2;
      dJointSetUniversalAxis2(id, aside.x(), aside.y(), aside.z());
      dJointSetUniversalAxis1(id, axis1.x(), axis1.y(), axis1.z());
      dJointSetUniversalAxis2(id, axis2.x(), axis2.y(), axis2.z());
      dJointSetUniversalParam(id, dParamLoStop, first.lower);
      dJointSetUniversalParam(id, dParamHiStop, first.upper);
      dJointSetUniversalParam(id, dParamFMax, first.effort);
      dJointSetUniversalParam(id, dParamLoStop2, joint.lower);
      dJointSetUniversalParam(id, dParamHiStop2, joint.upper);
      dJointSetUniversalParam(id, dParamFMax2, joint.effort);
      for (const JointInfo* info : {&first, &joint}) {
        const int k = info->dof_index;
        world.dof_joints[k] = id;
        world.dof_kind[k] = info == &first ? OdeWorld::DofKind::kUniversal1 : OdeWorld::DofKind::kUniversal2;
        world.dof_lower[k] = info->lower;
        world.dof_upper[k] = info->upper;
        world.dof_effort[k] = info->effort;
        world.dof_velocity[k] = info->velocity;
      }
      world.mid_links[first.child_link].joint = id;
      continue;
    }
    dBodyID parent = world.bodies[world.link_group[joint.parent_link]];
    dBodyID child = world.bodies[world.link_group[joint.child_link]];
    const Eigen::Isometry3d frame = world_from_root * fk_zero[joint.parent_link] * joint.origin;
    // ODE measures body 1 relative to body 2: the reversed axis makes its angle the URDF's q.
    const Eigen::Vector3d axis = -(frame.linear() * joint.axis);
    const Eigen::Vector3d anchor = frame.translation();
    dJointID id = nullptr;
    if (joint.type == JointInfo::Type::kRevolute) {
      id = dJointCreateHinge(world.world, nullptr);
      dJointAttach(id, parent, child);
      dJointSetHingeAnchor(id, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
      dJointSetHingeParam(id, dParamLoStop, joint.lower);
      dJointSetHingeParam(id, dParamHiStop, joint.upper);
      dJointSetHingeParam(id, dParamFMax, joint.effort);
      dJointSetHingeParam(id, dParamVel, 0.0);
    } else if (joint.type == JointInfo::Type::kPrismatic) {
      id = dJointCreateSlider(world.world, nullptr);
      dJointAttach(id, parent, child);
      dJointSetSliderAxis(id, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(id, dParamLoStop, joint.lower);
      dJointSetSliderParam(id, dParamHiStop, joint.upper);
      dJointSetSliderParam(id, dParamFMax, joint.effort);
      dJointSetSliderParam(id, dParamVel, 0.0);
    } else if (rc.leg_compliance.enabled) {
      // Force sensor joint with the leg's lumped compliance: a slider along the sensor z axis held
      // at 0 by a soft stop, i.e. an implicit spring-damper.
      const int frame_link = model.linkIndex(rc.force_sensors[sensor->second].frame);
      const Eigen::Vector3d z = (world_from_root * fk_zero[frame_link]).linear().col(2);
      id = dJointCreateSlider(world.world, nullptr);
      dJointAttach(id, parent, child);
      dJointSetSliderAxis(id, z.x(), z.y(), z.z());
      const SoftConstraint spring = softConstraint(rc.leg_compliance.stiffness, rc.leg_compliance.damping, h);
      dJointSetSliderParam(id, dParamLoStop, 0.0);
      dJointSetSliderParam(id, dParamHiStop, 0.0);
      dJointSetSliderParam(id, dParamStopERP, spring.erp);
      dJointSetSliderParam(id, dParamStopCFM, spring.cfm);
      dJointSetSliderParam(id, dParamBounce, 0.0);
    } else {
      id = dJointCreateFixed(world.world, nullptr);
      dJointAttach(id, parent, child);
      dJointSetFixed(id);
    }
    if (movable) {
      const int k = joint.dof_index;
      world.dof_joints[k] = id;
      world.dof_kind[k] =
          joint.type == JointInfo::Type::kPrismatic ? OdeWorld::DofKind::kSlider : OdeWorld::DofKind::kHinge;
      world.dof_lower[k] = joint.lower;
      world.dof_upper[k] = joint.upper;
      world.dof_effort[k] = joint.effort;
      world.dof_velocity[k] = joint.velocity;
    } else {
      OdeWorld::Sensor& s = world.sensors[sensor->second];
      s.joint = id;
      s.above_group = world.link_group[joint.parent_link];
      s.below_group = world.link_group[joint.child_link];
      s.frame_link = model.linkIndex(rc.force_sensors[sensor->second].frame);
      dJointSetFeedback(id, &world.feedback[sensor->second]);
    }
  }
  for (std::size_t g = 0; g < groups; ++g) setBodyPose(world.bodies[g], bodyPoseAt(fk0, g));

  // Sole contact points: a grid of small spheres whose bottoms lie in the sole plane.
  for (std::size_t s = 0; s < rc.force_sensors.size(); ++s) {
    const int sole = model.linkIndex(rc.force_sensors[s].sole_frame);
    const int g = world.link_group[sole];
    if (g != world.sensors[s].below_group) {
      throw ConfigError("force sensor '" + rc.force_sensors[s].name + "': its sole frame is not on the foot below it");
    }
    for (int ix = 0; ix < rc.sole.grid_x; ++ix) {
      for (int iy = 0; iy < rc.sole.grid_y; ++iy) {
        const double fx = rc.sole.grid_x == 1 ? 0.0 : -0.5 + static_cast<double>(ix) / (rc.sole.grid_x - 1);
        const double fy = rc.sole.grid_y == 1 ? 0.0 : -0.5 + static_cast<double>(iy) / (rc.sole.grid_y - 1);
        const Eigen::Vector3d in_sole(fx * (rc.sole.length - 2 * rc.sole.point_radius),
                                      fy * (rc.sole.width - 2 * rc.sole.point_radius), rc.sole.point_radius);
        const Eigen::Vector3d in_body = world.link_in_group[sole] * in_sole - world.group_com[g];
        dGeomID sphere = dCreateSphere(world.space, rc.sole.point_radius);
        dGeomSetBody(sphere, world.bodies[g]);
        dGeomSetOffsetPosition(sphere, in_body.x(), in_body.y(), in_body.z());
        world.sensors[s].points.push_back(sphere);
        world.sensors[s].corner.push_back((ix == 0 || ix == rc.sole.grid_x - 1) &&
                                          (iy == 0 || iy == rc.sole.grid_y - 1));
        world.sensors[s].side_x.push_back(fx > 0.0 ? 1 : (fx < 0.0 ? -1 : 0));
        world.sensors[s].side_y.push_back(fy > 0.0 ? 1 : (fy < 0.0 ? -1 : 0));
      }
    }
  }
  return q0;
}

}  // namespace safe_locomotion::sim::detail
