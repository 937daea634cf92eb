#include "sensor_errors.hpp"

namespace safe_locomotion::sim::detail {
namespace {

// A zero standard deviation draws nothing, so switching one error off leaves the others' streams
// (and a run's other noise) as they were.
void addGaussian(double sigma, std::mt19937_64& rng, Eigen::Vector3d& v) {
  if (!(sigma > 0.0)) return;
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < 3; ++i) v[i] += noise(rng);
}

}  // namespace

SensorBiases drawSensorBiases(const SimConfig& config, std::size_t force_sensors, std::mt19937_64& rng) {
  SensorBiases b;
  b.wrenches.resize(force_sensors);
  // The F/T offsets from a stream of their own (from the seed): switching them on leaves every other
  // noise of the run as it was, so a run with them differs from one without by the offsets alone.
  std::mt19937_64 ft_rng(static_cast<std::uint64_t>(config.seed) * 0x9E3779B97F4A7C15ull + 0x46542f4f6666ull);
  for (robot::Wrench& w : b.wrenches) {
    addGaussian(config.force_bias, ft_rng, w.force);
    addGaussian(config.torque_bias, ft_rng, w.torque);
  }
  addGaussian(config.gyro_bias, rng, b.gyro);
  addGaussian(config.accel_bias, rng, b.accel);
  return b;
}

void addWrenchErrors(const SimConfig& config, const robot::Wrench& bias, std::mt19937_64& rng, robot::Wrench& wrench) {
  wrench.force += bias.force;
  wrench.torque += bias.torque;
  addGaussian(config.force_noise, rng, wrench.force);
  addGaussian(config.torque_noise, rng, wrench.torque);
}

void addImuErrors(const SimConfig& config, const SensorBiases& biases, std::mt19937_64& rng, robot::ImuReading& imu) {
  imu.angular_velocity += biases.gyro;
  imu.linear_acceleration += biases.accel;
  addGaussian(config.gyro_noise, rng, imu.angular_velocity);
  addGaussian(config.accel_noise, rng, imu.linear_acceleration);
}

}  // namespace safe_locomotion::sim::detail
