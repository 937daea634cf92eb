// Same scenario and seed -> the same trajectory, bit for bit, even with two simulators stepping
// interleaved in one process; another seed changes the sensor noise.
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::sim {
namespace {

// Sways the knees so that contacts make and change; records both soles every step.
struct Recorder {
  std::vector<Eigen::Vector3d> left, right;
  std::vector<double> fz;
};

void swayAndRecord(Simulator& sim, Recorder& rec, int steps) {
  for (int i = 0; i < steps; ++i) {
    const double knee = 0.6 + 0.15 * std::sin(2.0 * M_PI * sim.time());
    for (const char* side : {"l", "r"}) {
      sim.setJointReference(std::string(side) + "_knee_joint", knee);
      sim.setJointReference(std::string(side) + "_hip_pitch_joint", -0.5 * knee);
      sim.setJointReference(std::string(side) + "_ankle_pitch_joint", -0.5 * knee);
    }
    sim.step();
    rec.left.push_back(sim.linkPose("l_sole").translation());
    rec.right.push_back(sim.linkPose("r_sole").translation());
    rec.fz.push_back(sim.state().wrenches[0].force.z());
  }
}

SimConfig noisyConfig() {
  SimConfig c;  // defaults: sensor noise on
  c.force_noise = 0.5;
  c.cameras_enabled = false;
  return c;
}

TEST(Determinism, SameSeedSameSoleTrajectoriesInterleaved) {
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  scenario::Scenario scene = test::flatScenario();
  scene.materials["crate"] = test::material("crate", 5, 5e4, 500, 0.6);
  scene.objects.push_back(test::box("crate", "crate", {0.2, 0.2, 0.2}, {0.5, 0.0, 0.1}, false, 3.0));
  Simulator a(model, noisyConfig(), scene);
  Simulator b(model, noisyConfig(), scene);
  Recorder ra, rb;
  for (int chunk = 0; chunk < 15; ++chunk) {  // interleaved: a, b, a, b, ...
    swayAndRecord(a, ra, 100);
    swayAndRecord(b, rb, 100);
    a.applyObjectForce("crate", {5.0, 2.0, 0.0}, {0.5, 0.0, 0.18});
    b.applyObjectForce("crate", {5.0, 2.0, 0.0}, {0.5, 0.0, 0.18});
  }
  ASSERT_EQ(ra.left.size(), rb.left.size());
  for (std::size_t i = 0; i < ra.left.size(); ++i) {
    ASSERT_EQ(ra.left[i], rb.left[i]) << "left sole differs at step " << i;
    ASSERT_EQ(ra.right[i], rb.right[i]) << "right sole differs at step " << i;
    ASSERT_EQ(ra.fz[i], rb.fz[i]) << "lfsensor differs at step " << i;
  }
  EXPECT_EQ(a.objectPose("crate").matrix(), b.objectPose("crate").matrix());
  // The sway really moved the soles' load (the test is not comparing two frozen states).
  const auto [lo, hi] = std::minmax_element(ra.fz.begin(), ra.fz.end());
  EXPECT_GT(*hi - *lo, 20.0);
}

TEST(Determinism, ResetReplaysAndAnotherSeedChangesNoise) {
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  Simulator sim(model, noisyConfig(), test::flatScenario());
  Recorder first, second, other;
  swayAndRecord(sim, first, 500);
  sim.reset();
  swayAndRecord(sim, second, 500);
  for (std::size_t i = 0; i < first.left.size(); ++i) {
    ASSERT_EQ(first.left[i], second.left[i]) << "after reset, step " << i;
    ASSERT_EQ(first.fz[i], second.fz[i]) << "after reset, step " << i;
  }
  sim.reset(test::flatScenario(), 1234);
  swayAndRecord(sim, other, 500);
  int differing = 0;
  for (std::size_t i = 0; i < first.fz.size(); ++i) differing += first.fz[i] != other.fz[i] ? 1 : 0;
  EXPECT_GT(differing, 400) << "a new seed should draw new force noise";
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
