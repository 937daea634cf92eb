// Spherical joints (CHIDORI's hips: yaw, roll and pitch axes through one point) as an ODE ball
// joint and a 3-axis motor in user mode, see OdeWorld::BallJoint.
#include "ode_world.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::sim::detail {
namespace {

bool perpendicular(const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return std::abs(u.normalized().dot(v.normalized())) < 1e-9; }

/// Columns: the three joint axes at angles q, in the first joint's frame at q = 0.
Eigen::Matrix3d currentAxes(const OdeWorld::BallJoint& b) {
  const Eigen::Matrix3d ra(Eigen::AngleAxisd(b.q[0], b.axis[0]));
  const Eigen::Matrix3d rb(Eigen::AngleAxisd(b.q[1], b.axis[1]));
  Eigen::Matrix3d axes;
  axes.col(0) = b.axis[0];
  axes.col(1) = ra * b.axis[1];
  axes.col(2) = ra * rb * b.axis[2];
  return axes;
}

}  // namespace

std::vector<int> findBallJoints(const RobotModel& model) {
  const std::vector<LinkInfo>& links = model.links();
  const std::vector<JointInfo>& joints = model.joints();
  std::vector<int> role(joints.size(), -1);
  std::vector<int> children(links.size(), 0);
  for (const JointInfo& j : joints) ++children[j.parent_link];
  for (std::size_t ci = 0; ci < joints.size(); ++ci) {
    const JointInfo& c = joints[ci];
    const int mid2 = c.parent_link;
    const int bi = links[mid2].parent_joint;
    if (bi < 0) continue;
    const JointInfo& b = joints[bi];
    const int mid1 = b.parent_link;
    const int ai = links[mid1].parent_joint;
    if (ai < 0) continue;
    const JointInfo& a = joints[ai];
    const auto revolute = [](const JointInfo& j) { return j.type == JointInfo::Type::kRevolute; };
    if (!revolute(a) || !revolute(b) || !revolute(c) || children[mid1] != 1 || children[mid2] != 1) continue;
    if (role[ai] >= 0 || role[bi] >= 0 || role[ci] >= 0) continue;
    // One point: the second joint sits on the first axis, the third at the second; no turned frames.
    const Eigen::Vector3d offset = b.origin.translation();
    if (!b.origin.linear().isIdentity(1e-12) || !c.origin.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) continue;
    if (offset.cross(a.axis.normalized()).norm() > 1e-9) continue;
    if (!perpendicular(a.axis, b.axis) || !perpendicular(b.axis, c.axis) || !perpendicular(a.axis, c.axis)) continue;
    // The middle links ride with the parent body: their mass must not swing with the joints.
    if (links[mid1].com.cross(a.axis.normalized()).norm() > 1e-6 || links[mid2].com.norm() > 1e-6) continue;
    role[ai] = 0;
    role[bi] = 1;
    role[ci] = 2;
  }
  return role;
}

