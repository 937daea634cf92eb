// Whole-body centre of gravity as a function of the leg joints, from the URDF's link masses. ROS-free.
#pragma once

#include "safe_locomotion/control/leg_geometry.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::control {

/// Link masses and centres of mass along the URDF tree; the legs' revolute joints move, every other
/// joint is taken at its zero (CHIDORI's arms are fixed).
class BodyMassModel {
 public:
  /// An empty model (no mass; cogInWaist() returns zero).
  BodyMassModel() = default;
  /// Reads the tree; the legs' joint_names say which URDF joints take the LegJoints angles. Throws
  /// LegGeometryError when the file cannot be parsed or `waist_link` is missing.
  static BodyMassModel fromModel(const robot::RobotModel& model, const std::array<LegGeometry, 2>& legs,
                                 const std::string& waist_link = "waist");
  /// Same, parsing the URDF file first.
  static BodyMassModel fromUrdf(const std::string& urdf_path, const std::array<LegGeometry, 2>& legs,
                                const std::string& waist_link = "waist");

  /// Centre of gravity in the waist frame for leg joints `q` (by index(Leg)) [m]. Remembers its last
  /// two answers per thread: the controller asks again for the joints it asked for last tick.
  Eigen::Vector3d cogInWaist(const std::array<LegJoints, 2>& q) const;
  /// Sum of the link masses [kg].
  double totalMass() const { return total_mass_; }
  /// True when the model has mass.
  bool empty() const { return frames_.empty() || total_mass_ <= 0.0; }

 private:
  struct Frame {
    int parent{-1};                                           // index into frames_, -1 for the root
    Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  // joint frame in the parent link frame
    Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};           // revolute axis in the joint frame
    int leg{-1};                                              // which leg's angle moves it, -1: fixed
    int joint{-1};                                            // index into LegJoints
    double mass{0.0};                                         // [kg]
    Eigen::Vector3d com{Eigen::Vector3d::Zero()};             // in the link frame [m]
    int slot{-1};  // moved by a leg joint (its own or an ancestor's): index of its per-call pose, else -1
    bool turned{true};  // origin has a rotation (else its linear part is exactly the identity)
    int principal{-1};  // axis is exactly unit x, y or z (0, 1, 2): the rotation is a 2 x 2 block
    bool posed{true};   // false: moved, but neither it nor any frame below it has mass (it adds 0)
  };
  /// Poses and mass terms of the frames no leg joint moves, evaluated once with the same arithmetic
  /// that cogInWaist() used for them on every call (so its results are unchanged, bit for bit).
  void precomputeFixedFrames();
  /// The formula itself, without the remembered answers.
  Eigen::Vector3d computeCogInWaist(const std::array<LegJoints, 2>& q) const;

  std::vector<Frame> frames_;  // parents before children
  std::vector<Eigen::Isometry3d> fixed_pose_;  // per frame; valid where slot < 0
  std::vector<Eigen::Vector3d> fixed_term_;    // mass * COM in the root frame; valid where slot < 0
  Eigen::Isometry3d waist_inverse_{Eigen::Isometry3d::Identity()};  // valid when the waist is fixed
  int moving_frames_{0};
  std::uint64_t id_{0};  // one per fromModel() (copies share it, and their numbers): the answers' key
  int waist_{0};
  double total_mass_{0.0};
};

}  // namespace safe_locomotion::control
