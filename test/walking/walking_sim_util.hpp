// Shared fixture of the walking tests: the simulated CHIDORI with the walking controller hosted in
// the simulator's per-step hook, as the chidori_sim driver hosts it. Runs in the package root.
#pragma once

#include "safe_locomotion/control/support_polygon.hpp"
#include "safe_locomotion/control/walking_controller.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::walking_test {

namespace sc = safe_locomotion::control;

inline const char* kUrdfPath = "urdf/chidori.urdf";
inline const char* kControllerConfig = "config/walking_controller.yaml";

/// Seed of the simulator's sensor noise: WALKING_TEST_SEED when set (scripts/soak), else 1.
inline std::uint32_t testSeed() {
  const char* seed = std::getenv("WALKING_TEST_SEED");
  return seed ? static_cast<std::uint32_t>(std::strtoul(seed, nullptr, 10)) : 1u;
}

inline Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

/// Simulator + controller, the controller ticking once per physics step.
class WalkingRig {
 public:
  explicit WalkingRig(scenario::Scenario scene) {
    sim::SimConfig config;  // default noise (the seed varies it), no cameras
    config.cameras_enabled = false;
    config.seed = testSeed();
    // The simulator's default solver iterations (20); the landing feedback keeps the soles within
    // ~2 mm from 15 iterations on (without it the stance leg's give adds ~1 mm per step at 20).
    if (const char* it = std::getenv("WALKING_TEST_ITERATIONS")) config.iterations = std::atoi(it);
    sim_ = std::make_unique<sim::Simulator>(sim::RobotModel::fromFile(kUrdfPath), config, std::move(scene));
    const char* path = std::getenv("WALKING_CONTROLLER_CONFIG");  // another configuration to try
    sc::WalkingControllerConfig cc = sc::loadWalkingControllerConfig(path ? path : kControllerConfig);
    cc.preview.dt = config.time_step;
    cc.stance.dt = config.time_step;
    cc.compliance.robot_weight = sim_->robotMass() * config.gravity;
    cc.compliance.leg_compliance = 1.0 / sim_->robotStiffness();
    sc::BodyModel body;
    body.legs = {sc::legGeometryFromUrdf(kUrdfPath, sc::Leg::kLeft), sc::legGeometryFromUrdf(kUrdfPath, sc::Leg::kRight)};
    body.cog_in_waist = cc.cog_in_waist;
    controller_ = std::make_unique<sc::WalkingController>(cc, body);
    controller_->setMassModel(sc::BodyMassModel::fromUrdf(kUrdfPath, body.legs));
    for (std::size_t leg = 0; leg < 2; ++leg) {
      for (int j = 0; j < sc::kLegJoints; ++j) dof_[leg][j] = sim_->model().dofIndex(body.legs[leg].joint_names[j]);
    }
    sim_->setControlHook([this](const sim::RobotState& state, Eigen::VectorXd& q_ref) { tick(state, q_ref); });
  }

  sim::Simulator& sim() { return *sim_; }
  sc::WalkingController& controller() { return *controller_; }

  /// The controller's view of the robot now.
  sc::MeasuredState measure(const sim::RobotState& state) const {
    sc::MeasuredState m;
    m.time = state.time;
    m.waist_orientation = state.imu.orientation;
    m.waist_angular_velocity = state.imu.angular_velocity;
    static const std::array<const char*, 2> sensor{"l_ankle_ft", "r_ankle_ft"}, soles{"l_sole", "r_sole"};
    for (std::size_t leg = 0; leg < 2; ++leg) {
      for (int j = 0; j < sc::kLegJoints; ++j) m.joints[leg][j] = state.q[dof_[leg][j]];
      m.feet[leg].force = state.wrenches[leg].force;
      m.feet[leg].torque = state.wrenches[leg].torque;
      m.feet[leg].sensor_pose = sim_->linkPose(sensor[leg]);
      m.feet[leg].sole_pose = sim_->linkPose(soles[leg]);
    }
    return m;
  }

  /// Called every tick after the controller's update (test checks).
  std::function<void(const sc::ControllerOutput&)> on_tick;

  /// Runs until `done` or `timeout` simulated seconds or a fall; false on timeout or fall.
  bool runUntil(const std::function<bool()>& done, double timeout) {
    const double end = sim_->time() + timeout;
    while (sim_->time() < end) {
      sim_->step();
      if (sim_->fallen()) return false;
      if (done()) return true;
    }
    return false;
  }

  /// Settles from the start posture to standing.
  void standUp() {
    sim_->run(0.2);  // land on the rubber
    ASSERT_EQ(controller_->initialize(measure(sim_->state())), "");
    ASSERT_TRUE(runUntil([this] { return controller_->atRest(); }, 5.0)) << "did not settle to standing";
    sim_->run(0.5);
  }

  /// Walks `steps` to the end; false on a fall or timeout.
  bool walk(const std::vector<sc::Footstep>& steps, double timeout = 60.0) {
    const std::string error = controller_->walk(steps);
    EXPECT_EQ(error, "");
    if (!error.empty()) return false;
    return runUntil([this] { return controller_->mode() != sc::ControllerMode::kWalking; }, timeout);
  }

 private:
  void tick(const sim::RobotState& state, Eigen::VectorXd& q_ref) {
    if (controller_->mode() == sc::ControllerMode::kUninitialized) return;
    const sc::ControllerOutput& out = controller_->update(measure(state));
    for (std::size_t leg = 0; leg < 2; ++leg)
      for (int j = 0; j < sc::kLegJoints; ++j) q_ref[dof_[leg][j]] = out.joints[leg][j];
    if (on_tick) on_tick(out);
  }

  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<sc::WalkingController> controller_;
  std::array<std::array<int, sc::kLegJoints>, 2> dof_{};
};

}  // namespace safe_locomotion::walking_test