void createBallJoint(OdeWorld& world, const RobotModel& model, int last_joint,
                     const Eigen::Isometry3d& world_from_root, const std::vector<Eigen::Isometry3d>& fk_zero) {
  const std::vector<LinkInfo>& links = model.links();
  const std::vector<JointInfo>& joints = model.joints();
  const JointInfo& c = joints[static_cast<std::size_t>(last_joint)];
  const int mid2 = c.parent_link;
  const JointInfo& b = joints[static_cast<std::size_t>(links[mid2].parent_joint)];
  const int mid1 = b.parent_link;
  const JointInfo& a = joints[static_cast<std::size_t>(links[mid1].parent_joint)];

  OdeWorld::BallJoint ball;
  ball.parent_link = a.parent_link;
  ball.child_link = c.child_link;
  ball.frame = a.origin.linear();
  ball.axis = {a.axis.normalized(), b.axis.normalized(), c.axis.normalized()};
  ball.dof = {a.dof_index, b.dof_index, c.dof_index};
  dBodyID parent = world.bodies[static_cast<std::size_t>(world.link_group[a.parent_link])];
  dBodyID child = world.bodies[static_cast<std::size_t>(world.link_group[c.child_link])];
  const Eigen::Vector3d pivot = (world_from_root * fk_zero[static_cast<std::size_t>(mid2)] * c.origin).translation();
  ball.ball = dJointCreateBall(world.world, nullptr);
  dJointAttach(ball.ball, parent, child);
  dJointSetBallAnchor(ball.ball, pivot.x(), pivot.y(), pivot.z());
  ball.motor = dJointCreateAMotor(world.world, nullptr);
  dJointAttach(ball.motor, parent, child);
  dJointSetAMotorMode(ball.motor, dAMotorUser);
  dJointSetAMotorNumAxes(ball.motor, 3);
  const Eigen::Matrix3d frame = (world_from_root * fk_zero[static_cast<std::size_t>(a.parent_link)]).linear() * ball.frame;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = -(frame * ball.axis[static_cast<std::size_t>(i)]);
    dJointSetAMotorAxis(ball.motor, i, 0, axis.x(), axis.y(), axis.z());
    dJointSetAMotorParam(ball.motor, dParamVel + i * dParamGroup, 0.0);
    dJointSetAMotorParam(ball.motor, dParamFMax + i * dParamGroup, 0.0);
  }
  const int index = static_cast<int>(world.balls.size());
  for (int i = 0; i < 3; ++i) {
    const JointInfo& info = i == 0 ? a : (i == 1 ? b : c);
    const auto k = static_cast<std::size_t>(info.dof_index);
    world.dof_joints[k] = ball.motor;
    world.dof_kind[k] = OdeWorld::DofKind::kBall;
    world.dof_ball[k] = index;
    world.dof_ball_axis[k] = i;
    world.dof_lower[k] = info.lower;
    world.dof_upper[k] = info.upper;
    world.dof_effort[k] = info.effort;
    world.dof_velocity[k] = info.velocity;
  }
  world.mid_links[mid1].ball = index;
  world.mid_links[mid1].ball_axis = 0;
  world.mid_links[mid2].ball = index;
  world.mid_links[mid2].ball_axis = 1;
  world.balls.push_back(ball);
}

void readBallJoints(OdeWorld& world) {
  for (OdeWorld::BallJoint& b : world.balls) {
    // R_child = R_parent * frame * R(a, qa) R(b, qb) R(c, qc); in the basis of the (perpendicular)
    // axes that is the Tait-Bryan product Rx Ry Rz.
    const Eigen::Matrix3d frame = world.linkPose(b.parent_link).linear() * b.frame;
    const Eigen::Matrix3d relative = frame.transpose() * world.linkPose(b.child_link).linear();
    Eigen::Matrix3d basis;
    basis << b.axis[0], b.axis[1], b.axis[2];
    const double handed = basis.determinant() > 0.0 ? 1.0 : -1.0;
    basis.col(2) *= handed;
    const Eigen::Matrix3d r = basis.transpose() * relative * basis;
    b.q[0] = std::atan2(-r(1, 2), r(2, 2));
    b.q[1] = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
    b.q[2] = handed * std::atan2(-r(0, 1), r(0, 0));
    // Rates: the relative angular velocity in the joint axes of the current angles.
    const dBodyID parent = dJointGetBody(b.ball, 0), child = dJointGetBody(b.ball, 1);
    const Eigen::Vector3d omega =
        frame.transpose() * (toEigen3(dBodyGetAngularVel(child)) - toEigen3(dBodyGetAngularVel(parent)));
    const Eigen::Matrix3d axes = currentAxes(b);
    b.dq = axes.partialPivLu().solve(omega);
    b.world_axes = frame * axes;  // for the next servo command: the bodies do not move before it
  }
}

void commandBallJoints(OdeWorld& world, const SimConfig& config, const Eigen::VectorXd& q_ref) {
  for (OdeWorld::BallJoint& b : world.balls) {
    // Row i of the inverse: the direction along which the relative angular velocity is joint i's rate.
    const Eigen::Matrix3d reciprocal = b.world_axes.inverse();
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(b.dof[static_cast<std::size_t>(i)]);
      const Eigen::Vector3d d = reciprocal.row(i).transpose();
      const double n = d.norm();
      const double velocity = std::clamp(config.servo_gain * (q_ref[static_cast<Eigen::Index>(k)] - b.q[i]),
                                         -world.dof_velocity[k], world.dof_velocity[k]);
      // The motor row along the unit axis u = -d / |d| holds (w_parent - w_child) . u = v: v = rate / |d|,
      // and its force f gives joint i the torque f / |d|.
      const Eigen::Vector3d u = -d / n;
      dJointSetAMotorAxis(b.motor, i, 0, u.x(), u.y(), u.z());
      dJointSetAMotorParam(b.motor, dParamVel + i * dParamGroup, velocity / n);
      dJointSetAMotorParam(b.motor, dParamFMax + i * dParamGroup, world.dof_effort[k] * n);
    }
  }
}

}  // namespace safe_locomotion::sim::detail
