// Simulator: lifecycle (build, reset), the step (controller hook, servos, contacts, ODE step),
// sensor readout (F/T, IMU, fall) and ground-truth queries. The ODE world itself is built by
// robot_builder.cpp and environment_builder.cpp, its contacts by contact_generation.cpp.
#include "safe_locomotion/sim/simulator.hpp"

#include "ode_world.hpp"
#include "sensor_errors.hpp"

#include <algorithm>
#include <chrono>
#include <future>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::sim {

using detail::bodyPose;
using detail::OdeWorld;
using detail::toEigen3;

struct Simulator::World : OdeWorld {};

Simulator::Simulator(RobotModel model, SimConfig config, scenario::Scenario scenario)
    : model_(std::move(model)), config_(std::move(config)), scenario_(std::move(scenario)) {
  detail::initOdeOnce();
  validate(config_);
  for (const CameraConfig& camera : config_.robot.cameras) {
    const int link = model_.linkIndex(camera.frame);
    if (link < 0) throw ConfigError("camera '" + camera.name + "': unknown frame '" + camera.frame + "'");
    cameras_.emplace_back(camera);
    camera_links_.push_back(link);
    camera_steps_.push_back(std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(1.0 / (camera.rate * config_.time_step)))));
    // Latency in whole steps, at most one step under the period: a camera's frame is shown before
    // its next capture, so each camera has at most one frame in flight (its scratch buffers).
    const auto lead = static_cast<std::uint64_t>(std::llround(config_.camera_latency / config_.time_step));
    camera_lead_.push_back(std::min(lead, camera_steps_.back() - 1));
  }
  frames_.resize(cameras_.size());
  camera_active_.assign(cameras_.size(), true);
  for (std::size_t s = 0; s < config_.robot.force_sensors.size(); ++s) {
    if (!config_.force_dropout_sensor.empty() && config_.robot.force_sensors[s].name == config_.force_dropout_sensor) {
      dropouts_.push_back({s, config_.force_dropout_start, config_.force_dropout_start + config_.force_dropout_duration});
    }
  }
  build();
}

void Simulator::setForceSensorDropout(std::size_t sensor, double from, double until) {
  if (sensor >= config_.robot.force_sensors.size()) {
    throw std::out_of_range("setForceSensorDropout: no force sensor " + std::to_string(sensor));
  }
  if (!std::isfinite(from) || !std::isfinite(until) || from > until) {
    throw std::invalid_argument("setForceSensorDropout: need finite from <= until [s]");
  }
  dropouts_.push_back({sensor, from, until});
}

Simulator::~Simulator() { dropPendingFrames(); }

void Simulator::reset() { build(); }

void Simulator::reset(scenario::Scenario scenario, std::uint32_t seed) {
  scenario::Scenario previous_scenario = std::move(scenario_);
  const std::uint32_t previous_seed = config_.seed;
  scenario_ = std::move(scenario);
  config_.seed = seed;
  try {
    build();
  } catch (...) {
    scenario_ = std::move(previous_scenario);
    config_.seed = previous_seed;
    throw;
  }
}

void Simulator::build() {
  auto w = std::make_unique<World>();
  w->rng.seed(config_.seed);
  w->ode_rand = config_.seed;  // quickstep's constraint reordering draws from ODE's global generator

  w->world = dWorldCreate();
  w->space = dSimpleSpaceCreate(nullptr);
  w->contacts = dJointGroupCreate(0);
  dWorldSetGravity(w->world, 0.0, 0.0, -config_.gravity);
  dWorldSetERP(w->world, config_.joint_erp);
  dWorldSetCFM(w->world, config_.joint_cfm);
  dWorldSetQuickStepNumIterations(w->world, config_.iterations);
  dWorldSetAutoDisableFlag(w->world, 0);
  dWorldSetQuickStepW(w->world, config_.over_relaxation);
  dWorldSetContactSurfaceLayer(w->world, config_.contact_surface_layer);

  buildEnvironment(*w, scenario_, config_);
  const Eigen::VectorXd q0 = buildRobot(*w, model_, config_, scenario_);
  buildBodyGeoms(*w, model_, config_);

  w->view = sceneViewOf(scenario_);
  w->biases = detail::drawSensorBiases(config_, config_.robot.force_sensors.size(), w->rng);
  w->imu_velocity = Eigen::Vector3d::Zero();

  // Commit.
  dropPendingFrames();
  world_ = std::move(w);
  q_ref_ = q0;
  time_ = 0.0;
  step_count_ = 0;
  state_ = RobotState();
  body_contacts_.clear();
  body_contact_onsets_ = 0;
  camera_seconds_ = 0.0;
  for (CameraFrame& frame : frames_) frame = CameraFrame();
  readSensors();
}

