// The robot-side ascertainment balancer on a linear spring foothold: Eq. 2 drives Eq. 1 (limited by
// Eq. 3-4), stepping on stops at the force limit, the three section III-B methods differ as the
// paper says, and every abort (stepping amount, collapse, F/T dropout) happens within one tick.
#include "safe_locomotion/control/force_balancer.hpp"

#include "safe_locomotion/control/cog_shift.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::control {
namespace {

constexpr double kDt = 0.001;

// A sole lowered at `speed` onto a spring of stiffness k whose surface is at height 0; stepping on
// stops when the balancer says so. The sole sits 0.30 m ahead of the support origin.
struct Press {
  ForceBalancer balancer;
  double k;
  double z{0.01};       // commanded = measured sole height [m]
  double speed{0.004};  // [m/s]
  double t{0.0};
  double collapse_at{1e9};  // [N] the spring gives way above this force
  bool collapsed{false};
  bool dropout{false};
  double force() const { return collapsed ? 0.0 : std::max(0.0, -z * k); }
  const BalancerOutput& tick(double floor = -0.012) {
    BalancerInput in;
    in.time = t;
    in.swing = Eigen::Vector2d(0.30, 0.0);
    in.force = force();
    in.force_fresh = !dropout;
    in.commanded_height = z;
    in.measured_height = z;
    const BalancerOutput& out = balancer.update(in);
    if (!out.stop_stepping && !out.aborted) z = std::max(floor, z - speed * kDt);
    if (force() > collapse_at) collapsed = true;
    t += kDt;
    return out;
  }
};

BalancerParameters parameters() { return BalancerParameters{}; }

BalancerCommand command(BalancerPhase phase, BalanceMethod method, double reference_force, double release_time) {
  BalancerCommand c;
  c.phase = phase;
  c.method = method;
  c.reference_force = reference_force;
  c.release_time = release_time;
  return c;
}

TEST(ForceBalancer, ShiftsTheCogByEquationOneForTheUpdatedReference) {
  Press p{ForceBalancer(parameters()), 1.0e4};
  ASSERT_EQ(p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, 0.0, 5.0), 0.0), "");
  for (int i = 0; i < 15000; ++i) {
    const BalancerOutput& out = p.tick();
    const Eigen::Vector2d expected = cogShift(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.30, 0.0), out.reference_force,
                                              67.0, 9.80665);
    ASSERT_NEAR(out.cog_offset.x(), std::min(expected.x(), 0.04), 1e-12) << "t " << p.t;
    ASSERT_FALSE(out.aborted) << out.abort.message;
  }
  // A 1e4 N/m sponge pressed 12 mm gives 120 N, more than f_ref^max = 100 N: stepping stopped there.
  EXPECT_TRUE(p.balancer.output().stop_stepping);
  EXPECT_NEAR(p.force(), 100.0, 3.0) << "the low-passed force (50 ms) reached 100 N";
  // f_ref has converged to the actual force (K = 0.02 at 50 Hz: 1 s time constant) and Eq. 3-4 limit
  // the shift: 100 N x 0.30 m / 657 N = 45.7 mm, limited to 40 mm.
  EXPECT_NEAR(p.balancer.output().reference_force, std::min(100.0, p.force()), 1.0);
  EXPECT_NEAR(p.balancer.output().cog_offset.norm(), 0.04, 1e-9);
}

TEST(ForceBalancer, ReleaseReturnsTheCogLinearlyWithoutK) {
  Press p{ForceBalancer(parameters()), 2.0e4};
  p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, 0.0, 5.0), 0.0);
  for (int i = 0; i < 10000; ++i) p.tick();
  const double f0 = p.balancer.output().reference_force;
  ASSERT_GT(f0, 50.0);
  ASSERT_EQ(p.balancer.command(command(BalancerPhase::kRelease, BalanceMethod::kPositionAndForce, 0.0, 4.0), p.t), "");
  const double t0 = p.t;
  for (int i = 0; i < 2000; ++i) p.tick();
  EXPECT_NEAR(p.balancer.output().reference_force, f0 * (1.0 - (p.t - kDt - t0) / 4.0), 0.1);
  for (int i = 0; i < 2100; ++i) p.tick();
  EXPECT_EQ(p.balancer.output().reference_force, 0.0);
  EXPECT_TRUE(p.balancer.output().cog_offset.isZero());
  EXPECT_EQ(p.balancer.current().phase, BalancerPhase::kIdle);
}

