// The simulator as a robot::RobotInterface, in-process: read() gives the simulated sensors (joint
// encoders, F/T, IMU; never a link pose), write() sets the joint references. The controller host
// ticks inside the simulator's per-step hook, so a run stays deterministic. ROS-free.
#pragma once

#include "safe_locomotion/robot/robot_interface.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <functional>

namespace safe_locomotion::sim {

class SimulatedRobot : public robot::RobotInterface {
 public:
  /// Installs itself as `simulator`'s control hook; `tick` (the controller host) runs once per physics
  /// step, before the step, with the sensors of the previous step. The simulator must outlive this.
  SimulatedRobot(Simulator& simulator, std::function<void()> tick);
  ~SimulatedRobot() override;
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  const robot::RobotMeasurement& read() override { return measurement_; }
  void write(const Eigen::VectorXd& q_ref) override;

  /// Fault injection: force sensor `sensor` (hardware.force_sensors order) stops streaming from
  /// simulated time `from` until `until` [s]: read() holds its last wrench and its wrench_time, as
  /// the simulator's state (and so the driver's topic) does. Throws std::out_of_range for a sensor
  /// that does not exist (Simulator::setForceSensorDropout).
  void setForceSensorDropout(std::size_t sensor, double from, double until);

 private:
  void onStep(const RobotState& state, Eigen::VectorXd& q_ref);

  Simulator& simulator_;
  std::function<void()> tick_;
  robot::RobotMeasurement measurement_;
  Eigen::VectorXd* q_ref_{nullptr};  ///< the hook's references, valid during tick_
};

}  // namespace safe_locomotion::sim
