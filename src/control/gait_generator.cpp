#include "safe_locomotion/control/gait_generator.hpp"

#include <algorithm>
#include <stdexcept>

namespace safe_locomotion::control {

GaitGenerator::GaitGenerator(const PreviewControlParameters& preview, const GaitParameters& gait)
    : controller_(preview), default_gait_(gait) {
  if (std::string error = validate(gait); !error.empty())
    throw std::invalid_argument("GaitGenerator: " + error);
  current_.time = 0.0;
}

std::string GaitGenerator::start(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                                 const std::vector<Footstep>& steps, const std::optional<Eigen::Vector2d>& cog) {
  return start(left_sole, right_sole, steps, default_gait_, cog);
}

std::string GaitGenerator::start(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole,
                                 const std::vector<Footstep>& steps, const GaitParameters& gait,
                                 const std::optional<Eigen::Vector2d>& cog) {
  if (cog && !cog->allFinite()) return "initial COG must be finite";
  GaitPlan plan;
  if (std::string error = GaitPlan::build(left_sole, right_sole, steps, gait, plan); !error.empty())
    return error;
  plan_ = std::move(plan);
  tick_ = 0;
  const Eigen::Vector2d cog0 = cog ? *cog : plan_.sample(0.0).zmp.head<2>().eval();
  const double dt = this->dt();
  controller_.reset(cog0, [&](int j) { return plan_.sample(j * dt).zmp.head<2>().eval(); });
  active_ = true;
  updateTarget();
  current_.cog_velocity.setZero();
  current_.cog_acceleration.setZero();
  return "";
}

void GaitGenerator::refillWindow() {
  const double dt = this->dt();
  const long k = tick_;
  controller_.refill([&](int j) { return plan_.sample((k + j) * dt).zmp.head<2>().eval(); });
}

const BodyTarget& GaitGenerator::step() {
  if (!active_) return current_;
  const double dt = this->dt();
  const int N = controller_.previewLength();
  controller_.step(plan_.sample((tick_ + 1 + N) * dt).zmp.head<2>());
  ++tick_;
  const Eigen::Vector3d previous_cog = current_.cog;
  const double previous_vz = current_.cog_velocity.z();
  updateTarget();
  current_.cog_velocity.z() = (current_.cog.z() - previous_cog.z()) / dt;
  current_.cog_acceleration.z() = (current_.cog_velocity.z() - previous_vz) / dt;
  if (tick_ * dt >= plan_.duration() - 1e-9) active_ = false;
  return current_;
}

void GaitGenerator::updateTarget() {
  const double t = tick_ * dt();
  const GaitPlanSample sample = plan_.sample(t);
  current_.time = t;
  current_.cog << controller_.position(), sample.ground_height + controller_.parameters().cog_height;
  current_.cog_velocity.head<2>() = controller_.velocity();
  current_.cog_acceleration.head<2>() = controller_.acceleration();
  current_.zmp_reference = sample.zmp;
  current_.model_zmp << controller_.modelZmp(), sample.zmp.z();
  current_.sole = sample.sole;
  current_.support = sample.support;
  current_.waist_yaw = meanYaw(yawOf(sample.sole[0]), yawOf(sample.sole[1]));
  current_.step_index = sample.step_index;
}

void GaitGenerator::stop(int extra_steps) {
  if (!active_) return;
  const int in_progress = plan_.sample(tick_ * dt()).step_index;
  const int keep = in_progress + 1 + std::max(0, extra_steps);
  if (in_progress < 0 || keep >= static_cast<int>(plan_.steps().size())) return;
  const std::vector<Footstep> kept(plan_.steps().begin(), plan_.steps().begin() + keep);
  GaitPlan shorter;
  const auto& soles = plan_.initialSoles();
  // The prefix was valid before, so this cannot fail; the phases up to the kept landing are identical.
  if (!GaitPlan::build(soles[0], soles[1], kept, plan_.parameters(), shorter).empty()) return;
  plan_ = std::move(shorter);
  refillWindow();
}

std::size_t GaitGenerator::stepsCompleted() const {
  // Called every tick: O(log n) (the plan's phases are in time order; a step has landed when its
  // single support has ended). A scan of every step's landing time was O(n^2) per tick.
  const double t = tick_ * dt() + 1e-9;
  const auto& phases = plan_.phases();
  auto it = std::upper_bound(phases.begin(), phases.end(), t,
                             [](double time, const GaitPlan::Phase& phase) { return time < phase.end; });
  while (it != phases.begin()) {
    --it;
    if (it->type == GaitPlan::PhaseType::kSingleSupport) return static_cast<std::size_t>(it->step_index) + 1;
  }
  return 0;
}

}  // namespace safe_locomotion::control
