#include "safe_locomotion/sim/simulated_robot.hpp"

#include <stdexcept>
#include <string>

namespace safe_locomotion::sim {

SimulatedRobot::SimulatedRobot(Simulator& simulator, std::function<void()> tick)
    : simulator_(simulator), tick_(std::move(tick)) {
  simulator_.setControlHook([this](const RobotState& state, Eigen::VectorXd& q_ref) { onStep(state, q_ref); });
}

SimulatedRobot::~SimulatedRobot() { simulator_.setControlHook({}); }

void SimulatedRobot::onStep(const RobotState& state, Eigen::VectorXd& q_ref) {
  measurement_.time = state.time;
  measurement_.q = state.q;
  measurement_.dq = state.dq;
  // Sensors in a dropout keep their last wrench and stamp; the others are fresh.
  std::vector<robot::Wrench> held = measurement_.wrenches;
  const std::vector<double> held_time = measurement_.wrench_time;
  measurement_.wrenches = state.wrenches;
  measurement_.wrench_time.assign(state.wrenches.size(), state.time);
  for (const Dropout& d : dropouts_) {
    if (d.sensor >= state.wrenches.size()) throw std::out_of_range("SimulatedRobot: no force sensor " + std::to_string(d.sensor));
    if (state.time < d.from || state.time >= d.until || held.size() != state.wrenches.size() ||
        held_time.size() != state.wrenches.size())
      continue;
    measurement_.wrenches[d.sensor] = held[d.sensor];
    measurement_.wrench_time[d.sensor] = held_time[d.sensor];
  }
  measurement_.imu = state.imu;
  q_ref_ = &q_ref;
  if (tick_) tick_();
  q_ref_ = nullptr;
}

void SimulatedRobot::setForceSensorDropout(std::size_t sensor, double from, double until) {
  dropouts_.push_back({sensor, from, until});
}

void SimulatedRobot::write(const Eigen::VectorXd& q_ref) {
  if (q_ref_ == nullptr) throw std::logic_error("SimulatedRobot::write outside the controller tick");
  if (q_ref.size() != q_ref_->size()) throw std::invalid_argument("SimulatedRobot::write: one reference per joint");
  *q_ref_ = q_ref;
}

}  // namespace safe_locomotion::sim
