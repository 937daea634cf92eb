// Robust location and spread of repeated measurements (how the database combines trials of a material).
#pragma once

#include <vector>

namespace safe_locomotion::safety {

/// Scale factor that makes the median absolute deviation estimate the standard deviation of a normal
/// distribution: 1 / Phi^-1(3/4).
constexpr double kMadToSigma = 1.4826;

/// Median of `values` (mean of the two middle values for an even count). Throws std::invalid_argument
/// when empty or when a value is not finite.
double median(std::vector<double> values);

/// Robust spread: kMadToSigma * median(|x - median(x)|), same unit as the values; 0 for one value.
/// Throws like median().
double robustSpread(const std::vector<double>& values);

}  // namespace safe_locomotion::safety
