// In-simulation walking benchmark (run a Release build from the package root): the controller host
// (robot interface, state estimate, walking controller) walks 10 steps forward on
// config/worlds/flat.yaml through the same rig the walking tests use. Prints walking speed (steps per
// simulated second, start hold and settle excluded), the worst landed sole error (simulator's truth),
// the state estimate's error, the host's wall time per 1 kHz tick and the real-time factor. Then the
// step envelope's longest stride (the largest of 0.30, 0.25, 0.20 m ahead of the other foot that 10
// steps walk with every landing within 2 cm) and its speed against the 0.1 m strides' of the same
// run (walk_speed_ratio), the envelope's extreme steps (its corners, from standing and mid-walk),
// and the footstep planner's own plans of fig6.yaml and fig9.yaml walked end to end (Table IV's costs
// known): falls and worst landing. The last line is key=value pairs.
#include "envelope_trials.hpp"
#include "planned_walk.hpp"
#include "safe_locomotion/terrain/scenario_rasterizer.hpp"
#include "walking_rig.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace sc = safe_locomotion::control;
namespace wt = safe_locomotion::walking_test;
using Clock = std::chrono::steady_clock;

namespace {

struct Stride {
  bool ok{false};
  double worst{0.0};  // [m]
  double speed{0.0};  // [m/s], start hold, first shift and settle excluded
};

// Ten steps of `dx` ahead of the other foot, the last one brought beside, from standing.
Stride walkStride(double dx) {
  wt::WalkingRig rig(safe_locomotion::scenario::loadScenario("config/worlds/flat.yaml"));
  Stride result;
  if (!rig.standUp()) return result;
  std::vector<sc::Footstep> steps;
  double x = 0.0;
  for (int i = 0; i < 10; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    if (i < 9) x += dx;
    steps.push_back({leg, rig.odomFromMap() * wt::sole(x, leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  const double start = rig.sim().time();
  result.ok = rig.walk(steps) && rig.landings().size() == steps.size();
  for (const wt::Landing& l : rig.landings()) result.worst = std::max(result.worst, l.error());
  const sc::GaitParameters& g = rig.controller().config().gait;
  const double stepping = rig.sim().time() - start - g.start_hold_time - g.initial_double_support_time - g.settle_time;
  result.speed = x / stepping;
  result.ok = result.ok && result.worst < 0.02;
  return result;
}

// The planner's plan of a shipped world (Table IV's costs known) walked from its start.
safe_locomotion::walking_test::PlannedWalk walkWorld(const std::string& world) {
  namespace pl = safe_locomotion::planner;
  const auto scene = safe_locomotion::scenario::loadScenario("config/worlds/" + world + ".yaml");
  wt::WalkingRig rig(scene);
  if (!rig.standUp()) return {};
  pl::FootstepPlanner planner(pl::loadFootstepModel("config/chidori_footsteps.yaml"), pl::PlannerParameters{});
  return wt::planAndWalk(rig, planner, safe_locomotion::terrain::rasterizeScenario(scene), wt::knownCosts(scene),
                         {scene.goal->x, scene.goal->y, scene.goal->yaw}, world);
}

}  // namespace

int main() {
  wt::WalkingRig rig(safe_locomotion::scenario::loadScenario("config/worlds/flat.yaml"));
  if (!rig.runUntil([&] { return rig.controller().atRest(); }, 5.0)) return 1;

  const int n = 10;
  const double stride = 0.1;
  std::vector<sc::Footstep> steps;
  for (int i = 0; i < n; ++i) {
    const sc::Leg leg = i % 2 == 0 ? sc::Leg::kRight : sc::Leg::kLeft;
    steps.push_back({leg, wt::sole(stride * std::min(i + 1, n - 1), leg == sc::Leg::kLeft ? 0.1 : -0.1)});
  }
  const double host_before = rig.hostSeconds();
  const long ticks_before = rig.ticks();
  const double walk_start = rig.sim().time();
  const auto wall0 = Clock::now();
  const bool walked = rig.walk(steps);
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const double walk_time = rig.sim().time() - walk_start;

  const sc::GaitParameters& g = rig.controller().config().gait;
  // The part of the walk spent stepping: the plan minus its start hold, first shift and settle.
  const double stepping_time = walk_time - g.start_hold_time - g.initial_double_support_time - g.settle_time;
  double worst_mm = 0.0, worst_deg = 0.0, worst_estimate_mm = 0.0;
  for (const wt::Landing& l : rig.landings()) {
    worst_mm = std::max(worst_mm, 1000 * l.error());
    worst_deg = std::max(worst_deg, l.yawError() * 180 / M_PI);
    worst_estimate_mm = std::max(worst_estimate_mm, 1000 * l.estimateError());
  }
  const long ticks = rig.ticks() - ticks_before;
  const double us_per_tick = 1e6 * (rig.hostSeconds() - host_before) / std::max(1L, ticks);
  const bool ok = walked && !rig.sim().fallen() && rig.landings().size() == steps.size();
  std::printf("walk: %d steps of %.2f m stride, step_time %.2f s, %s\n", n, stride, g.step_time, ok ? "completed" : "FAILED");
  std::printf("  walk %.2f s simulated (%.2f s stepping) in %.2f s wall: real-time factor %.1f\n", walk_time,
              stepping_time, wall, walk_time / wall);
  std::printf("  worst landed sole error %.2f mm, %.2f deg (simulator truth); worst estimate error %.2f mm\n", worst_mm,
              worst_deg, worst_estimate_mm);
  std::printf("  controller host %.1f us per tick over %ld ticks (estimate, preview gait, 3 rounds of IK)\n",
              us_per_tick, ticks);
  // The baseline: the 0.1 m strides the walking tests used before the envelope was walked.
  const double baseline_speed = stride * (n - 1) / stepping_time;  // [m/s]
  std::printf("  %.3f m/s (the baseline of walk_speed_ratio)\n", baseline_speed);

  double max_forward = 0.0, speed = 0.0;
  for (double dx : {0.30, 0.25, 0.20}) {
    const Stride stride = walkStride(dx);
    std::printf("stride %.2f m: %s, worst landing %.2f mm, %.3f m/s\n", dx, stride.ok ? "walked" : "FAILED",
                1000 * stride.worst, stride.speed);
    if (stride.ok) {
      max_forward = dx;
      speed = stride.speed;
      break;
    }
  }
  // The envelope's corners, from standing and mid-walk (test_walking_envelope's trials).
  const auto model = safe_locomotion::planner::loadFootstepModel("config/chidori_footsteps.yaml");
  const auto corners = wt::envelopeCorners(model);
  int corner_failures = 0, corner_trials = 0;
  double corner_worst = 0.0;
  for (const bool mid_walk : {false, true}) {
    wt::WalkingRig corner_rig(wt::envelopeWorld());
    if (!corner_rig.standUp()) return 1;
    const wt::EnvelopeTrials trials = wt::walkEnvelopeTrials(corner_rig, model, corners, mid_walk, 0.02);
    for (const std::string& failure : trials.failures) std::printf("  envelope corner FAILED: %s\n", failure.c_str());
    std::printf("envelope corners %s: %d of %zu walked, worst landing %.2f mm\n", mid_walk ? "mid-walk" : "from standing",
                trials.trials, corners.size(), 1000 * trials.worst);
    corner_failures += static_cast<int>(trials.failures.size());
    corner_trials += trials.trials;
    corner_worst = std::max(corner_worst, trials.worst);
  }
  int falls = 0;
  double planned_worst = 0.0;
  for (const char* world : {"fig6", "fig9"}) {
    const auto planned_wall0 = Clock::now();
    const safe_locomotion::walking_test::PlannedWalk walk = walkWorld(world);
    const double planned_wall = std::chrono::duration<double>(Clock::now() - planned_wall0).count();
    falls += walk.fell || !walk.walked ? 1 : 0;
    planned_worst = std::max(planned_worst, walk.worst());
    std::printf("%s plan: %d steps, %s, %zu landed, worst landing %.2f mm, %.1f s simulated in %.2f s wall\n", world,
                walk.steps, walk.walked ? "walked" : walk.message.c_str(), walk.errors.size(), 1000 * walk.worst(),
                walk.walk_time, planned_wall);
  }
  std::printf("completed=%d steps=%d step_time_s=%.3f steps_per_sim_s=%.3f sole_error_mm=%.2f yaw_error_deg=%.2f "
              "estimate_error_mm=%.2f controller_us_per_tick=%.2f rtf=%.2f max_forward_m=%.2f planned_walk_falls=%d "
              "planned_walk_sole_error_mm=%.2f walk_speed_mps=%.3f walk_speed_ratio=%.2f envelope_corner_trials=%d "
              "envelope_corner_failures=%d envelope_corner_error_mm=%.2f\n",
              ok ? 1 : 0, n, g.step_time, n / stepping_time, worst_mm, worst_deg, worst_estimate_mm, us_per_tick,
              walk_time / wall, max_forward, falls, 1000 * planned_worst, speed, speed / baseline_speed, corner_trials,
              corner_failures, 1000 * corner_worst);
  return ok ? 0 : 1;
}
