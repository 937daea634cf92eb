#include "safe_locomotion/sim/simulated_robot.hpp"

#include <stdexcept>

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
  // A sensor in a dropout (Simulator::setForceSensorDropout) keeps its last wrench and stamp there.
  measurement_.wrenches = state.wrenches;
  measurement_.wrench_time = state.wrench_time;
  measurement_.imu = state.imu;
  q_ref_ = &q_ref;
  if (tick_) tick_();
  q_ref_ = nullptr;
}

void SimulatedRobot::setForceSensorDropout(std::size_t sensor, double from, double until) {
  simulator_.setForceSensorDropout(sensor, from, until);
}

void SimulatedRobot::write(const Eigen::VectorXd& q_ref) {
  if (q_ref_ == nullptr) throw std::logic_error("SimulatedRobot::write outside the controller tick");
  if (q_ref.size() != q_ref_->size()) throw std::invalid_argument("SimulatedRobot::write: one reference per joint");
  *q_ref_ = q_ref;
}

}  // namespace safe_locomotion::sim