void Simulator::setJointReferences(const Eigen::VectorXd& q_ref) {
  if (q_ref.size() != q_ref_.size()) {
    throw std::invalid_argument("setJointReferences: " + std::to_string(q_ref.size()) + " values for " +
                                std::to_string(q_ref_.size()) + " joints");
  }
  if (!q_ref.allFinite()) throw std::invalid_argument("setJointReferences: non-finite reference");
  for (Eigen::Index k = 0; k < q_ref.size(); ++k) {
    q_ref_[k] = std::clamp(q_ref[k], world_->dof_lower[k], world_->dof_upper[k]);
  }
}

bool Simulator::setJointReference(const std::string& joint, double q_ref) {
  const int k = model_.dofIndex(joint);
  if (k < 0 || !std::isfinite(q_ref)) return false;
  q_ref_[k] = std::clamp(q_ref, world_->dof_lower[k], world_->dof_upper[k]);
  return true;
}

void Simulator::setBaseFixed(bool fixed) {
  World& w = *world_;
  if (fixed && !w.base_fix) {
    w.base_fix = dJointCreateFixed(w.world, nullptr);
    dJointAttach(w.base_fix, w.bodies[0], nullptr);
    dJointSetFixed(w.base_fix);
  } else if (!fixed && w.base_fix) {
    dJointDestroy(w.base_fix);
    w.base_fix = nullptr;
  }
}

bool Simulator::applyObjectForce(const std::string& object, const Eigen::Vector3d& force,
                                 const Eigen::Vector3d& point) {
  if (!force.allFinite() || !point.allFinite()) return false;
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    if (scenario_.objects[i].name != object) continue;
    dBodyID body = world_->env[i + 1].body;
    if (!body) return false;
    dBodyAddForceAtPos(body, force.x(), force.y(), force.z(), point.x(), point.y(), point.z());
    return true;
  }
  return false;
}

void Simulator::step() {
  World& w = *world_;
  const double h = config_.time_step;
  if (hook_) {
    Eigen::VectorXd q_ref = q_ref_;
    hook_(state_, q_ref);
    if (q_ref.size() == q_ref_.size() && q_ref.allFinite()) setJointReferences(q_ref);
  }

  // Position servos as velocity motors: stable and stiff at 1 kHz.
  for (std::size_t k = 0; k < w.dof_joints.size(); ++k) {
    const double error = q_ref_[k] - state_.q[k];
    const double velocity = std::clamp(config_.servo_gain * error, -w.dof_velocity[k], w.dof_velocity[k]);
    switch (w.dof_kind[k]) {
      case World::DofKind::kHinge:
        dJointSetHingeParam(w.dof_joints[k], dParamVel, velocity);
        break;
      case World::DofKind::kSlider:
        dJointSetSliderParam(w.dof_joints[k], dParamVel, velocity);
        break;
      case World::DofKind::kUniversal1:
        dJointSetUniversalParam(w.dof_joints[k], dParamVel, velocity);
        break;
      case World::DofKind::kUniversal2:
        dJointSetUniversalParam(w.dof_joints[k], dParamVel2, velocity);
        break;
      case World::DofKind::kBall:
        break;  // all three joints at once, below
    }
  }
  commandBallJoints(w, config_, q_ref_);

  generateContacts(w, config_);
  generateBodyContacts(w, config_);

  // ODE's generator is global: swap this world's state in and out so that simulators in one
  // process do not disturb each other's trajectories.
  dRandSetSeed(w.ode_rand);
  if (config_.solver == "world") {
    dWorldStep(w.world, h);
  } else {
    dWorldQuickStep(w.world, h);
  }
  w.ode_rand = dRandGetSeed();
  // Whole-body contacts while their joints' feedback is valid; a pair that did not touch in the
  // previous step is a new contact.
  previous_contacts_.swap(body_contacts_);
  readBodyContacts(w, model_, body_contacts_);
  for (const BodyContact& c : body_contacts_) {
    const bool touched = std::any_of(previous_contacts_.begin(), previous_contacts_.end(), [&](const BodyContact& p) {
      return p.link == c.link && p.object == c.object;
    });
    if (!touched) ++body_contact_onsets_;
  }
  dJointGroupEmpty(w.contacts);
  time_ = static_cast<double>(++step_count_) * h;
  readSensors();
  if (config_.cameras_enabled) renderDueCameras();
}

