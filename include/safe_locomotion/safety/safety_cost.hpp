// Safety cost of a foothold from its stiffness (paper Eq. 6, Table II). ROS-free.
#pragma once

#include <string>

namespace safe_locomotion::safety {

/// Parameters of Eq. 6. Defaults are the paper's Table II.
struct SafetyCostParameters {
  double weight{5.0};               ///< w [-], > 0
  double stiffness_offset{4.5e4};   ///< k_off [N/m], > 0: stiffness at and above which the cost is 0
};

/// Empty string when valid, else a sentence saying which parameter is wrong.
std::string validate(const SafetyCostParameters& parameters);

/// Eq. 6: c_s = max(0, -w ln(k / k_off)). `stiffness` [N/m] must be finite and > 0
/// (throws std::invalid_argument otherwise, and on invalid parameters).
double safetyCost(double stiffness, const SafetyCostParameters& parameters = {});

}  // namespace safe_locomotion::safety
