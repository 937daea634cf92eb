// Errors of the robot's own sensors on top of the simulated truth (private to src/sim): white
// noise and a constant per-run bias of the F/T sensors and the IMU, drawn from the simulator's
// seeded generator, so a run is the same for the same seed.
#pragma once

#include "safe_locomotion/robot/robot_interface.hpp"
#include "safe_locomotion/sim/sim_config.hpp"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace safe_locomotion::sim::detail {

/// The constant offsets of one run: what is left of each sensor's zero after its calibration.
struct SensorBiases {
  std::vector<robot::Wrench> wrenches;  ///< per force sensor, in its frame [N], [N m]
  Eigen::Vector3d gyro{Eigen::Vector3d::Zero()};   ///< [rad/s]
  Eigen::Vector3d accel{Eigen::Vector3d::Zero()};  ///< [m/s^2]
};

/// Draws every bias (force_bias, torque_bias, gyro_bias, accel_bias: standard deviations).
SensorBiases drawSensorBiases(const SimConfig& config, std::size_t force_sensors, std::mt19937_64& rng);

/// Adds the bias and white noise (force_noise, torque_noise) to a true wrench.
void addWrenchErrors(const SimConfig& config, const robot::Wrench& bias, std::mt19937_64& rng, robot::Wrench& wrench);

/// Adds the bias and white noise (gyro_noise, accel_noise) to the IMU's rates and specific force.
void addImuErrors(const SimConfig& config, const SensorBiases& biases, std::mt19937_64& rng, robot::ImuReading& imu);

}  // namespace safe_locomotion::sim::detail