TEST(ForceBalancer, PositionOnlyKeepsTheCogForceOnlyShiftsItAtOnce) {
  Press a{ForceBalancer(parameters()), 1.36e5};
  a.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionOnly, 0.0, 5.0), 0.0);
  for (int i = 0; i < 8000; ++i) EXPECT_TRUE(a.tick().cog_offset.isZero());
  // Position only: nothing stops the sole on the hard foothold: 12 mm x 1.36e5 N/m.
  EXPECT_NEAR(a.force(), 0.012 * 1.36e5, 1.0);
  Press b{ForceBalancer(parameters()), 1.36e5};
  b.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kForceOnly, 0.0, 5.0), 0.0);
  for (int i = 0; i < 600; ++i) b.tick();
  EXPECT_EQ(b.force(), 0.0) << "not touching yet";
  EXPECT_NEAR(b.balancer.output().cog_offset.norm(), 0.04, 1e-9) << "shifted for 150 N before any force";
}

TEST(ForceBalancer, ForceOnlyOnASoftFootholdTripsTheSteppingGuard) {
  Press p{ForceBalancer(parameters()), 5.0e3};
  p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kForceOnly, 0.0, 5.0), 0.0);
  for (int i = 0; i < 20000 && !p.balancer.output().aborted; ++i) p.tick(-0.05);
  ASSERT_TRUE(p.balancer.output().aborted);
  EXPECT_EQ(p.balancer.output().abort.code, StatusCode::kSteppingLimit) << p.balancer.output().abort.message;
  EXPECT_LT(p.force(), 150.0);
}

TEST(ForceBalancer, CollapseAbortsWithinTheForceFilterTime) {
  Press p{ForceBalancer(parameters()), 2.0e4};
  p.collapse_at = 60.0;
  p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, 0.0, 5.0), 0.0);
  int ticks_after = -1;
  for (int i = 0; i < 10000; ++i) {
    const bool was = p.collapsed;
    p.tick();
    if (was && ticks_after < 0) ticks_after = 0;
    if (ticks_after >= 0 && !p.balancer.output().aborted) ++ticks_after;
    if (p.balancer.output().aborted) break;
  }
  ASSERT_TRUE(p.balancer.output().aborted);
  EXPECT_EQ(p.balancer.output().abort.code, StatusCode::kFootholdCollapsed) << p.balancer.output().abort.message;
  // The low-passed force (50 ms) falls below half its peak 35 ms after the collapse.
  EXPECT_LE(ticks_after, 40) << "reacted within the force filter's time";
  EXPECT_GE(ticks_after, 30);
  // The COG goes back over abort_time.
  for (int i = 0; i < 600; ++i) p.tick();
  EXPECT_TRUE(p.balancer.output().cog_offset.isZero());
  EXPECT_NE(p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, 0.0, 5.0), p.t), "")
      << "no press while the abort is in force";
  EXPECT_EQ(p.balancer.command(command(BalancerPhase::kIdle, BalanceMethod::kPositionAndForce, 0.0, 5.0), p.t), "");
  EXPECT_FALSE(p.balancer.output().aborted);
}

TEST(ForceBalancer, SensorDropoutAbortsAfterTheTimeout) {
  Press p{ForceBalancer(parameters()), 2.0e4};
  p.balancer.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, 0.0, 5.0), 0.0);
  for (int i = 0; i < 4000; ++i) p.tick();
  p.dropout = true;
  const double t0 = p.t;
  while (!p.balancer.output().aborted && p.t < t0 + 1.0) p.tick();
  EXPECT_EQ(p.balancer.output().abort.code, StatusCode::kSensorTimeout);
  EXPECT_NEAR(p.t - t0, 0.02 + kDt, 1.5 * kDt);  // the sensor_timeout, give or take a tick
}

TEST(ForceBalancer, RejectsBadParametersAndCommands) {
  BalancerParameters p;
  p.zmp.forward.limit = 0.1;
  EXPECT_THROW(ForceBalancer{p}, std::invalid_argument);
  p = {};
  p.contact_threshold = 200.0;
  EXPECT_NE(validate(p), "");
  ForceBalancer b;
  EXPECT_NE(b.command(command(BalancerPhase::kRelease, BalanceMethod::kPositionAndForce, 0.0, 5.0), 0.0), "");
  EXPECT_NE(b.command(command(BalancerPhase::kPress, BalanceMethod::kPositionAndForce, std::nan(""), 5.0), 0.0), "");
  EXPECT_NE(b.command(command(BalancerPhase::kPress, static_cast<BalanceMethod>(7), 0.0, 5.0), 0.0), "");
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