void Simulator::run(double duration) {
  if (!std::isfinite(duration)) throw std::invalid_argument("run: duration must be finite");
  const auto steps = static_cast<std::uint64_t>(std::llround(std::max(0.0, duration) / config_.time_step));
  for (std::uint64_t i = 0; i < steps; ++i) step();
}

void Simulator::readSensors() {
  World& w = *world_;
  const Eigen::Vector3d gravity(0.0, 0.0, -config_.gravity);
  const std::size_t dofs = w.dof_joints.size();
  state_.time = time_;
  state_.q.resize(dofs);
  state_.dq.resize(dofs);
  readBallJoints(w);  // before any link pose: the hips' middle links are posed from these angles
  for (std::size_t k = 0; k < dofs; ++k) {
    switch (w.dof_kind[k]) {
      case World::DofKind::kHinge:
        state_.q[k] = dJointGetHingeAngle(w.dof_joints[k]);
        state_.dq[k] = dJointGetHingeAngleRate(w.dof_joints[k]);
        break;
      case World::DofKind::kSlider:
        state_.q[k] = dJointGetSliderPosition(w.dof_joints[k]);
        state_.dq[k] = dJointGetSliderPositionRate(w.dof_joints[k]);
        break;
      case World::DofKind::kUniversal1:
        state_.q[k] = dJointGetUniversalAngle1(w.dof_joints[k]);
        state_.dq[k] = dJointGetUniversalAngle1Rate(w.dof_joints[k]);
        break;
      case World::DofKind::kUniversal2:
        state_.q[k] = dJointGetUniversalAngle2(w.dof_joints[k]);
        state_.dq[k] = dJointGetUniversalAngle2Rate(w.dof_joints[k]);
        break;
      case World::DofKind::kBall: {
        const World::BallJoint& ball = w.balls[static_cast<std::size_t>(w.dof_ball[k])];
        state_.q[k] = ball.q[w.dof_ball_axis[k]];
        state_.dq[k] = ball.dq[w.dof_ball_axis[k]];
        break;
      }
    }
  }

  // F/T: the joint's force and torque on the body above (about that body's COM, world frame),
  // moved to the sensor origin, with the foot's own weight removed as an offset calibration does.
  // A sensor in a dropout holds its last reading and stamp (its true wrench still decides a collapse);
  // copied only when a dropout exists (no allocation per step otherwise).
  if (!dropouts_.empty()) {
    held_wrenches_ = state_.wrenches;
    held_times_ = state_.wrench_time;
  }
  const std::vector<Wrench>& held = held_wrenches_;
  const std::vector<double>& held_time = held_times_;
  state_.wrenches.resize(w.sensors.size());
  state_.wrench_time.assign(w.sensors.size(), time_);
  for (std::size_t s = 0; s < w.sensors.size(); ++s) {
    const World::Sensor& sensor = w.sensors[s];
    const dJointFeedback& fb = w.feedback[s];
    const Eigen::Isometry3d frame = w.linkPose(sensor.frame_link);
    const Eigen::Vector3d p = frame.translation();
    const Eigen::Vector3d above_com = toEigen3(dBodyGetPosition(w.bodies[sensor.above_group]));
    const Eigen::Vector3d below_com = toEigen3(dBodyGetPosition(w.bodies[sensor.below_group]));
    const double foot_mass = w.group_mass[sensor.below_group];
    Eigen::Vector3d force = toEigen3(fb.f1);
    Eigen::Vector3d torque = toEigen3(fb.t1) + (above_com - p).cross(force);
    force -= foot_mass * gravity;
    torque -= (below_com - p).cross(foot_mass * gravity);
    Wrench& out = state_.wrenches[s];
    out.force = frame.linear().transpose() * force;
    out.torque = frame.linear().transpose() * torque;
    // A foothold of a collapsing material gives way once the sole presses it harder than its limit.
    if (sensor.collapsible_env >= 0) {
      World::EnvGeom& e = w.env[static_cast<std::size_t>(sensor.collapsible_env)];
      if (out.force.z() > w.materials[static_cast<std::size_t>(e.material)].collapse_force) e.collapsed = true;
    }
    detail::addWrenchErrors(config_, w.biases.wrenches[s], w.rng, out);
    if (dropouts_.empty() || held.size() != w.sensors.size() || held_time.size() != w.sensors.size()) continue;
    for (const Dropout& d : dropouts_) {
      if (d.sensor != s || time_ < d.from || time_ >= d.until) continue;
      out = held[s];
      state_.wrench_time[s] = held_time[s];
    }
  }

  // IMU at its frame on the waist.
  const Eigen::Isometry3d imu = w.linkPose(w.imu_link);
  dBodyID imu_body = w.bodies[w.link_group[w.imu_link]];
  dVector3 v;
  dBodyGetPointVel(imu_body, imu.translation().x(), imu.translation().y(), imu.translation().z(), v);
  const Eigen::Vector3d velocity = toEigen3(v);
  const Eigen::Vector3d acceleration =
      step_count_ == 0 ? Eigen::Vector3d::Zero() : ((velocity - w.imu_velocity) / config_.time_step).eval();
  w.imu_velocity = velocity;
  state_.imu.orientation = Eigen::Quaterniond(imu.linear()).normalized();
  state_.imu.angular_velocity = imu.linear().transpose() * toEigen3(dBodyGetAngularVel(imu_body));
  state_.imu.linear_acceleration = imu.linear().transpose() * (acceleration - gravity);
  detail::addImuErrors(config_, w.biases, w.rng, state_.imu);

  // Fall: waist too low or tilted too far (latched).
  const Eigen::Isometry3d waist = w.linkPose(w.waist_link);
  const double tilt = std::acos(std::clamp(waist.linear()(2, 2), -1.0, 1.0));
  if (waist.translation().z() - scenario_.floor.height < config_.fall_waist_height || tilt > config_.fall_tilt) {
    state_.fallen = true;
  }
}

