// The robot's kinematic tree and mass properties, read from a URDF with urdfdom. ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace safe_locomotion::robot {

/// A URDF could not be read or is unusable for simulation; what() says why.
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A collision primitive of a link, in the link frame.
struct LinkGeometry {
  enum class Type { kBox, kCylinder, kSphere };
  Type type{Type::kBox};
  Eigen::Vector3d size{0, 0, 0};  ///< box: x, y, z; cylinder: radius, -, length; sphere: radius [m]
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< pose in the link frame
};

struct LinkInfo {
  std::string name;
  double mass{0.0};                                    ///< [kg]; 0 for a pure frame
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};        ///< centre of mass in the link frame [m]
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};    ///< about the COM, in the link frame [kg m^2]
  std::vector<LinkGeometry> collisions;
  int parent_joint{-1};                                ///< index into RobotModel::joints(); -1 for the root
};

struct JointInfo {
  enum class Type { kFixed, kRevolute, kPrismatic };
  std::string name;
  Type type{Type::kFixed};
  int parent_link{-1};
  int child_link{-1};
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< child joint frame in the parent link frame
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};           ///< in the joint frame, unit length
  double lower{0.0};                                        ///< [rad] or [m]
  double upper{0.0};                                        ///< [rad] or [m]
  double effort{0.0};                                       ///< [N m] or [N]
  double velocity{0.0};                                     ///< [rad/s] or [m/s]
  int dof_index{-1};                                        ///< index among the movable joints, -1 if fixed
};

/// Kinematic tree of a URDF: links in a parent-before-child order, joints, movable-joint order.
class RobotModel {
 public:
  /// Parses a URDF file; throws RobotModelError (missing file, XML error, continuous/floating/planar
  /// joints, negative mass, NaN).
  static RobotModel fromFile(const std::string& path);
  /// Same, from URDF text.
  static RobotModel fromString(const std::string& urdf_xml);

  const std::string& name() const { return name_; }
  const std::vector<LinkInfo>& links() const { return links_; }
  const std::vector<JointInfo>& joints() const { return joints_; }
  /// Names of the movable joints, in dof_index order (URDF tree order).
  const std::vector<std::string>& dofNames() const { return dof_names_; }
  int linkIndex(const std::string& name) const;   ///< -1 if absent
  int jointIndex(const std::string& name) const;  ///< -1 if absent
  int dofIndex(const std::string& joint_name) const;  ///< -1 if absent or fixed

  /// Sum of all link masses [kg].
  double totalMass() const;
  /// Link frames in the root frame for joint positions `q` (dofNames() order) [m].
  std::vector<Eigen::Isometry3d> forwardKinematics(const Eigen::VectorXd& q) const;
  /// Vertical extent of all collision geometry at q = 0, root upright [m].
  double height() const;

 private:
  std::string name_;
  std::vector<LinkInfo> links_;
  std::vector<JointInfo> joints_;
  std::vector<std::string> dof_names_;
  std::map<std::string, int> link_index_;
  std::map<std::string, int> joint_index_;
};

}  // namespace safe_locomotion::robot
