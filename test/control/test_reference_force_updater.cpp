// Eq. 2 (reference force update): the update law itself, its rate, the clamp and the guard against
// negative growth, the start blend, the release "without K", and that the result does not depend
// on how often the control loop calls it.
#include "safe_locomotion/control/reference_force_updater.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

TEST(ReferenceForceStep, IsEquationTwo) {
  EXPECT_DOUBLE_EQ(referenceForceStep(10.0, 60.0, 0.02), 10.0 + 0.02 * 50.0);
  EXPECT_DOUBLE_EQ(referenceForceStep(80.0, 60.0, 0.5), 70.0);
}

TEST(ReferenceForceUpdater, ConvergesGeometricallyAtTheUpdateRate) {
  ReferenceForceParameters p;  // K 0.02 at 50 Hz
  p.blend_time = 0.0;
  ReferenceForceUpdater u(p);
  u.start(0.0);
  // 1 kHz control loop, constant 80 N: after t seconds, n = floor(50 t) + 1 updates.
  for (int k = 0; k <= 2000; ++k) u.update(k * 0.001, 80.0);
  const long n = 101;  // t = 2 s: updates at 0, 0.02, ..., 2.00
  EXPECT_EQ(u.updates(), n);
  EXPECT_NEAR(u.reference(), 80.0 * (1.0 - std::pow(0.98, static_cast<double>(n))), 1e-9);
}

TEST(ReferenceForceUpdater, SameResultWhateverTheCallRate) {
  ReferenceForceParameters p;
  const auto force = [](double t) { return t < 1.0 ? 0.0 : std::min(100.0, 40.0 * (t - 1.0)); };
  double results[3];
  const double periods[3] = {0.001, 0.004, 0.02};
  for (int i = 0; i < 3; ++i) {
    ReferenceForceUpdater u(p);
    u.start(0.0);
    // The force is sampled at each update instant: callers pass the force of that instant.
    const double dt = periods[i];
    for (int k = 0; k * dt <= 6.0 + 1e-12; ++k) u.update(k * dt, force(std::floor(k * dt / 0.02 + 1e-9) * 0.02));
    results[i] = u.output();
  }
  EXPECT_NEAR(results[1], results[0], 1e-9 * results[0]);
  EXPECT_NEAR(results[2], results[0], 1e-9 * results[0]);
  EXPECT_GT(results[0], 50.0);
}

TEST(ReferenceForceUpdater, NeverNegativeAndNeverAboveTheLimit) {
  ReferenceForceParameters p;
  p.gain = 0.5;
  p.max_force = 60.0;
  p.blend_time = 0.0;
  ReferenceForceUpdater u(p);
  u.start(0.0);
  for (int k = 0; k < 100; ++k) u.update(k * 0.02, -50.0);  // a pulling reading counts as 0
  EXPECT_EQ(u.reference(), 0.0);
  for (int k = 100; k < 200; ++k) u.update(k * 0.02, 500.0);
  EXPECT_DOUBLE_EQ(u.reference(), 60.0);
  u.update(200 * 0.02, std::nan(""));  // ignored: the last valid force is used
  EXPECT_DOUBLE_EQ(u.reference(), 60.0);
}

TEST(ReferenceForceUpdater, BlendsInAndReleasesLinearlyWithoutK) {
  ReferenceForceParameters p;
  p.gain = 1.0;  // f_ref = f_act at once
  p.blend_time = 1.0;
  ReferenceForceUpdater u(p);
  u.start(0.0);
  EXPECT_NEAR(u.update(0.5, 80.0), 40.0, 1e-9);
  EXPECT_NEAR(u.update(1.0, 80.0), 80.0, 1e-9);
  u.release(2.0, 4.0);
  EXPECT_TRUE(u.releasing());
  EXPECT_NEAR(u.update(3.0, 200.0), 60.0, 1e-9);  // the force no longer matters
  EXPECT_NEAR(u.update(5.0, 0.0), 20.0, 1e-9);
  EXPECT_NEAR(u.update(6.0, 0.0), 0.0, 1e-12);
  EXPECT_FALSE(u.active());
}

TEST(ReferenceForceUpdater, RejectsBadParameters) {
  ReferenceForceParameters p;
  p.gain = 0.0;
  EXPECT_THROW(ReferenceForceUpdater{p}, std::invalid_argument);
  p.gain = 1.5;
  EXPECT_NE(validate(p), "");
  p = {};
  p.update_rate = -1.0;
  EXPECT_NE(validate(p).find("update_rate"), std::string::npos);
  p = {};
  p.max_force = std::nan("");
  EXPECT_NE(validate(p).find("max_force"), std::string::npos);
  EXPECT_EQ(validate(ReferenceForceParameters{}), "");
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
