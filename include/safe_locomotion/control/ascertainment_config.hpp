// Configuration of the foothold ascertainment (config/foothold_ascertainment.yaml): the motion
// generator's timing and geometry, the robot-side balancer (Eq. 1-4, guards) and the Eq. 5
// estimator's thresholds, with one YAML loader. ROS-free.
#pragma once

#include "safe_locomotion/control/ascertainment_motion.hpp"
#include "safe_locomotion/control/force_balancer.hpp"
#include "safe_locomotion/safety/stiffness_estimator.hpp"

#include <string>

namespace safe_locomotion::control {

/// The Eq. 5 estimator's thresholds for the ascertainment (the safety library's defaults but F_th
/// 20 N, a 15 N crossing band and 8 N of force noise allowed in the check window).
inline safety::StiffnessEstimatorParameters ascertainmentEstimatorDefaults() {
  safety::StiffnessEstimatorParameters e;
  e.contact_threshold = 20.0;
  e.crossing_force_band = 15.0;
  e.max_force_std = 8.0;
  return e;
}

struct AscertainmentConfig {
  MotionParameters motion;
  BalancerParameters balancer;
  safety::StiffnessEstimatorParameters estimator{ascertainmentEstimatorDefaults()};
  BalanceMethod method{BalanceMethod::kPositionAndForce};  ///< default balance method
};

/// Empty when valid (every part, Eq. 4 included), else the first reason.
std::string validate(const AscertainmentConfig& config);

/// Reads `path` over `config` (absent keys keep their value). Throws ConfigError naming the file,
/// key and line for unknown keys, wrong types, and for values validate() rejects (Eq. 4 with its
/// numbers); `config` is then unchanged.
void loadAscertainmentConfig(const std::string& path, AscertainmentConfig& config);
/// The same from YAML text (`name` in errors).
void loadAscertainmentConfigText(const std::string& text, const std::string& name, AscertainmentConfig& config);

}  // namespace safe_locomotion::control
