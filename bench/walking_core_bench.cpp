// Cost of the walking controller's pure-math core per 1 kHz tick (run a Release build): preview gait
// generator, both legs' IK on urdf/chidori.urdf, balance monitor; plus the one-off Riccati/gain
// solve. Run from the package root. The in-simulation walking figures (steps per simulated second,
// sole error) belong to the simulator's walking benchmark. The last line is key=value pairs.
#include "safe_locomotion/control/balance_monitor.hpp"
#include "safe_locomotion/control/body_ik.hpp"
#include "safe_locomotion/control/gait_generator.hpp"
#include "safe_locomotion/control/walking_config.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace safe_locomotion::control;
using Clock = std::chrono::steady_clock;

namespace {

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

Eigen::Isometry3d sole(double x, double y) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << x, y, 0.0;
  return p;
}

}  // namespace

int main() {
  const WalkingControllerConfig config = loadWalkingControllerConfig("config/walking_controller.yaml");
  BodyModel body;
  body.legs = {legGeometryFromUrdf("urdf/chidori.urdf", Leg::kLeft), legGeometryFromUrdf("urdf/chidori.urdf", Leg::kRight)};
  body.cog_in_waist = config.cog_in_waist;

  const auto g0 = Clock::now();
  GaitGenerator generator(config.preview, config.gait);
  const double gains_ms = microseconds(Clock::now() - g0) / 1000.0;

  std::vector<Footstep> steps;
  for (int i = 0; i <= 10; ++i) {
    const Leg leg = i % 2 == 0 ? Leg::kRight : Leg::kLeft;
    steps.push_back({leg, sole(0.2 * std::min(i + 1, 10), leg == Leg::kLeft ? 0.1 : -0.1)});
  }
  double gait_us = 0.0, ik_us = 0.0, balance_us = 0.0, worst_tick_us = 0.0;
  long ticks = 0, ik_failures = 0;
  const int repetitions = 3;
  for (int rep = 0; rep < repetitions; ++rep) {
    if (!generator.start(sole(0, 0.1), sole(0, -0.1), steps).empty()) return 1;
    std::array<LegJoints, 2> seed{LegJoints::Zero(), LegJoints::Zero()};
    bool seeded = false;
    while (generator.active()) {
      const auto t0 = Clock::now();
      const BodyTarget& target = generator.step();
      const auto t1 = Clock::now();
      const BodyIkResult ik = solveBodyIk(target, body, config.ik, seeded ? &seed : nullptr);
      const auto t2 = Clock::now();
      std::array<FootWrench, 2> feet;
      for (std::size_t j = 0; j < 2; ++j) {
        feet[j].sole_pose = target.sole[j];
        feet[j].sensor_pose = target.sole[j] * Eigen::Translation3d(0.0, 0.0, 0.06);
        feet[j].force << 0.0, 0.0, target.support[j] ? 330.0 : 0.0;
      }
      const BalanceState balance = evaluateBalance(feet, config.balance);
      const auto t3 = Clock::now();
      if (!ik.ok()) ++ik_failures;
      seed = {ik.legs[0].joints, ik.legs[1].joints};
      seeded = balance.valid || seeded;
      gait_us += microseconds(t1 - t0);
      ik_us += microseconds(t2 - t1);
      balance_us += microseconds(t3 - t2);
      worst_tick_us = std::max(worst_tick_us, microseconds(t3 - t0));
      ++ticks;
    }
  }
  const double n = static_cast<double>(ticks);
  const double per_tick = (gait_us + ik_us + balance_us) / n;
  const double period_us = config.preview.dt * 1e6;
  std::printf("control period %.1f us, preview horizon %d samples, %ld ticks (%d walks of 10 steps)\n", period_us,
              generator.controller().previewLength(), ticks, repetitions);
  std::printf("gait %.2f us, IK (both legs) %.2f us, balance %.2f us per tick; worst tick %.1f us\n", gait_us / n,
              ik_us / n, balance_us / n, worst_tick_us);
  std::printf("controller uses %.2f %% of its period (%.0fx faster than real time)\n", 100.0 * per_tick / period_us,
              period_us / per_tick);
  std::printf("controller_us_per_tick=%.3f gait_us_per_tick=%.3f ik_us_per_tick=%.3f balance_us_per_tick=%.3f "
              "worst_tick_us=%.1f realtime_factor=%.0f gains_ms=%.2f preview_samples=%d ik_failures=%ld\n",
              per_tick, gait_us / n, ik_us / n, balance_us / n, worst_tick_us, period_us / per_tick, gains_ms,
              generator.controller().previewLength(), ik_failures);
  return ik_failures == 0 ? 0 : 2;
}
