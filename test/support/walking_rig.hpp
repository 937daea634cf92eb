// Shared fixture of the walking tests and benches: the simulated CHIDORI driven through the one
// robot interface (sim::SimulatedRobot) by the one controller host (control::ControllerHost), as the
// chidori_sim node runs it. The host sees only the simulated sensors; the rig also records the
// simulator's ground truth of every landing to check the estimate against. Runs in the package root.
#pragma once

#include "safe_locomotion/control/controller_host.hpp"
#include "safe_locomotion/control/support_polygon.hpp"
#include "safe_locomotion/robot/robot_description.hpp"
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulated_robot.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::walking_test {

namespace sc = safe_locomotion::control;

inline const char* kUrdfPath = "urdf/chidori.urdf";
inline const char* kRobotConfig = "config/chidori_robot.yaml";
inline const char* kControllerConfig = "config/walking_controller.yaml";
inline const char* kFootstepModel = "config/chidori_footsteps.yaml";  ///< the step envelope

/// Seed of the simulator's sensor noise: WALKING_TEST_SEED when set (scripts/soak), else 1.
std::uint32_t testSeed();

/// A sole pose on the floor [m, rad].
Eigen::Isometry3d sole(double x, double y, double z = 0.0, double yaw = 0.0);

/// One landed step: planned, estimated (what the controller measured) and true sole pose.
struct Landing {
  int index{-1};
  sc::Leg leg{sc::Leg::kLeft};
  Eigen::Isometry3d planned, estimated, truth;
  Eigen::Isometry3d other_estimated, other_truth;  ///< the other sole at the same time
  double error() const { return (truth.translation() - planned.translation()).norm(); }            ///< [m]
  double yawError() const;                                                                         ///< [rad]
  double estimateError() const { return (truth.translation() - estimated.translation()).norm(); }  ///< [m]
  /// The landing's error relative to the other sole: the step the robot placed (in its other sole's
  /// true frame) against the step it was asked for from where it believed its other foot was (in
  /// that sole's estimated frame): free of the odometry's drift, in position and in heading (the
  /// gyro's heading drifts ~2 deg over 12 min of trials, which turned a 0.4 m step 20 mm); the frames
  /// are level (a sole's tilt on the ground does not turn the step) [m].
  double relativeError() const;
};

/// Simulator + robot interface + controller host, the host ticking once per physics step.
class WalkingRig {
 public:
  explicit WalkingRig(scenario::Scenario scene);

  sim::Simulator& sim() { return *sim_; }
  /// The simulator as the host's robot interface (fault injection: F/T dropout).
  sim::SimulatedRobot& robot() { return *robot_; }
  sc::ControllerHost& host() { return *host_; }
  const sc::WalkingController& controller() const { return host_->controller(); }
  const robot::RobotDescription& description() const { return description_; }

  /// Called every tick after the host's (test checks).
  std::function<void(const sc::ControllerOutput&)> on_tick;

  /// Runs until `done` or `timeout` simulated seconds or a fall; false on timeout or fall.
  bool runUntil(const std::function<bool()>& done, double timeout);
  /// Settles from the start posture to standing; false when it did not (fell, or no rest in 5 s).
  bool standUp();
  /// Walks `steps` (odometry frame) to the end; false on a fall, a refusal or a timeout (the reason in
  /// lastOutcome().status). The landings of this walk are in landings() afterwards.
  bool walk(const std::vector<sc::Footstep>& steps, double timeout = 60.0,
            const std::optional<sc::GaitParameters>& gait = std::nullopt);
  /// Landings of the last walk, in order.
  const std::vector<Landing>& landings() const { return landings_; }
  const sc::WalkOutcome& lastOutcome() const { return outcome_; }
  /// odom from map (= the simulator's world): the perfect localisation chidori_sim publishes as
  /// map -> odom, so footsteps planned on the map are walked in the drifting odometry frame.
  Eigen::Isometry3d odomFromMap() const;
  /// The true sole poses now (as a map-frame planner with perfect localisation sees them).
  std::array<Eigen::Isometry3d, 2> trueSoles() const;
  /// The estimated pose of a sole now against the truth [m].
  double soleEstimateError(sc::Leg leg) const;
  /// Wall time spent in the host's ticks [s].
  double hostSeconds() const { return host_seconds_; }
  long ticks() const { return ticks_; }

 private:
  void tick();

  robot::RobotDescription description_;
  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<sim::SimulatedRobot> robot_;
  std::unique_ptr<sc::ControllerHost> host_;
  std::vector<Landing> landings_;
  sc::WalkOutcome outcome_;
  double host_seconds_{0.0};
  long ticks_{0};
};

}  // namespace safe_locomotion::walking_test
