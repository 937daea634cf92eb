// Shared fixtures of the sim tests: the robot, default configuration and small scenarios built in
// code (so that each test states the geometry it relies on).
#pragma once

#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/robot_model.hpp"
#include "safe_locomotion/sim/sim_config.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <string>

namespace safe_locomotion::sim::test {

inline const char* kUrdfPath = "urdf/chidori.urdf";  // tests run from the package root

inline scenario::Material material(const std::string& name, std::uint8_t label, double stiffness, double damping,
                                   double friction, Eigen::Vector3d color = {0.5, 0.5, 0.5}) {
  scenario::Material m;
  m.name = name;
  m.label_id = label;
  m.stiffness = stiffness;
  m.damping = damping;
  m.friction = friction;
  m.appearance.color = color;
  return m;
}

/// A flat concrete-like floor, no objects, robot at the origin facing +x.
inline scenario::Scenario flatScenario() {
  scenario::Scenario s;
  s.name = "test_flat";
  s.materials["floor"] = material("floor", 0, 1.0e6, 2.0e3, 0.9, {0.6, 0.6, 0.6});
  s.floor.material = "floor";
  return s;
}

inline scenario::Object box(const std::string& name, const std::string& material_name, const Eigen::Vector3d& size,
                            const Eigen::Vector3d& centre, bool fixed = true, double mass = 0.0) {
  scenario::Object o;
  o.name = name;
  o.shape = scenario::Shape::kBox;
  o.size = size;
  o.pose = Eigen::Isometry3d::Identity();
  o.pose.translation() = centre;
  o.material = material_name;
  o.fixed = fixed;
  o.mass = mass;
  return o;
}

/// Defaults without sensor noise or cameras, so tests see the physics alone.
inline SimConfig quietConfig() {
  SimConfig c;
  c.gyro_noise = 0.0;
  c.accel_noise = 0.0;
  c.gyro_bias = 0.0;
  c.accel_bias = 0.0;
  c.force_noise = 0.0;
  c.torque_noise = 0.0;
  c.force_bias = 0.0;
  c.torque_bias = 0.0;
  c.cameras_enabled = false;
  return c;
}

// ---- Pressing the left sole into a foothold with the base welded (a test rig) ----

constexpr double kThigh = 0.30;      // urdf/chidori.urdf: hip pitch -> knee -> ankle pitch [m]
constexpr double kLiftedHalfKnee = 0.5;  // left leg starts with hip -0.5, knee 1.0, ankle -0.5 [rad]

/// Start posture with the left sole ~4.7 cm above the right one, for pressing tests in a rig.
inline void liftLeftLeg(SimConfig& config) {
  config.robot.initial_posture["l_hip_pitch_joint"] = -kLiftedHalfKnee;
  config.robot.initial_posture["l_knee_joint"] = 2 * kLiftedHalfKnee;
  config.robot.initial_posture["l_ankle_pitch_joint"] = -kLiftedHalfKnee;
}

// Hip pitch, knee, ankle pitch that put the left ankle `drop` [m] lower than its start, straight
// below the hip with the sole flat.
inline void lowerLeftAnkle(Simulator& sim, double drop) {
  const double start = 2 * kThigh * std::cos(kLiftedHalfKnee);
  const double extension = (start + drop) / (2 * kThigh);
  ASSERT_LT(extension, 0.995) << "the leg cannot reach that far";
  const double theta = std::acos(extension);
  sim.setJointReference("l_hip_pitch_joint", -theta);
  sim.setJointReference("l_knee_joint", 2 * theta);
  sim.setJointReference("l_ankle_pitch_joint", -theta);
}

struct Sample {
  double force;     // lfsensor Fz [N]
  double force_x;   // lfsensor Fx [N]
  double torque_y;  // lfsensor torque about its y axis [N m]
  double height;    // kinematic sole height: the F/T frame, above the leg compliance [m]
};

// Lowers the ankle to `drop`, holds until the contact settles, then averages.
inline Sample pressTo(Simulator& sim, double drop) {
  lowerLeftAnkle(sim, drop);
  if (::testing::Test::HasFatalFailure()) return {};
  sim.run(0.6);
  Sample s{0.0, 0.0, 0.0, 0.0};
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    sim.step();
    s.force += sim.state().wrenches[0].force.z() / n;
    s.force_x += sim.state().wrenches[0].force.x() / n;
    s.torque_y += sim.state().wrenches[0].torque.y() / n;
    s.height += sim.linkPose("l_ankle_ft").translation().z() / n;
  }
  return s;
}

}  // namespace safe_locomotion::sim::test
