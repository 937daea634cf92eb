#include "walking_rig.hpp"

#include <chrono>
#include <cstdlib>
#include <string>

namespace safe_locomotion::walking_test {

std::uint32_t testSeed() {
  const char* seed = std::getenv("WALKING_TEST_SEED");
  return seed ? static_cast<std::uint32_t>(std::strtoul(seed, nullptr, 10)) : 1u;
}

Eigen::Isometry3d sole(double x, double y, double z, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, z;
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

double Landing::yawError() const { return std::abs(wrapAngle(yawOf(truth) - yawOf(planned))); }

WalkingRig::WalkingRig(scenario::Scenario scene)
    : description_(robot::loadRobotDescription(kUrdfPath, kRobotConfig)) {
  sim::SimConfig config;  // default noise (the seed varies it), no cameras
  config.robot = description_.hardware;
  config.cameras_enabled = false;
  config.seed = testSeed();
  // The simulator's default solver iterations (20); the landing feedback keeps the soles within
  // ~2 mm from 15 iterations on.
  if (const char* it = std::getenv("WALKING_TEST_ITERATIONS")) config.iterations = std::atoi(it);
  sim_ = std::make_unique<sim::Simulator>(description_.model, config, std::move(scene));
  const char* path = std::getenv("WALKING_CONTROLLER_CONFIG");  // another configuration to try
  sc::WalkingControllerConfig cc = sc::loadWalkingControllerConfig(path ? path : kControllerConfig);
  cc.preview.dt = cc.stance.dt = config.time_step;  // one controller tick per physics step
  robot_ = std::make_unique<sim::SimulatedRobot>(*sim_, [this] { tick(); });
  sc::HostParameters hp;
  hp.gravity = config.gravity;
  robot::loadStepEnvelope(kFootstepModel, hp.envelope);
  // WALKING_TEST_HEADING=kinematic: the heading from the anchor's kinematics alone (no gyro), to compare.
  if (const char* heading = std::getenv("WALKING_TEST_HEADING"); heading && std::string(heading) == "kinematic")
    hp.estimator.use_gyro_heading = false;
  host_ = std::make_unique<sc::ControllerHost>(description_, cc, *robot_, hp);
  // The localisation prior: the simulator's soles when the controller starts (odom = world then;
  // only the estimate's drift after).
  host_->setInitialSoles([this] {
    return std::array<Eigen::Isometry3d, 2>{sim_->linkPose(description_.forceSensor(sc::Leg::kLeft).sole_frame),
                                            sim_->linkPose(description_.forceSensor(sc::Leg::kRight).sole_frame)};
  });
}

void WalkingRig::tick() {
  const auto t0 = std::chrono::steady_clock::now();
  host_->tick();
  host_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++ticks_;
  const std::vector<sc::StepResult>& results = host_->controller().stepResults();
  while (host_->walking() && landings_.size() < results.size()) {
    const sc::StepResult& r = results[landings_.size()];
    Landing l;
    l.index = r.index;
    l.leg = r.leg;
    l.planned = r.planned;
    l.estimated = r.measured;
    l.truth = sim_->linkPose(description_.forceSensor(r.leg).sole_frame);
    l.other_estimated = host_->estimate().sole[index(otherLeg(r.leg))];
    l.other_truth = sim_->linkPose(description_.forceSensor(otherLeg(r.leg)).sole_frame);
    landings_.push_back(l);
  }
  if (on_tick) on_tick(host_->controller().output());
}

bool WalkingRig::runUntil(const std::function<bool()>& done, double timeout) {
  const double end = sim_->time() + timeout;
  while (sim_->time() < end) {
    sim_->step();
    if (sim_->fallen()) return false;
    if (done()) return true;
  }
  return false;
}

bool WalkingRig::standUp() {
  if (!runUntil([this] { return host_->controller().atRest(); }, 5.0)) return false;
  sim_->run(0.5);
  return !sim_->fallen();
}

bool WalkingRig::walk(const std::vector<sc::Footstep>& steps, double timeout, const std::optional<sc::GaitParameters>& gait) {
  landings_.clear();
  outcome_ = sc::WalkOutcome{};
  const std::uint64_t goal = host_->walk(steps, gait, &outcome_.status);
  if (goal == 0) return false;
  bool finished = false;
  const bool ran = runUntil(
      [&] {
        while (std::optional<sc::WalkOutcome> o = host_->takeOutcome()) {
          if (o->goal != goal) continue;
          outcome_ = *o;
          finished = true;
        }
        return finished;
      },
      timeout);
  if (!ran && !finished) outcome_.status = {StatusCode::kTimeout, sim_->fallen() ? "fell" : "timed out"};
  return ran && outcome_.status.isOk();
}

double Landing::relativeError() const {
  return ((levelFrame(other_truth).inverse() * truth).translation() -
          (levelFrame(other_estimated).inverse() * planned).translation())
      .norm();
}

Eigen::Isometry3d WalkingRig::odomFromMap() const {
  // chidori_sim's map -> odom: the waist's heading (the gyro's), the soles' middle.
  const sc::StateEstimate& e = host_->estimate();
  return mapFromOdom(sim_->linkPose(description_.hardware.waist_link), trueSoles(), e.waist, e.sole).inverse();
}

std::array<Eigen::Isometry3d, 2> WalkingRig::trueSoles() const {
  return {sim_->linkPose(description_.forceSensor(sc::Leg::kLeft).sole_frame),
          sim_->linkPose(description_.forceSensor(sc::Leg::kRight).sole_frame)};
}

double WalkingRig::soleEstimateError(sc::Leg leg) const {
  const Eigen::Isometry3d truth = sim_->linkPose(description_.forceSensor(leg).sole_frame);
  return (truth.translation() - host_->estimate().sole[index(leg)].translation()).norm();
}

}  // namespace safe_locomotion::walking_test
