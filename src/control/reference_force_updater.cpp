#include "safe_locomotion/control/reference_force_updater.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {

std::string validate(const ReferenceForceParameters& p) {
  if (!(p.gain > 0.0 && p.gain <= 1.0)) return "reference force: gain K must be in (0, 1] [-]";
  if (!(p.update_rate > 0.0 && std::isfinite(p.update_rate))) return "reference force: update_rate must be > 0 [Hz]";
  if (!(p.blend_time >= 0.0 && std::isfinite(p.blend_time))) return "reference force: blend_time must be >= 0 [s]";
  if (!(p.max_force > 0.0 && std::isfinite(p.max_force))) return "reference force: max_force must be > 0 [N]";
  return "";
}

double referenceForceStep(double reference, double actual, double gain) {
  return reference + gain * (actual - reference);  // Eq. 2
}

ReferenceForceUpdater::ReferenceForceUpdater(const ReferenceForceParameters& parameters) : parameters_(parameters) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
}

void ReferenceForceUpdater::start(double time) {
  state_ = State::kUpdating;
  start_time_ = time;
  reference_ = previous_ = 0.0;
  output_ = 0.0;
  last_actual_ = 0.0;
  updates_ = 0;
}

void ReferenceForceUpdater::release(double time, double duration) {
  if (state_ == State::kIdle) return;
  state_ = State::kReleasing;
  release_time_ = time;
  release_duration_ = std::max(0.0, duration);
  release_from_ = output_;
}

void ReferenceForceUpdater::reset() {
  state_ = State::kIdle;
  reference_ = output_ = 0.0;
  updates_ = 0;
}

double ReferenceForceUpdater::update(double time, double actual) {
  if (std::isfinite(actual)) last_actual_ = actual;
  switch (state_) {
    case State::kIdle:
      output_ = 0.0;
      break;
    case State::kUpdating: {
      // Eq. 2 once per update period that has begun since the last call, on the force sampled now.
      const double period = 1.0 / parameters_.update_rate;
      const long due = static_cast<long>(std::floor((time - start_time_) / period + 1e-9)) + 1;
      const double sample = std::max(0.0, last_actual_);  // guard: no negative growth
      while (updates_ < due) {
        previous_ = reference_;
        reference_ = std::clamp(referenceForceStep(reference_, sample, parameters_.gain), 0.0, parameters_.max_force);
        ++updates_;
      }
      // Between two updates the output moves linearly from the previous f_ref to the new one, so the
      // COG of Eq. 1 moves smoothly at the control rate instead of in 1 / update_rate steps.
      const double since = (time - start_time_) / period - static_cast<double>(updates_ - 1);
      const double interpolated = previous_ + std::clamp(since, 0.0, 1.0) * (reference_ - previous_);
      const double blend = parameters_.blend_time > 0.0 ? std::clamp((time - start_time_) / parameters_.blend_time, 0.0, 1.0) : 1.0;
      output_ = blend * interpolated;
      break;
    }
    case State::kReleasing: {
      const double s = release_duration_ > 0.0 ? std::clamp((time - release_time_) / release_duration_, 0.0, 1.0) : 1.0;
      output_ = (1.0 - s) * release_from_;
      if (s >= 1.0) {
        state_ = State::kIdle;
        reference_ = output_ = 0.0;
      }
      break;
    }
  }
  return output_;
}

}  // namespace safe_locomotion::control
