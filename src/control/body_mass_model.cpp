#include "safe_locomotion/control/body_mass_model.hpp"

#include <stdexcept>

namespace safe_locomotion::control {

BodyMassModel BodyMassModel::fromModel(const robot::RobotModel& model, const std::array<LegGeometry, 2>& legs,
                                       const std::string& waist_link) {
  BodyMassModel result;
  result.waist_ = model.linkIndex(waist_link);
  if (result.waist_ < 0) throw LegGeometryError("the robot model has no link '" + waist_link + "'");
  // RobotModel lists links parents first, so a link's frame index is its link index.
  for (const robot::LinkInfo& link : model.links()) {
    Frame f;
    if (link.parent_joint >= 0) {
      const robot::JointInfo& joint = model.joints()[static_cast<std::size_t>(link.parent_joint)];
      f.parent = joint.parent_link;
      f.origin = joint.origin;
      f.axis = joint.axis;
      for (int leg = 0; leg < 2; ++leg)
        for (int j = 0; j < kLegJoints; ++j)
          if (legs[leg].joint_names[j] == joint.name && joint.type == robot::JointInfo::Type::kRevolute) {
            f.leg = leg;
            f.joint = j;
          }
    }
    f.mass = link.mass;
    f.com = link.com;
    result.total_mass_ += f.mass;
    result.frames_.push_back(f);
  }
  return result;
}

BodyMassModel BodyMassModel::fromUrdf(const std::string& urdf_path, const std::array<LegGeometry, 2>& legs,
                                      const std::string& waist_link) {
  try {
    return fromModel(robot::RobotModel::fromFile(urdf_path), legs, waist_link);
  } catch (const robot::RobotModelError& e) {
    throw LegGeometryError(e.what());
  }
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
