// URDF -> RobotModel with urdfdom. Links are stored parent-before-child so that forward kinematics
// is one pass.
#include "safe_locomotion/robot/robot_model.hpp"

#include "safe_locomotion/common/text_file.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>

namespace safe_locomotion::robot {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

LinkInfo readLink(const urdf::Link& link) {
  LinkInfo info;
  info.name = link.name;
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
      throw RobotModelError("link '" + link.name + "': mass must be finite and >= 0");
    }
    info.mass = in.mass;
    const Eigen::Isometry3d origin = toIsometry(in.origin);
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!finite(origin) || !inertia.allFinite()) throw RobotModelError("link '" + link.name + "': NaN in inertial");
    info.com = origin.translation();
    info.inertia = origin.linear() * inertia * origin.linear().transpose();
  }
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    LinkGeometry g;
    g.origin = toIsometry(collision->origin);
    switch (collision->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
        g.type = LinkGeometry::Type::kBox;
        g.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(*collision->geometry);
        g.type = LinkGeometry::Type::kCylinder;
        g.size = Eigen::Vector3d(cyl.radius, 0.0, cyl.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
        g.type = LinkGeometry::Type::kSphere;
        g.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
        break;
      }
      default:
        continue;  // meshes are ignored: the simulator only needs primitives
    }
    info.collisions.push_back(g);
  }
  return info;
}

}  // namespace

RobotModel RobotModel::fromFile(const std::string& path) {
  const std::optional<std::string> text = readWholeFile(path);
  if (!text) throw RobotModelError("cannot open URDF file '" + path + "'");
  try {
    return fromString(*text);
  } catch (const RobotModelError& e) {
    throw RobotModelError(path + ": " + e.what());
  }
}

RobotModel RobotModel::fromString(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(urdf_xml);
  if (!urdf_model || !urdf_model->getRoot()) throw RobotModelError("not a valid URDF");
  RobotModel model;
  model.name_ = urdf_model->getName();

  // Depth-first from the root: parents before children, children in URDF order.
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& link, int parent_joint) {
    LinkInfo info = readLink(link);
    info.parent_joint = parent_joint;
    const int link_index = static_cast<int>(model.links_.size());
    model.link_index_[info.name] = link_index;
    model.links_.push_back(info);
    if (parent_joint >= 0) model.joints_[parent_joint].child_link = link_index;
    for (const auto& child_joint : link.child_joints) {
      const urdf::Joint& uj = *child_joint;
      JointInfo joint;
      joint.name = uj.name;
      joint.parent_link = link_index;
      joint.origin = toIsometry(uj.parent_to_joint_origin_transform);
      if (!finite(joint.origin)) throw RobotModelError("joint '" + uj.name + "': NaN in origin");
      switch (uj.type) {
        case urdf::Joint::FIXED:
          joint.type = JointInfo::Type::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
          joint.type = JointInfo::Type::kRevolute;
          break;
        case urdf::Joint::PRISMATIC:
          joint.type = JointInfo::Type::kPrismatic;
          break;
        default:
          throw RobotModelError("joint '" + uj.name + "': only fixed, revolute and prismatic joints are supported");
      }
      if (joint.type != JointInfo::Type::kFixed) {
        const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-9) throw RobotModelError("joint '" + uj.name + "': bad axis");
        joint.axis = axis.normalized();
        if (!uj.limits) throw RobotModelError("joint '" + uj.name + "': movable joint without <limit>");
        joint.lower = uj.limits->lower;
        joint.upper = uj.limits->upper;
        joint.effort = uj.limits->effort;
        joint.velocity = uj.limits->velocity;
        if (!(joint.lower <= joint.upper) || !(joint.effort > 0.0) || !(joint.velocity > 0.0)) {
          throw RobotModelError("joint '" + uj.name + "': need lower <= upper and effort, velocity > 0");
        }
        joint.dof_index = static_cast<int>(model.dof_names_.size());
        model.dof_names_.push_back(joint.name);
      }
      const int joint_index = static_cast<int>(model.joints_.size());
      model.joint_index_[joint.name] = joint_index;
      model.joints_.push_back(joint);
      const urdf::LinkConstSharedPtr child = urdf_model->getLink(uj.child_link_name);
      if (!child) throw RobotModelError("joint '" + uj.name + "': unknown child link");
      visit(*child, joint_index);
    }
  };
  visit(*urdf_model->getRoot(), -1);
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  const auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

int RobotModel::jointIndex(const std::string& name) const {
  const auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

int RobotModel::dofIndex(const std::string& joint_name) const {
  const int j = jointIndex(joint_name);
  return j < 0 ? -1 : joints_[j].dof_index;
}

double RobotModel::totalMass() const {
  double mass = 0.0;
  for (const LinkInfo& link : links_) mass += link.mass;
  return mass;
}

std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const Eigen::VectorXd& q) const {
  if (q.size() != static_cast<Eigen::Index>(dof_names_.size())) {
    throw std::invalid_argument("forwardKinematics: q has " + std::to_string(q.size()) + " entries, the model " +
                                std::to_string(dof_names_.size()) + " movable joints");
  }
  std::vector<Eigen::Isometry3d> frames(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int j = links_[i].parent_joint;
    if (j < 0) continue;
    const JointInfo& joint = joints_[j];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == JointInfo::Type::kRevolute) {
      motion.linear() = Eigen::AngleAxisd(q[joint.dof_index], joint.axis).toRotationMatrix();
    } else if (joint.type == JointInfo::Type::kPrismatic) {
      motion.translation() = q[joint.dof_index] * joint.axis;
    }
    frames[i] = frames[joint.parent_link] * joint.origin * motion;
  }
  return frames;
}

double RobotModel::height() const {
  const std::vector<Eigen::Isometry3d> frames = forwardKinematics(Eigen::VectorXd::Zero(dof_names_.size()));
  double z_min = std::numeric_limits<double>::infinity();
  double z_max = -z_min;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    for (const LinkGeometry& g : links_[i].collisions) {
      const Eigen::Isometry3d pose = frames[i] * g.origin;
      // Half-extent of the primitive along world z.
      double half = 0.0;
      const Eigen::Matrix3d& r = pose.linear();
      switch (g.type) {
        case LinkGeometry::Type::kBox:
          half = 0.5 * (std::abs(r(2, 0)) * g.size.x() + std::abs(r(2, 1)) * g.size.y() +
                        std::abs(r(2, 2)) * g.size.z());
          break;
        case LinkGeometry::Type::kCylinder:
          half = 0.5 * std::abs(r(2, 2)) * g.size.z() + std::sqrt(std::max(0.0, 1.0 - r(2, 2) * r(2, 2))) * g.size.x();
          break;
        case LinkGeometry::Type::kSphere:
          half = g.size.x();
          break;
      }
      z_min = std::min(z_min, pose.translation().z() - half);
      z_max = std::max(z_max, pose.translation().z() + half);
    }
  }
  return z_max > z_min ? z_max - z_min : 0.0;
}

}  // namespace safe_locomotion::robot
