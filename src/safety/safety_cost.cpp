#include "safe_locomotion/safety/safety_cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::safety {

std::string validate(const SafetyCostParameters& parameters) {
  if (!std::isfinite(parameters.weight) || parameters.weight <= 0.0) {
    return "safety cost weight w must be finite and > 0";
  }
  if (!std::isfinite(parameters.stiffness_offset) || parameters.stiffness_offset <= 0.0) {
    return "safety cost stiffness offset k_off must be finite and > 0 [N/m]";
  }
  return {};
}

double safetyCost(double stiffness, const SafetyCostParameters& parameters) {
  const std::string error = validate(parameters);
  if (!error.empty()) throw std::invalid_argument(error);
  if (!std::isfinite(stiffness) || stiffness <= 0.0) {
    throw std::invalid_argument("stiffness must be finite and > 0 [N/m], got " + std::to_string(stiffness));
  }
  // Eq. 6
  return std::max(0.0, -parameters.weight * std::log(stiffness / parameters.stiffness_offset));
}

}  // namespace safe_locomotion::safety
