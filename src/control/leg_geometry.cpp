#include "safe_locomotion/control/leg_geometry.hpp"


#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace safe_locomotion::control {
namespace {

const char* const kJointSuffixes[kLegJoints] = {"hip_yaw_joint",    "hip_roll_joint",    "hip_pitch_joint",
                                                "knee_joint",       "ankle_pitch_joint", "ankle_roll_joint"};

std::string prefix(Leg side) { return side == Leg::kLeft ? "l_" : "r_"; }


}  // namespace

LegGeometry::LegGeometry() {
  lower << -0.8, -0.35, -1.8, 0.0, -1.2, -0.6;
  upper << 0.8, 0.75, 0.6, 2.5, 1.0, 0.6;
  for (int i = 0; i < kLegJoints; ++i) joint_names[static_cast<std::size_t>(i)] = std::string("l_") + kJointSuffixes[i];
}

std::string validate(const LegGeometry& g) {
  const std::array<const Eigen::Vector3d*, 7> vectors{&g.hip_offset, &g.hip_yaw_to_roll, &g.hip_roll_to_pitch,
                                                      &g.thigh,      &g.shank,           &g.ankle_pitch_to_roll,
                                                      &g.ankle_to_sole};
  for (const Eigen::Vector3d* v : vectors)
    if (!v->allFinite()) return "offsets must be finite";
  if (g.thigh.norm() < 1e-3 || g.shank.norm() < 1e-3) return "thigh and shank must be at least 1 mm long";
  if (!g.lower.allFinite() || !g.upper.allFinite()) return "joint limits must be finite";
  for (int i = 0; i < kLegJoints; ++i)
    if (g.lower(i) > g.upper(i)) return "joint " + std::to_string(i) + " has lower limit > upper limit";
  return "";
}

LegGeometry defaultLegGeometry(Leg side) {
  LegGeometry g;
  g.side = side;
  if (side == Leg::kRight) {
    g.hip_offset.y() = -g.hip_offset.y();
    // Mirror: roll limits swap and change sign; yaw is symmetric here.
    const double roll_lower = g.lower(1);
    g.lower(1) = -g.upper(1);
    g.upper(1) = -roll_lower;
    const double ankle_roll_lower = g.lower(5);
    g.lower(5) = -g.upper(5);
    g.upper(5) = -ankle_roll_lower;
  }
  for (int i = 0; i < kLegJoints; ++i) g.joint_names[static_cast<std::size_t>(i)] = prefix(side) + kJointSuffixes[i];
  return g;
}

namespace {

// The chain waist -> sole of `model`; errors start with `who` (the public function called).
LegGeometry legFromModel(const robot::RobotModel& model, Leg side, const LegUrdfNames& names, const std::string& who) {
  const std::string sole_name = names.sole_link.empty() ? prefix(side) + "sole" : names.sole_link;
  const int waist = model.linkIndex(names.waist_link);
  if (waist < 0) throw LegGeometryError(who + ": no link '" + names.waist_link + "'");
  int link = model.linkIndex(sole_name);
  if (link < 0) throw LegGeometryError(who + ": no link '" + sole_name + "'");

  // Joints from the sole up to the waist, then reversed into chain order.
  std::vector<const robot::JointInfo*> chain;
  while (link != waist) {
    const int parent_joint = model.links()[static_cast<std::size_t>(link)].parent_joint;
    if (parent_joint < 0)
      throw LegGeometryError(who + ": '" + sole_name + "' is not below '" + names.waist_link + "'");
    const robot::JointInfo& joint = model.joints()[static_cast<std::size_t>(parent_joint)];
    chain.push_back(&joint);
    link = joint.parent_link;
  }
  std::reverse(chain.begin(), chain.end());

  static const std::array<Eigen::Vector3d, kLegJoints> kAxes{
      Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  static const char* const kAxisNames[kLegJoints] = {"z", "x", "y", "y", "y", "x"};
  LegGeometry g;
  g.side = side;
  std::array<Eigen::Vector3d, kLegJoints + 1> offsets;
  Eigen::Vector3d accumulated = Eigen::Vector3d::Zero();
  int revolute = 0;
  for (const robot::JointInfo* joint : chain) {
    if ((joint->origin.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6)
      throw LegGeometryError(who + ": joint '" + joint->name +
                             "' has a rotated origin; only rpy = 0 along the leg is supported");
    accumulated += joint->origin.translation();
    if (joint->type == robot::JointInfo::Type::kFixed) continue;
    if (joint->type != robot::JointInfo::Type::kRevolute || revolute >= kLegJoints)
      throw LegGeometryError(who + ": joint '" + joint->name +
                             "' is not one of six revolute leg joints (prismatic, extra joint?)");
    if ((joint->axis - kAxes[static_cast<std::size_t>(revolute)]).norm() > 1e-6) {
      std::ostringstream message;
      message << who << ": joint '" << joint->name << "' (leg joint " << revolute
              << ") has axis (" << joint->axis.transpose() << "), expected +" << kAxisNames[revolute];
      throw LegGeometryError(message.str());
    }
    g.lower(revolute) = joint->lower;
    g.upper(revolute) = joint->upper;
    g.joint_names[static_cast<std::size_t>(revolute)] = joint->name;
    offsets[static_cast<std::size_t>(revolute)] = accumulated;
    accumulated.setZero();
    ++revolute;
  }
  if (revolute != kLegJoints)
    throw LegGeometryError(who + ": found " + std::to_string(revolute) +
                           " revolute joints between '" + names.waist_link + "' and '" + sole_name + "', expected 6");
  offsets[kLegJoints] = accumulated;
  g.hip_offset = offsets[0];
  g.hip_yaw_to_roll = offsets[1];
  g.hip_roll_to_pitch = offsets[2];
  g.thigh = offsets[3];
  g.shank = offsets[4];
  g.ankle_pitch_to_roll = offsets[5];
  g.ankle_to_sole = offsets[6];
  if (std::string error = validate(g); !error.empty()) throw LegGeometryError(who + ": " + error);
  return g;
}

}  // namespace

LegGeometry legGeometryFromModel(const robot::RobotModel& model, Leg side, const LegUrdfNames& names) {
  return legFromModel(model, side, names, "legGeometryFromModel");
}

LegGeometry legGeometryFromUrdfString(const std::string& urdf_xml, Leg side, const LegUrdfNames& names) {
  try {
    return legFromModel(robot::RobotModel::fromString(urdf_xml), side, names, "legGeometryFromUrdf");
  } catch (const robot::RobotModelError& e) {
    throw LegGeometryError(std::string("legGeometryFromUrdf: ") + e.what());
  }
}

LegGeometry legGeometryFromUrdf(const std::string& urdf_path, Leg side, const LegUrdfNames& names) {
  try {
    return legFromModel(robot::RobotModel::fromFile(urdf_path), side, names, "legGeometryFromUrdf");
  } catch (const robot::RobotModelError& e) {
    throw LegGeometryError(std::string("legGeometryFromUrdf: ") + e.what());
  }
}

}  // namespace safe_locomotion::control