Eigen::Isometry3d Simulator::linkPose(const std::string& link) const {
  const int i = model_.linkIndex(link);
  if (i < 0) throw std::out_of_range("linkPose: unknown link '" + link + "'");
  return world_->linkPose(i);
}

std::vector<Eigen::Isometry3d> Simulator::linkPoses() const {
  std::vector<Eigen::Isometry3d> poses(model_.links().size());
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i] = world_->linkPose(static_cast<int>(i));
  return poses;
}

Eigen::Isometry3d Simulator::objectPose(const std::string& object) const {
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    if (scenario_.objects[i].name != object) continue;
    const World::EnvGeom& e = world_->env[i + 1];
    if (!e.body) return scenario_.objects[i].pose;
    return bodyPose(e.body);
  }
  throw std::out_of_range("objectPose: unknown object '" + object + "'");
}

double Simulator::robotStiffness() const {
  const RobotConfig& rc = config_.robot;
  if (!rc.leg_compliance.enabled) return rc.sole.rubber_stiffness;
  return series(rc.sole.rubber_stiffness, rc.leg_compliance.stiffness);
}

std::vector<int> Simulator::soleContactCount() const { return world_->touching; }

std::size_t Simulator::collidingLinks() const {
  std::vector<int> links;
  for (const detail::OdeWorld::BodyGeom& b : world_->body_geoms) links.push_back(b.link);
  // The sole points count as the link the sole frame hangs from (the foot plate).
  for (std::size_t s = 0; s < world_->sensors.size(); ++s) {
    if (world_->sensors[s].points.empty()) continue;
    const int sole = model_.linkIndex(config_.robot.force_sensors[s].sole_frame);
    const int joint = model_.links()[static_cast<std::size_t>(sole)].parent_joint;
    links.push_back(joint < 0 ? sole : model_.joints()[static_cast<std::size_t>(joint)].parent_link);
  }
  std::sort(links.begin(), links.end());
  return static_cast<std::size_t>(std::unique(links.begin(), links.end()) - links.begin());
}

