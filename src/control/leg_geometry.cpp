#include "safe_locomotion/control/leg_geometry.hpp"

#include "safe_locomotion/common/text_file.hpp"

#include <urdf_parser/urdf_parser.h>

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

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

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

LegGeometry legGeometryFromUrdfString(const std::string& urdf_xml, Leg side, const LegUrdfNames& names) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw LegGeometryError("legGeometryFromUrdf: the URDF could not be parsed");
  const std::string sole_name = names.sole_link.empty() ? prefix(side) + "sole" : names.sole_link;
  if (!model->getLink(names.waist_link))
    throw LegGeometryError("legGeometryFromUrdf: no link '" + names.waist_link + "'");
  urdf::LinkConstSharedPtr link = model->getLink(sole_name);
  if (!link) throw LegGeometryError("legGeometryFromUrdf: no link '" + sole_name + "'");

  // Joints from the sole up to the waist, then reversed into chain order.
  std::vector<urdf::JointConstSharedPtr> chain;
  while (link->name != names.waist_link) {
    if (!link->parent_joint)
      throw LegGeometryError("legGeometryFromUrdf: '" + sole_name + "' is not below '" + names.waist_link + "'");
    chain.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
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
  for (const urdf::JointConstSharedPtr& joint : chain) {
    const urdf::Pose& origin = joint->parent_to_joint_origin_transform;
    const urdf::Rotation& r = origin.rotation;
    if (std::abs(std::abs(r.w) - 1.0) > 1e-9 || std::hypot(r.x, r.y, r.z) > 1e-6)
      throw LegGeometryError("legGeometryFromUrdf: joint '" + joint->name +
                             "' has a rotated origin; only rpy = 0 along the leg is supported");
    accumulated += toEigen(origin.position);
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE || revolute >= kLegJoints)
      throw LegGeometryError("legGeometryFromUrdf: joint '" + joint->name +
                             "' is not one of six revolute leg joints (continuous, prismatic, extra joint?)");
    const Eigen::Vector3d axis = toEigen(joint->axis);
    if ((axis - kAxes[static_cast<std::size_t>(revolute)]).norm() > 1e-6) {
      std::ostringstream message;
      message << "legGeometryFromUrdf: joint '" << joint->name << "' (leg joint " << revolute
              << ") has axis (" << axis.transpose() << "), expected +" << kAxisNames[revolute];
      throw LegGeometryError(message.str());
    }
    if (!joint->limits) throw LegGeometryError("legGeometryFromUrdf: joint '" + joint->name + "' has no limits");
    g.lower(revolute) = joint->limits->lower;
    g.upper(revolute) = joint->limits->upper;
    g.joint_names[static_cast<std::size_t>(revolute)] = joint->name;
    offsets[static_cast<std::size_t>(revolute)] = accumulated;
    accumulated.setZero();
    ++revolute;
  }
  if (revolute != kLegJoints)
    throw LegGeometryError("legGeometryFromUrdf: found " + std::to_string(revolute) +
                           " revolute joints between '" + names.waist_link + "' and '" + sole_name + "', expected 6");
  offsets[kLegJoints] = accumulated;
  g.hip_offset = offsets[0];
  g.hip_yaw_to_roll = offsets[1];
  g.hip_roll_to_pitch = offsets[2];
  g.thigh = offsets[3];
  g.shank = offsets[4];
  g.ankle_pitch_to_roll = offsets[5];
  g.ankle_to_sole = offsets[6];
  if (std::string error = validate(g); !error.empty()) throw LegGeometryError("legGeometryFromUrdf: " + error);
  return g;
}

LegGeometry legGeometryFromUrdf(const std::string& urdf_path, Leg side, const LegUrdfNames& names) {
  const std::optional<std::string> text = readWholeFile(urdf_path);
  if (!text) throw LegGeometryError("legGeometryFromUrdf: cannot open '" + urdf_path + "'");
  return legGeometryFromUrdfString(*text, side, names);
}

}  // namespace safe_locomotion::control
