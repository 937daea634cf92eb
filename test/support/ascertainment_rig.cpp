#include "ascertainment_rig.hpp"

#include "safe_locomotion/control/support_polygon.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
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

scenario::Scenario blockScene(const std::string& material, const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                              double* surface, double* k_true, bool flush, const std::string& world) {
  scenario::Scenario scene = pressScene(material, ContactArea::kWhole, surface, k_true, world);
  scenario::Object& b = scene.objects.front();
  b.size.x() = size.x();
  b.size.y() = size.y();
  b.pose.translation().head<2>() = centre;
  if (flush) {
    b.pose.translation().z() = -0.5 * b.size.z();
    if (surface) *surface = 0.0;
  }
  scene.name = "block_" + material;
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
  sc::AscertainmentMotion motion(config_.motion, config_.balancer, host.parameters().envelope, config_.estimator);
  sc::AscertainmentRequest request;
  request.swing_leg = swing;
  request.target = target;
  request.method = method;
  request.swing_height = swing_height_;
  sc::AscertainmentStart start;
  start.time = rig_.sim().time();
  start.soles = host.estimate().sole;
  start.cog = host.controller().output().target.cog;
  start.standing = host.controller().atRest() && !host.walking();
  start.fallen = host.fallen() || rig_.sim().fallen();
  run.start = motion.start(request, start);
  if (!run.start.isOk()) return run;
  const Eigen::Vector3d swing_start = rig_.sim().linkPose(d.forceSensor(swing).sole_frame).translation();
  const Eigen::Isometry3d support_start = rig_.sim().linkPose(d.forceSensor(otherLeg(swing)).sole_frame);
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
      if (abort_after_ >= 0.0 && press_sim > 0.0 && now >= press_sim + abort_after_) {
        motion.abort(now, abort_why_);
        abort_after_ = -1.0;
      }
      const sc::MotionOutput& out = motion.update(in);
      // This move's commands (due) and the next move's, which the host applies on its own clock.
      if (out.stance_changed || out.balancer_changed)
        host.schedule(out.command_time, out.stance_changed ? std::optional<sc::StanceTarget>(out.stance) : std::nullopt,
                      out.balancer_changed ? std::optional<sc::BalancerCommand>(out.balancer) : std::nullopt);
      if (out.has_next && schedule_ahead_)
        host.schedule(out.next.time, out.next.has_stance ? std::optional<sc::StanceTarget>(out.next.stance) : std::nullopt,
                      out.next.has_balancer ? std::optional<sc::BalancerCommand>(out.next.balancer) : std::nullopt);
      if (out.end_stance) host.endStance();
      if (std::getenv("RIG_DEBUG") && (out.stance_changed || out.balancer_changed))
        std::printf("support x %.4f y %.4f | t %.3f stage %d cmd_time %.3f stance %d (swing %d z %.4f) bal %d next %d @%.3f err '%s' mode %s\n",
                    rig_.sim().linkPose(d.forceSensor(otherLeg(swing)).sole_frame).translation().x(),
                    rig_.sim().linkPose(d.forceSensor(otherLeg(swing)).sole_frame).translation().y(), now,
                    static_cast<int>(out.stage), out.command_time, out.stance_changed,
                    out.stance.swing_leg ? static_cast<int>(*out.stance.swing_leg) : -1, out.stance.swing_sole.translation().z(),
                    out.balancer_changed ? static_cast<int>(out.balancer.phase) : -1, out.has_next, out.next.time,
                    host.scheduleError().c_str(), sc::toString(host.controller().mode()));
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
    {  // every F/T sample, as the node records each WrenchStamped with tf's sole height at its stamp
      const sc::PressState& p = host.press();
      motion.record({p.time, p.force, p.position, p.reference_force, p.zmp_offset, motion.stage()}, p.zmp_valid);
    }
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
    if (rig_.sim().fallen() && !run.fallen && std::getenv("RIG_DEBUG"))
      std::printf("fell at t %.3f in stage %s; press aborted %d (%s)\n", rig_.sim().time(), sc::toString(motion.stage()),
                  host.press().aborted, host.press().abort.message.c_str());
    if (rig_.sim().fallen()) run.fallen = true;
    if (rig_.sim().time() - sim0 > 300.0) break;
  }
  run.wall_seconds = wallNow() - wall0;
  run.sim_seconds = rig_.sim().time() - sim0;
  if (press_wall > 0.0 && off_wall > 0.0) {
    run.check_wall_seconds = off_wall - press_wall;
    run.check_sim_seconds = off_sim - press_sim;
  }
  rig_.sim().run(0.05);  // the endStance of the last update takes effect
  run.ended_standing = host.controller().mode() == sc::ControllerMode::kStanding && !rig_.sim().fallen();
  run.outcome = motion.outcome();
  run.samples = motion.samples();
  run.fallen = run.fallen || rig_.sim().fallen();
  {
    const Eigen::Vector3d swing_end = rig_.sim().linkPose(d.forceSensor(swing).sole_frame).translation();
    const Eigen::Vector3d support_end = rig_.sim().linkPose(d.forceSensor(otherLeg(swing)).sole_frame).translation();
    run.end_sole_error = ((swing_end - support_end) - (swing_start - support_start.translation())).norm();
    run.support_slip = (support_end - support_start.translation()).head<2>().norm();
  }
  if (std::getenv("RIG_DEBUG")) {
    const Eigen::Isometry3d se = rig_.sim().linkPose(d.forceSensor(otherLeg(swing)).sole_frame);
    std::printf("support start %.4f %.4f yaw %.4f end %.4f %.4f yaw %.4f\n", support_start.translation().x(),
                support_start.translation().y(), yawOf(support_start), se.translation().x(), se.translation().y(), yawOf(se));
    const Eigen::Vector3d e = rig_.sim().linkPose(d.forceSensor(swing).sole_frame).translation();
    std::printf("swing start %.4f %.4f %.4f end %.4f %.4f %.4f; estimated start %.4f %.4f now %.4f %.4f\n", swing_start.x(),
                swing_start.y(), swing_start.z(), e.x(), e.y(), e.z(), start.soles[index(swing)].translation().x(),
                start.soles[index(swing)].translation().y(), host.estimate().sole[index(swing)].translation().x(),
                host.estimate().sole[index(swing)].translation().y());
  }
  return run;
}

}  // namespace safe_locomotion::walking_test
