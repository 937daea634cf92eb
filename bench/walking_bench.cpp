// In-simulation walking benchmark (run a Release build from the package root): the walking
// controller hosted in the simulator's per-step hook walks 10 steps forward on config/worlds/flat.yaml.
// Prints walking speed (steps per simulated second, start hold and settle excluded), the worst
// landed sole error, the controller's wall time per 1 kHz tick, and the real-time factor. The last
// line is key=value pairs.
#include "safe_locomotion/control/walking_controller.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace sc = safe_locomotion::control;
namespace sim = safe_locomotion::sim;
using Clock = std::chrono::steady_clock;

namespace {

Eigen::Isometry3d sole(double x, double y) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, 0.0;
  return p;
}

}  // namespace

int main() {
  const char* urdf = "urdf/chidori.urdf";
  sim::SimConfig config;
  config.cameras_enabled = false;
  // The simulator's default iterations, as the walking tests (test/walking/walking_sim_util.hpp).
  sim::Simulator simulator(sim::RobotModel::fromFile(urdf), config,
                           safe_locomotion::scenario::loadScenario("config/worlds/flat.yaml"));
  sc::WalkingControllerConfig cc = sc::loadWalkingControllerConfig("config/walking_controller.yaml");
  cc.preview.dt = cc.stance.dt = config.time_step;
  cc.compliance.robot_weight = simulator.robotMass() * config.gravity;
  cc.compliance.leg_compliance = 1.0 / simulator.robotStiffness();
  sc::BodyModel body;
  body.legs = {sc::legGeometryFromUrdf(urdf, sc::Leg::kLeft), sc::legGeometryFromUrdf(urdf, sc::Leg::kRight)};
  body.cog_in_waist = cc.cog_in_waist;
  sc::WalkingController controller(cc, body);
  controller.setMassModel(sc::BodyMassModel::fromUrdf(urdf, body.legs));

  std::array<std::array<int, sc::kLegJoints>, 2> dof{};
  for (std::size_t leg = 0; leg < 2; ++leg)
    for (int j = 0; j < sc::kLegJoints; ++j) dof[leg][j] = simulator.model().dofIndex(body.legs[leg].joint_names[j]);
  const auto measure = [&](const sim::RobotState& state) {
    sc::MeasuredState m;
    m.time = state.time;
    m.waist_orientation = state.imu.orientation;
    m.waist_angular_velocity = state.imu.angular_velocity;
    const char* sensors[2] = {"l_ankle_ft", "r_ankle_ft"};
    const char* soles[2] = {"l_sole", "r_sole"};
    for (std::size_t leg = 0; leg < 2; ++leg) {
      for (int j = 0; j < sc::kLegJoints; ++j) m.joints[leg][j] = state.q[dof[leg][j]];
      m.feet[leg].force = state.wrenches[leg].force;
      m.feet[leg].torque = state.wrenches[leg].torque;
      m.feet[leg].sensor_pose = simulator.linkPose(sensors[leg]);
      m.feet[leg].sole_pose = simulator.linkPose(soles[leg]);
    }
    return m;
  };
  Clock::duration controller_time{};
  long ticks = 0;
  simulator.setControlHook([&](const sim::RobotState& state, Eigen::VectorXd& q_ref) {
    if (controller.mode() == sc::ControllerMode::kUninitialized) return;
    const sc::MeasuredState m = measure(state);  // sensor gathering is the driver's, not timed
    const auto t0 = Clock::now();
    const sc::ControllerOutput& out = controller.update(m);
    controller_time += Clock::now() - t0;
    ++ticks;
    for (std::size_t leg = 0; leg < 2; ++leg)
      for (int j = 0; j < sc::kLegJoints; ++j) q_ref[dof[leg][j]] = out.joints[leg][j];
  });

  simulator.run(0.2);
  if (!controller.initialize(measure(simulator.state())).empty()) return 1;
  while (!controller.atRest() && simulator.time() < 5.0) simulator.step();

  const int n = 10;
  const double stride = 0.1;
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < n; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    steps.push_back({leg, sole(stride * std::min(i + 1, n - 1), leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  if (!controller.walk(steps).empty()) return 1;
  const double walk_start = simulator.time();
  const auto wall0 = Clock::now();
  while (controller.mode() == sc::ControllerMode::kWalking && !simulator.fallen() && simulator.time() < walk_start + 60)
    simulator.step();
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const double walk_time = simulator.time() - walk_start;

  const sc::GaitParameters& g = cc.gait;
  // The part of the walk spent stepping: the plan minus its start hold, first shift and settle.
  const double stepping_time = walk_time - g.start_hold_time - g.initial_double_support_time - g.settle_time;
  double worst_mm = 0.0, worst_deg = 0.0;
  for (const sc::StepResult& r : controller.stepResults()) {
    worst_mm = std::max(worst_mm, 1000 * r.position_error);
    worst_deg = std::max(worst_deg, r.yaw_error * 180 / M_PI);
  }
  const double us_per_tick = std::chrono::duration<double, std::micro>(controller_time).count() / std::max(1L, ticks);
  const bool ok = !simulator.fallen() && controller.stepResults().size() == steps.size();
  std::printf("walk: %d steps of %.2f m stride, step_time %.2f s, %s\n", n, stride, g.step_time, ok ? "completed" : "FAILED");
  std::printf("  walk %.2f s simulated (%.2f s stepping) in %.2f s wall: real-time factor %.1f\n", walk_time,
              stepping_time, wall, walk_time / wall);
  std::printf("  worst landed sole error %.2f mm, %.2f deg\n", worst_mm, worst_deg);
  std::printf("  controller %.1f us per tick over %ld ticks (preview gait, 3 rounds of IK with the mass model)\n",
              us_per_tick, ticks);
  std::printf("completed=%d steps=%d step_time_s=%.3f steps_per_sim_s=%.3f sole_error_mm=%.2f yaw_error_deg=%.2f "
              "controller_us_per_tick=%.2f rtf=%.2f\n",
              ok ? 1 : 0, n, g.step_time, n / stepping_time, worst_mm, worst_deg, us_per_tick, walk_time / wall);
  return ok ? 0 : 1;
}