SceneView Simulator::sceneView() const {
  SceneView view = world_->view;
  for (std::size_t i = 0; i < view.primitives.size(); ++i) {
    if (world_->env[i + 1].body) view.primitives[i].pose = bodyPose(world_->env[i + 1].body);
  }
  addRobotLinks(model_, linkPoses(), view);  // the cameras see the robot's own body
  return view;
}

void Simulator::renderCamera(std::size_t i) {
  publishDueFrames(true);
  const auto start = std::chrono::steady_clock::now();
  CameraFrame& frame = frames_.at(i);
  const std::uint64_t sequence = frame.sequence + 1;
  const std::uint64_t seed = (static_cast<std::uint64_t>(config_.seed) << 32) ^ (i << 24) ^ sequence;
  cameras_[i].render(sceneView(), world_->linkPose(camera_links_[i]), seed, frame);
  frame.stamp = time_;
  frame.sequence = sequence;
  camera_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Simulator::renderDueCameras() {
  publishDueFrames(false);
  // Cameras without latency render here; the others are captured now (scene, pose, seed: all
  // that decides the image) and rendered on a worker thread while the physics runs on, one job
  // per publication step.
  std::vector<std::unique_ptr<PendingFrames>> jobs;
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    if (!camera_active_[i]) continue;
    if (camera_lead_[i] == 0) {
      if (step_count_ % camera_steps_[i] == 0) renderCamera(i);
      continue;
    }
    if ((step_count_ + camera_lead_[i]) % camera_steps_[i] != 0) continue;
    const std::uint64_t publish_step = step_count_ + camera_lead_[i];
    auto job = std::find_if(jobs.begin(), jobs.end(), [&](const auto& j) { return j->publish_step == publish_step; });
    if (job == jobs.end()) {
      jobs.push_back(std::make_unique<PendingFrames>());
      jobs.back()->publish_step = publish_step;
      job = jobs.end() - 1;
    }
    CameraFrame frame;
    frame.stamp = time_;
    frame.sequence = frames_[i].sequence + 1;
    frame.world_from_optical = world_->linkPose(camera_links_[i]);
    (*job)->cameras.push_back(i);
    (*job)->seeds.push_back((static_cast<std::uint64_t>(config_.seed) << 32) ^ (i << 24) ^ frame.sequence);
    (*job)->frames.push_back(std::move(frame));
  }
  if (jobs.empty()) return;
  const SceneView view = sceneView();
  for (std::unique_ptr<PendingFrames>& job : jobs) {
    PendingFrames* raw = job.get();
    raw->done = std::async(std::launch::async, [this, raw, view] {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t j = 0; j < raw->cameras.size(); ++j) {
        cameras_[raw->cameras[j]].render(view, raw->frames[j].world_from_optical, raw->seeds[j], raw->frames[j]);
      }
      raw->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    // Keep pending_ in publication order.
    const auto at = std::upper_bound(pending_.begin(), pending_.end(), raw->publish_step,
                                     [](std::uint64_t step, const auto& p) { return step < p->publish_step; });
    pending_.insert(at, std::move(job));
  }
}

void Simulator::publishDueFrames(bool all) {
  while (!pending_.empty() && (all || pending_.front()->publish_step <= step_count_)) {
    PendingFrames& job = *pending_.front();
    job.done.get();  // waits for the worker; rethrows its exception
    for (std::size_t j = 0; j < job.cameras.size(); ++j) frames_[job.cameras[j]] = std::move(job.frames[j]);
    camera_seconds_ += job.seconds;
    pending_.pop_front();
  }
}

void Simulator::dropPendingFrames() {
  for (const std::unique_ptr<PendingFrames>& job : pending_) {
    if (job->done.valid()) job->done.wait();
  }
  pending_.clear();
}

}  // namespace safe_locomotion::sim
