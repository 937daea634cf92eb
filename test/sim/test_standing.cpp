// Standing still on a flat floor with the joints held at the initial posture: the F/T sensors
// carry the robot's weight, the soles do not creep, nothing falls.
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace safe_locomotion::sim {
namespace {

struct StandingCase {
  const char* name;
  std::string solver;
  int grid;
  bool universal_joints;
  bool ball_joints;
  int iterations;  // quickstep iterations; 0: the default
};

std::ostream& operator<<(std::ostream& os, const StandingCase& c) { return os << c.name; }

class Standing : public ::testing::TestWithParam<StandingCase> {};

TEST_P(Standing, WeightOnSensorsAndNoDrift) {
  const StandingCase& c = GetParam();
  SimConfig config = test::quietConfig();
  config.solver = c.solver;
  config.robot.sole.grid_x = c.grid;
  config.robot.sole.grid_y = c.grid;
  config.universal_joints = c.universal_joints;
  config.ball_joints = c.ball_joints;
  if (c.iterations > 0) config.iterations = c.iterations;
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
  const double weight = sim.robotMass() * config.gravity;

  sim.run(1.0);  // settle onto the rubber and leg springs
  const Eigen::Vector3d l0 = sim.linkPose("l_sole").translation();
  const Eigen::Vector3d r0 = sim.linkPose("r_sole").translation();
  double worst_sum_error = 0.0;
  double worst_drift = 0.0;
  for (int i = 0; i < 90; ++i) {
    sim.run(0.1);
    const RobotState& state = sim.state();
    ASSERT_EQ(state.wrenches.size(), 2u);
    // Mean over the last step's sensors; the frames are flat, so z is vertical.
    const double fz = state.wrenches[0].force.z() + state.wrenches[1].force.z();
    worst_sum_error = std::max(worst_sum_error, std::abs(fz - weight) / weight);
    worst_drift = std::max({worst_drift, (sim.linkPose("l_sole").translation() - l0).norm(),
                            (sim.linkPose("r_sole").translation() - r0).norm()});
    ASSERT_FALSE(sim.fallen()) << c.name << " fell at t=" << sim.time();
  }
  EXPECT_LT(worst_sum_error, 0.01) << c.name << ": Fz_l + Fz_r vs M g = " << weight << " N";
  EXPECT_LT(worst_drift, 1e-3) << c.name << ": sole drift [m]";
  // Both feet loaded, roughly evenly.
  const RobotState& state = sim.state();
  EXPECT_GT(state.wrenches[0].force.z(), 0.35 * weight) << c.name;
  EXPECT_GT(state.wrenches[1].force.z(), 0.35 * weight) << c.name;
  EXPECT_EQ(sim.soleContactCount()[0], c.grid * c.grid) << c.name;
  EXPECT_EQ(sim.soleContactCount()[1], c.grid * c.grid) << c.name;
  // The servos hold the posture.
  EXPECT_LT((state.q - sim.jointReferences()).cwiseAbs().maxCoeff(), 2e-3) << c.name << " joint error [rad]";
  // The IMU reads gravity as the specific force (over 0.1 s: single steps carry the solver's
  // jitter, ~0.1 m/s^2).
  double specific_force = 0.0;
  for (int i = 0; i < 100; ++i) {
    sim.step();
    specific_force += sim.state().imu.linear_acceleration.norm() / 100.0;
  }
  EXPECT_NEAR(specific_force, config.gravity, 0.05) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Solvers, Standing,
                         ::testing::Values(StandingCase{"quickstep_3x3", "quickstep", 3, true, true, 0},
                                           StandingCase{"quickstep_2x2", "quickstep", 2, true, true, 0},
                                           // The cheapest iterations that keep these figures, with
                                           // ball hips and with hinge + universal hips.
                                           StandingCase{"quickstep_3x3_17_iterations", "quickstep", 3, true, true, 17},
                                           StandingCase{"quickstep_3x3_no_ball_15_iterations", "quickstep", 3, true, false, 15},
                                           // Two hinges per hip and ankle: 24 more joint rows in
                                           // 6-joint chains, which quickstep needs 50 iterations for.
                                           StandingCase{"quickstep_3x3_hinges_only", "quickstep", 3, false, false, 50},
                                           StandingCase{"worldstep_3x3", "world", 3, true, true, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

// Every link's simulated pose equals forward kinematics of the measured joint angles from the
// simulated root pose: joint signs, axes, universal-joint pairs and body placement agree with the
// URDF. The robot hangs in the rig so only the foot's weight loads the leg springs (< 0.5 mm).
TEST(Kinematics, SimulatedLinksMatchForwardKinematics) {
  // Ball hips + universal ankles (the default), universal hips and ankles, hinges only.
  for (const auto& [ball, universal] : {std::pair{true, true}, std::pair{false, true}, std::pair{false, false}}) {
    SimConfig config = test::quietConfig();
    config.universal_joints = universal;
    config.ball_joints = ball;
    // Hinges only: the 6-hinge leg chains agree with forward kinematics within 1 mrad from 50
    // quickstep iterations on (the merged joints need no more than the default).
    if (!universal) config.iterations = 50;
    config.start_clearance = 0.3;
    Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
    sim.setBaseFixed(true);
    const std::map<std::string, double> pose{{"l_hip_yaw_joint", 0.2},  {"l_hip_roll_joint", 0.15},
                                             {"l_hip_pitch_joint", -0.6}, {"l_knee_joint", 0.9},
                                             {"l_ankle_pitch_joint", -0.2}, {"l_ankle_roll_joint", -0.1},
                                             {"r_hip_roll_joint", -0.2},  {"r_ankle_roll_joint", 0.25}};
    for (const auto& [joint, q] : pose) ASSERT_TRUE(sim.setJointReference(joint, q)) << joint;
    sim.run(1.0);
    const RobotModel& model = sim.model();
    for (const auto& [joint, q] : pose) {
      EXPECT_NEAR(sim.state().q[model.dofIndex(joint)], q, 1e-3) << joint << " ball=" << ball << " universal=" << universal;
    }
    const std::vector<Eigen::Isometry3d> fk = model.forwardKinematics(sim.state().q);
    const Eigen::Isometry3d root = sim.linkPose("base_link");
    const std::vector<Eigen::Isometry3d> simulated = sim.linkPoses();
    for (std::size_t i = 0; i < fk.size(); ++i) {
      const Eigen::Isometry3d expected = root * fk[i];
      EXPECT_LT((simulated[i].translation() - expected.translation()).norm(), 1e-3)
          << model.links()[i].name << " ball=" << ball << " universal=" << universal;
      EXPECT_LT(Eigen::AngleAxisd(simulated[i].linear().transpose() * expected.linear()).angle(), 1e-3)
          << model.links()[i].name << " ball=" << ball << " universal=" << universal;
    }
  }
}

// Contact reduction (the corners carry a sole flat on one face) changes neither the load on a
// foot nor where on the sole it acts: over the slow fore-aft sway after touch-down, the left F/T
// force and centre of pressure with and without it agree on average and step by step.
TEST(Standing, ContactReductionKeepsForceAndCentreOfPressure) {
  struct Trace {
    std::vector<double> fz, cop_x;  // lfsensor Fz [N], -torque_y / Fz [m]
    int touching{0};
  };
  const auto stand = [](bool reduction) {
    SimConfig config = test::quietConfig();
    config.contact_reduction = reduction;
    Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
    sim.run(0.3);
    Trace t;
    for (int i = 0; i < 2000; ++i) {
      sim.step();
      const Wrench& w = sim.state().wrenches[0];
      t.fz.push_back(w.force.z());
      t.cop_x.push_back(-w.torque.y() / w.force.z());
    }
    t.touching = sim.soleContactCount()[0];
    EXPECT_FALSE(sim.fallen()) << "reduction=" << reduction;
    return t;
  };
  const Trace full = stand(false);
  const Trace reduced = stand(true);
  EXPECT_EQ(full.touching, 9);
  EXPECT_EQ(reduced.touching, 9) << "every point still counts as touching";
  const auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  const double cop_mean = mean(full.cop_x);
  double sway = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < full.cop_x.size(); ++i) {
    sway += std::pow(full.cop_x[i] - cop_mean, 2) / full.cop_x.size();
    difference += std::pow(full.cop_x[i] - reduced.cop_x[i], 2) / full.cop_x.size();
  }
  EXPECT_NEAR(mean(reduced.fz), mean(full.fz), 0.005 * mean(full.fz)) << "mean Fz [N]";
  EXPECT_NEAR(mean(reduced.cop_x), cop_mean, 1e-3) << "mean CoP x [m]";
  EXPECT_GT(std::sqrt(sway), 2e-3) << "the sway moves the CoP: the comparison can fail";
  EXPECT_LT(std::sqrt(difference), 0.5 * std::sqrt(sway)) << "RMS CoP difference [m] vs RMS sway";
}

TEST(Standing, TotalMassIsThePapers) {
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), test::flatScenario());
  EXPECT_NEAR(sim.robotMass(), 67.0, 0.5);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
