#include "ascertainment_rig.hpp"

#include "safe_locomotion/control/support_polygon.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace safe_locomotion::walking_test {
namespace {

sc::AscertainmentConfig loadShipped() {
  sc::AscertainmentConfig c;
  sc::loadAscertainmentConfig(kAscertainmentConfig, c);
  return c;
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

const char* toString(ContactArea area) {
  switch (area) {
    case ContactArea::kWhole: return "whole";
    case ContactArea::kHalf: return "half";
    case ContactArea::kEdge: return "edge";
  }
  return "unknown";
}

Eigen::Isometry3d pressTarget(double surface_height) { return sole(0.28, -0.1, surface_height); }

scenario::Scenario pressScene(const std::string& material, ContactArea area, double* surface, double* k_true,
                              const std::string& world) {
  scenario::Scenario bench = scenario::loadScenario(world);
  const scenario::Object* block = nullptr;
  for (const scenario::Object& o : bench.objects)
    if (o.material == material) block = &o;
  if (block == nullptr) throw std::invalid_argument(world + " has no block of " + material);
  scenario::Scenario scene = bench;
  scene.name = "press_" + material + "_" + toString(area);
  scene.objects.clear();
  scenario::Object b = *block;
  b.size.x() = 0.30;  // a block a sole fits on (fig9's footholds are larger)
  b.size.y() = std::min(b.size.y(), 0.26);
  const double height = b.size.z();
  // The block's rear edge: behind the sole (whole), under its middle (half: the middle and front rows
  // of the 3 x 3 contact grid on it), between its middle and front rows (edge: the front row alone).
  const double target_x = pressTarget().translation().x();
  const double rear = area == ContactArea::kWhole ? target_x - 0.5 * b.size.x() + 0.0
                      : area == ContactArea::kHalf ? target_x - 0.03
                                                   : target_x + 0.06;
  const double centre_x = area == ContactArea::kWhole ? target_x : rear + 0.5 * b.size.x();
  b.pose = Eigen::Isometry3d::Identity();
  b.pose.translation() << centre_x, pressTarget().translation().y(), 0.5 * height;
  scene.objects.push_back(b);
  scene.robot_start = {};
  scene.goal.reset();
  if (surface) *surface = height;
  if (k_true) *k_true = scene.materials.at(material).stiffness;
  return scene;
}

AscertainmentRig::AscertainmentRig(scenario::Scenario scene, const sc::AscertainmentConfig* config)
    : config_(config ? *config : loadShipped()), rig_(std::move(scene)) {
  const Outcome o = rig_.host().setBalancerParameters(config_.balancer);
  if (!o.isOk()) throw std::invalid_argument("balancer: " + o.message);
}

AscertainmentRun AscertainmentRig::ascertain(Leg swing, const Eigen::Isometry3d& target, sc::BalanceMethod method,
                                             double update_period, const std::function<void()>& each_tick) {
  AscertainmentRun run;
  sc::ControllerHost& host = rig_.host();
  const robot::RobotDescription& d = rig_.description();
  sc::AscertainmentMotion motion(config_.motion, host.balancer().parameters(), host.parameters().envelope, config_.estimator);
  sc::AscertainmentRequest request;
  request.swing_leg = swing;
  request.target = target;
  request.method = method;
  sc::AscertainmentStart start;
  start.time = rig_.sim().time();
  start.soles = host.estimate().sole;
  start.cog = host.controller().output().target.cog;
  start.standing = host.controller().atRest() && !host.walking();
  start.fallen = host.fallen() || rig_.sim().fallen();
  run.start = motion.start(request, start);
  if (!run.start.isOk()) return run;
  const Eigen::Vector3d swing_start = rig_.sim().linkPose(d.forceSensor(swing).sole_frame).translation();
  const double wall0 = wallNow(), sim0 = rig_.sim().time();
  double press_wall = 0.0, press_sim = 0.0, off_wall = 0.0, off_sim = 0.0;
  double next = rig_.sim().time();
  const Leg support = otherLeg(swing);
  while (motion.active()) {
    const double now = rig_.sim().time();
    if (now + 1e-9 >= next) {
      next += update_period;
      const sc::PressState& p = host.press();
      sc::MotionInput in;
      in.time = now;
      in.force = p.force;
      in.position = p.position;
      in.fallen = host.fallen() || rig_.sim().fallen();
      in.balancer_aborted = p.aborted;
      in.balancer_abort = p.abort;
      in.reference_force = p.reference_force;
      in.zmp_offset = p.zmp_offset;
      in.zmp_valid = p.zmp_valid;
      const sc::MotionOutput& out = motion.update(in);
      if (out.balancer_changed) host.balance(out.balancer);
      if (out.stance_changed) host.stance(out.stance);
      if (out.end_stance) host.endStance();
      if (out.stage == sc::AscertainmentStage::kStepOn && press_wall == 0.0) {
        press_wall = wallNow();
        press_sim = now;
      }
      if (out.stage >= sc::AscertainmentStage::kReturn && off_wall == 0.0 && press_wall > 0.0) {
        off_wall = wallNow();
        off_sim = now;
      }
      if (!motion.active()) break;
    }
    rig_.sim().step();
    if (each_tick) each_tick();
    // The support foot's measured CoP against its sole while the swing foot is up or pressing.
    const sc::ControllerOutput& out = host.controller().output();
    const sc::AscertainmentStage stage = motion.stage();
    if (stage >= sc::AscertainmentStage::kStepOn && stage <= sc::AscertainmentStage::kStepOff) {
      const sc::FootZmp& f = out.balance.feet[index(support)];
      const Eigen::Isometry3d& s = host.estimate().sole[index(support)];
      if (f.contact) {
        const auto corners = sc::soleCorners(s, host.model().sole_size);
        const double margin = sc::signedDistance(sc::convexHull({corners.begin(), corners.end()}), f.zmp.head<2>());
        run.min_support_margin = std::min(run.min_support_margin, margin);
        run.max_support_cop_offset = std::max(run.max_support_cop_offset, (f.zmp.head<2>() - s.translation().head<2>()).norm());
      } else {
        run.min_support_margin = std::min(run.min_support_margin, -1.0);
      }
    }
    if (rig_.sim().fallen()) run.fallen = true;
    if (rig_.sim().time() - sim0 > 300.0) break;
  }
  run.wall_seconds = wallNow() - wall0;
  run.sim_seconds = rig_.sim().time() - sim0;
  if (press_wall > 0.0 && off_wall > 0.0) {
    run.check_wall_seconds = off_wall - press_wall;
    run.check_sim_seconds = off_sim - press_sim;
  }
  run.outcome = motion.outcome();
  run.samples = motion.samples();
  run.fallen = run.fallen || rig_.sim().fallen();
  run.end_sole_error = (rig_.sim().linkPose(d.forceSensor(swing).sole_frame).translation() - swing_start).norm();
  return run;
}

}  // namespace safe_locomotion::walking_test
