#include "safe_locomotion/control/body_mass_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <functional>
#include <sstream>

namespace safe_locomotion::control {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).toRotationMatrix();
  return t;
}

}  // namespace

BodyMassModel BodyMassModel::fromUrdf(const std::string& urdf_path, const std::array<LegGeometry, 2>& legs,
                                      const std::string& waist_link) {
  std::ifstream file(urdf_path);
  if (!file) throw LegGeometryError("cannot read URDF '" + urdf_path + "'");
  std::stringstream text;
  text << file.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model || !model->getRoot()) throw LegGeometryError("URDF '" + urdf_path + "' does not parse");
  if (!model->getLink(waist_link)) throw LegGeometryError("URDF '" + urdf_path + "' has no link '" + waist_link + "'");
  BodyMassModel result;
  result.waist_ = -1;
  std::function<void(const urdf::LinkConstSharedPtr&, int)> add = [&](const urdf::LinkConstSharedPtr& link, int parent) {
    Frame f;
    f.parent = parent;
    if (link->parent_joint) {
      const urdf::Joint& joint = *link->parent_joint;
      f.origin = toEigen(joint.parent_to_joint_origin_transform);
      f.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
      for (int leg = 0; leg < 2; ++leg)
        for (int j = 0; j < kLegJoints; ++j)
          if (legs[leg].joint_names[j] == joint.name && joint.type == urdf::Joint::REVOLUTE) {
            f.leg = leg;
            f.joint = j;
          }
    }
    if (link->inertial) {
      f.mass = link->inertial->mass;
      f.com = toEigen(link->inertial->origin).translation();
    }
    result.total_mass_ += f.mass;
    const int self = static_cast<int>(result.frames_.size());
    if (link->name == waist_link) result.waist_ = self;
    result.frames_.push_back(f);
    for (const urdf::LinkSharedPtr& child : link->child_links) add(child, self);
  };
  add(model->getRoot(), -1);
  return result;
}

Eigen::Vector3d BodyMassModel::cogInWaist(const std::array<LegJoints, 2>& q) const {
  if (empty()) return Eigen::Vector3d::Zero();
  std::vector<Eigen::Isometry3d> pose(frames_.size());
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    Eigen::Isometry3d t = f.parent < 0 ? Eigen::Isometry3d::Identity() : pose[f.parent] * f.origin;
    if (f.leg >= 0) t.rotate(Eigen::AngleAxisd(q[f.leg][f.joint], f.axis));
    pose[i] = t;
    weighted += f.mass * (t * f.com);
  }
  return pose[waist_].inverse() * (weighted / total_mass_);
}

}  // namespace safe_locomotion::control
