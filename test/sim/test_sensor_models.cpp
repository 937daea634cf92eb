// The sensor models on top of the simulated truth: F/T and IMU noise of the configured standard
// deviation around a constant per-run bias, the same for the same seed, another for another seed;
// an F/T dropout holds the reading and its stamp for its interval; bad requests change nothing.
// Noise never reaches the physics without a controller, so a noisy and a quiet simulator with the
// same seed follow one trajectory and their readings differ by the sensor errors alone.
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace safe_locomotion::sim {
namespace {

// The shipped sensor model (its F/T biases on, as by default).
SimConfig noisyConfig(std::uint32_t seed) {
  SimConfig c;
  c.cameras_enabled = false;
  c.seed = seed;
  c.force_bias = 0.5;
  c.torque_bias = 0.02;
  return c;
}

SimConfig quietTwin(std::uint32_t seed) {
  SimConfig c = test::quietConfig();
  c.seed = seed;
  return c;
}

// Mean and standard deviation of (noisy - quiet) per axis, over `steps` steps after 0.5 s.
struct ErrorStats {
  Eigen::Vector3d force_mean{Eigen::Vector3d::Zero()}, force_std{Eigen::Vector3d::Zero()};
  Eigen::Vector3d torque_mean{Eigen::Vector3d::Zero()}, torque_std{Eigen::Vector3d::Zero()};
  Eigen::Vector3d gyro_mean{Eigen::Vector3d::Zero()}, gyro_std{Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_mean{Eigen::Vector3d::Zero()}, accel_std{Eigen::Vector3d::Zero()};
};

ErrorStats errors(std::uint32_t seed, int steps) {
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  Simulator noisy(model, noisyConfig(seed), test::flatScenario());
  Simulator quiet(model, quietTwin(seed), test::flatScenario());
  noisy.run(0.5);
  quiet.run(0.5);
  std::vector<Eigen::Vector3d> f, t, g, a;
  for (int i = 0; i < steps; ++i) {
    noisy.step();
    quiet.step();
    const RobotState& n = noisy.state();
    const RobotState& q = quiet.state();
    f.push_back(n.wrenches[0].force - q.wrenches[0].force);
    t.push_back(n.wrenches[0].torque - q.wrenches[0].torque);
    g.push_back(n.imu.angular_velocity - q.imu.angular_velocity);
    a.push_back(n.imu.linear_acceleration - q.imu.linear_acceleration);
  }
  const auto stats = [](const std::vector<Eigen::Vector3d>& x, Eigen::Vector3d& mean, Eigen::Vector3d& sd) {
    mean.setZero();
    for (const auto& v : x) mean += v / static_cast<double>(x.size());
    sd.setZero();
    for (const auto& v : x) sd += (v - mean).cwiseAbs2() / static_cast<double>(x.size() - 1);
    sd = sd.cwiseSqrt();
  };
  ErrorStats s;
  stats(f, s.force_mean, s.force_std);
  stats(t, s.torque_mean, s.torque_std);
  stats(g, s.gyro_mean, s.gyro_std);
  stats(a, s.accel_mean, s.accel_std);
  return s;
}

TEST(SensorModels, NoiseHasTheConfiguredSpreadAroundAConstantBias) {
  ASSERT_GT(SimConfig().force_noise, 0.0) << "F/T noise must be on by default";
  const SimConfig d = noisyConfig(1);
  const int n = 3000;
  const ErrorStats s = errors(1, n);
  for (int i = 0; i < 3; ++i) {
    // 3000 samples: the standard deviation's estimate is good to ~1.3 % (1 sigma).
    EXPECT_NEAR(s.force_std[i] / d.force_noise, 1.0, 0.06) << "force axis " << i;
    EXPECT_NEAR(s.torque_std[i] / d.torque_noise, 1.0, 0.06) << "torque axis " << i;
    EXPECT_NEAR(s.gyro_std[i] / d.gyro_noise, 1.0, 0.06) << "gyro axis " << i;
    EXPECT_NEAR(s.accel_std[i] / d.accel_noise, 1.0, 0.06) << "accel axis " << i;
  }
  // The biases: drawn with the configured spread, so not zero, and not wildly beyond it (5 sigma).
  EXPECT_GT(s.force_mean.norm(), 5 * d.force_noise / std::sqrt(n)) << "no force bias";
  EXPECT_GT(s.torque_mean.norm(), 5 * d.torque_noise / std::sqrt(n)) << "no torque bias";
  EXPECT_LT(s.force_mean.cwiseAbs().maxCoeff(), 5 * d.force_bias);
  EXPECT_GT(s.gyro_mean.norm(), 5 * d.gyro_noise / std::sqrt(n)) << "no gyro bias";
  EXPECT_LT(s.gyro_mean.cwiseAbs().maxCoeff(), 5 * d.gyro_bias);
  EXPECT_GT(s.accel_mean.norm(), 5 * d.accel_noise / std::sqrt(n)) << "no accelerometer bias";
  EXPECT_LT(s.accel_mean.cwiseAbs().maxCoeff(), 5 * d.accel_bias);
}

TEST(SensorModels, BiasIsConstantWithinARunAndDrawnFromTheSeed) {
  const ErrorStats first = errors(7, 1000);
  const ErrorStats again = errors(7, 1000);
  const ErrorStats other = errors(8, 1000);
  EXPECT_EQ(first.force_mean, again.force_mean) << "same seed, same sensor errors";
  EXPECT_EQ(first.gyro_mean, again.gyro_mean);
  // Another seed draws another bias: apart by far more than the means' own noise (0.45 N / sqrt(1000)).
  EXPECT_GT((first.force_mean - other.force_mean).norm(), 0.1);
  EXPECT_GT((first.gyro_mean - other.gyro_mean).norm(), 1e-4);
}

TEST(SensorModels, ForceSensorBiasesLeaveTheOtherNoiseAsItWas) {
  // The F/T offsets come from a stream of their own: with and without them, the same seed gives the
  // same IMU readings and the same F/T noise, the readings apart by one constant offset per sensor.
  const RobotModel model = RobotModel::fromFile(test::kUrdfPath);
  SimConfig without = noisyConfig(3);
  without.force_bias = without.torque_bias = 0.0;
  Simulator biased(model, noisyConfig(3), test::flatScenario());
  Simulator unbiased(model, without, test::flatScenario());
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (int i = 0; i < 500; ++i) {
    biased.step();
    unbiased.step();
    const RobotState& b = biased.state();
    const RobotState& u = unbiased.state();
    ASSERT_EQ(b.imu.angular_velocity, u.imu.angular_velocity) << "step " << i;
    ASSERT_EQ(b.imu.linear_acceleration, u.imu.linear_acceleration) << "step " << i;
    const Eigen::Vector3d d = b.wrenches[1].force - u.wrenches[1].force;
    if (i == 0) offset = d;
    ASSERT_LT((d - offset).norm(), 1e-9) << "step " << i << ": the F/T noise differs";
  }
  EXPECT_GT(offset.norm(), 0.05) << "a 0.5 N offset per axis was drawn";
}

TEST(SensorModels, WeightOnTheSensorsWithNoiseAndBias) {
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), noisyConfig(1), test::flatScenario());
  const double weight = sim.robotMass() * sim.config().gravity;
  sim.run(1.0);
  double sum = 0.0, worst = 0.0;
  const int samples = 9000;
  for (int i = 0; i < samples; ++i) {
    sim.step();
    const double fz = sim.state().wrenches[0].force.z() + sim.state().wrenches[1].force.z();
    sum += fz;
    worst = std::max(worst, std::abs(fz - weight) / weight);
  }
  EXPECT_NEAR(sum / samples / weight, 1.0, 0.01) << "mean Fz_l + Fz_r vs M g over 9 s";
  EXPECT_LT(worst, 0.015) << "worst single sample";
}

TEST(SensorModels, ForceDropoutHoldsReadingAndStampForItsInterval) {
  SimConfig config = noisyConfig(1);
  config.force_dropout_sensor = "rfsensor";
  config.force_dropout_start = 0.5005;  // between two steps: no rounding decides the interval's ends
  config.force_dropout_duration = 0.3;
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, test::flatScenario());
  sim.run(0.5);
  const double last_time = sim.state().wrench_time[1];
  const Eigen::Vector3d last_force = sim.state().wrenches[1].force;
  EXPECT_EQ(last_time, sim.time()) << "fresh before the dropout";
  for (int k = 0; k < 300; ++k) {  // the samples at 0.501 ... 0.800 s
    sim.step();
    const RobotState& s = sim.state();
    EXPECT_EQ(s.wrench_time[1], last_time) << "t=" << s.time;
    EXPECT_EQ(s.wrenches[1].force, last_force) << "t=" << s.time;
    EXPECT_EQ(s.wrench_time[0], s.time) << "the other sensor streams on";
  }
  sim.step();
  EXPECT_EQ(sim.state().wrench_time[1], sim.time()) << "streams again after the interval";
  EXPECT_NE(sim.state().wrenches[1].force, last_force);
}

TEST(SensorModels, BadDropoutRequestsAreRefused) {
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), noisyConfig(1), test::flatScenario());
  EXPECT_THROW(sim.setForceSensorDropout(2, 0.0, 1.0), std::out_of_range);
  EXPECT_THROW(sim.setForceSensorDropout(0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(sim.setForceSensorDropout(0, std::nan(""), 1.0), std::invalid_argument);
  sim.run(0.1);
  EXPECT_EQ(sim.state().wrench_time[0], sim.time()) << "a refused dropout changes nothing";
  SimConfig bad = noisyConfig(1);
  bad.force_dropout_sensor = "no_such_sensor";
  EXPECT_THROW(validate(bad), ConfigError);
  bad = noisyConfig(1);
  bad.force_noise = -1.0;
  EXPECT_THROW(validate(bad), ConfigError);
  bad = noisyConfig(1);
  bad.gyro_bias = std::nan("");
  EXPECT_THROW(validate(bad), ConfigError);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
