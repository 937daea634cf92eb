#include "safe_locomotion/control/stepping_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace safe_locomotion::control {

std::string validate(const SteppingGuardParameters& p) {
  if (!(p.reference_amount > 0.0 && p.reference_amount < 0.1)) return "stepping guard: reference_amount must be in (0, 0.1) [m]";
  if (!(p.tolerance > 0.0 && p.tolerance < 0.1)) return "stepping guard: tolerance must be in (0, 0.1) [m]";
  return "";
}

SteppingGuard::SteppingGuard(const SteppingGuardParameters& parameters) : parameters_(parameters) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
}

void SteppingGuard::reset() {
  touched_ = tripped_ = false;
  reference_ = actual_ = 0.0;
  reason_.clear();
}

bool SteppingGuard::update(double commanded_height, double measured_height, bool contact) {
  if (tripped_) return true;
  if (!std::isfinite(commanded_height) || !std::isfinite(measured_height)) return false;
  if (!touched_) {
    if (!contact) return false;
    touched_ = true;
    contact_commanded_ = commanded_height;
    contact_measured_ = measured_height;
  }
  reference_ = std::clamp(contact_commanded_ - commanded_height, 0.0, parameters_.reference_amount);
  actual_ = contact_measured_ - measured_height;
  char text[256];
  if (actual_ > parameters_.reference_amount + parameters_.tolerance) {
    std::snprintf(text, sizeof text, "the sole sank %.1f mm below the contact point, more than the reference %.1f mm + %.1f mm",
                  actual_ * 1e3, parameters_.reference_amount * 1e3, parameters_.tolerance * 1e3);
    reason_ = text;
    tripped_ = true;
  } else if (std::abs(actual_ - reference_) > parameters_.tolerance) {
    std::snprintf(text, sizeof text, "the actual stepping amount %.1f mm departed from the reference %.1f mm by more than %.1f mm",
                  actual_ * 1e3, reference_ * 1e3, parameters_.tolerance * 1e3);
    reason_ = text;
    tripped_ = true;
  }
  return tripped_;
}

}  // namespace safe_locomotion::control
