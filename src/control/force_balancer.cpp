#include "safe_locomotion/control/force_balancer.hpp"

#include "safe_locomotion/control/cog_shift.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

const char* toString(BalanceMethod method) {
  switch (method) {
    case BalanceMethod::kPositionAndForce: return "position_and_force";
    case BalanceMethod::kPositionOnly: return "position_only";
    case BalanceMethod::kForceOnly: return "force_only";
  }
  return "unknown";
}

bool parseBalanceMethod(const std::string& text, BalanceMethod* method) {
  for (BalanceMethod m : {BalanceMethod::kPositionAndForce, BalanceMethod::kPositionOnly, BalanceMethod::kForceOnly}) {
    if (text == toString(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

const char* toString(BalancerPhase phase) {
  switch (phase) {
    case BalancerPhase::kIdle: return "idle";
    case BalancerPhase::kPress: return "press";
    case BalancerPhase::kRelease: return "release";
  }
  return "unknown";
}

std::string validate(const BalancerParameters& p) {
  if (std::string e = validate(p.force); !e.empty()) return e;
  if (std::string e = validate(p.stepping); !e.empty()) return e;
  if (!positive(p.contact_threshold)) return "balancer: contact_threshold F_th must be > 0 [N]";
  if (!(p.contact_threshold < p.force.max_force))
    return "balancer: contact_threshold F_th must be below the reference force limit max_force [N]";
  if (!positive(p.force_only_reference)) return "balancer: force_only_reference must be > 0 [N]";
  if (!(std::isfinite(p.force_filter_time) && p.force_filter_time >= 0.0 && p.force_filter_time <= 1.0))
    return "balancer: force_filter_time must be in [0, 1] [s]";
  if (!(p.collapse_ratio > 0.0 && p.collapse_ratio < 1.0)) return "balancer: collapse_ratio must be in (0, 1) [-]";
  if (!(std::isfinite(p.collapse_min_peak) && p.collapse_min_peak > p.contact_threshold))
    return "balancer: collapse_min_peak must be > contact_threshold [N]";
  if (!positive(p.sensor_timeout)) return "balancer: sensor_timeout must be > 0 [s]";
  if (!positive(p.abort_time)) return "balancer: abort_time must be > 0 [s]";
  if (!positive(p.mass)) return "balancer: mass must be > 0 [kg]";
  if (!positive(p.gravity)) return "balancer: gravity must be > 0 [m/s^2]";
  if (!(p.force.max_force < p.mass * p.gravity)) return "balancer: max_force must be below the robot's weight M g [N]";
  return validate(p.zmp, p.force.max_force, p.mass, p.gravity);
}

ForceBalancer::ForceBalancer(const BalancerParameters& parameters)
    : parameters_(parameters), updater_(parameters.force), guard_(parameters.stepping) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
}

void ForceBalancer::reset() {
  command_ = BalancerCommand{};
  output_ = BalancerOutput{};
  updater_.reset();
  guard_.reset();
  ramping_ = false;
}

std::string ForceBalancer::command(const BalancerCommand& c, double time) {
  if (!std::isfinite(time)) return "balancer: time is not finite";
  if (!(std::isfinite(c.reference_force) && c.reference_force >= 0.0 && c.reference_force < parameters_.mass * parameters_.gravity))
    return "balancer: reference_force must be in [0, M g) [N]";
  if (!(std::isfinite(c.release_time) && c.release_time >= 0.0 && c.release_time <= 60.0))
    return "balancer: release_time must be in [0, 60] [s]";
  if (c.method != BalanceMethod::kPositionAndForce && c.method != BalanceMethod::kPositionOnly &&
      c.method != BalanceMethod::kForceOnly)
    return "balancer: unknown balance method";
  switch (c.phase) {
    case BalancerPhase::kIdle:
      reset();
      return "";
    case BalancerPhase::kPress:
      if (output_.aborted) return "balancer: an abort is in force (" + output_.abort.message + "); command idle first";
      if (command_.phase == BalancerPhase::kPress && c.method == command_.method) return "";  // a repeated press goes on
      command_ = c;
      output_ = BalancerOutput{};
      updater_.start(time);
      guard_.reset();
      press_start_ = time;
      last_fresh_ = time;
      last_time_ = time;
      ramping_ = false;
      return "";
    case BalancerPhase::kRelease:
      if (command_.phase != BalancerPhase::kPress) {
        if (command_.phase == BalancerPhase::kRelease || output_.aborted) return "";
        return "balancer: release without a press";
      }
      command_.phase = BalancerPhase::kRelease;
      command_.release_time = c.release_time;
      ramp_start_ = time;
      ramp_duration_ = c.release_time;
      ramp_from_ = output_.reference_force;
      ramping_ = true;
      return "";
  }
  return "balancer: unknown phase";
}

void ForceBalancer::abort(double time, StatusCode code, const std::string& message) {
  if (output_.aborted) return;
  output_.aborted = true;
  output_.abort = {code, message};
  ramp_start_ = time;
  ramp_duration_ = parameters_.abort_time;
  ramp_from_ = output_.reference_force;
  ramping_ = true;
}

const BalancerOutput& ForceBalancer::update(const BalancerInput& in) {
  if (command_.phase == BalancerPhase::kIdle) {
    output_.cog_offset.setZero();
    output_.reference_force = 0.0;
    return output_;
  }
  const double force = std::isfinite(in.force) ? in.force : 0.0;
  if (in.force_fresh && std::isfinite(in.force)) last_fresh_ = in.time;
  if (in.time - last_fresh_ > parameters_.sensor_timeout) {
    char text[160];
    std::snprintf(text, sizeof text, "the pressing foot's F/T stream stopped for %.0f ms (limit %.0f ms)",
                  (in.time - last_fresh_) * 1e3, parameters_.sensor_timeout * 1e3);
    abort(in.time, StatusCode::kSensorTimeout, text);
  }
  output_.direction = steppingDirection(in.support_origin, in.support_yaw, in.swing);
  const double dt = std::max(0.0, in.time - last_time_);
  last_time_ = in.time;
  const double alpha = parameters_.force_filter_time > 0.0 ? 1.0 - std::exp(-dt / parameters_.force_filter_time) : 1.0;
  output_.filtered_force += alpha * (force - output_.filtered_force);
  const double filtered = output_.filtered_force;
  if (command_.phase == BalancerPhase::kPress && !output_.aborted) {
    output_.peak_force = std::max(output_.peak_force, filtered);
    // The foothold gave way: the force collapses while the sole is held or still pressing.
    if (output_.peak_force > parameters_.collapse_min_peak && filtered < parameters_.collapse_ratio * output_.peak_force) {
      char text[200];
      std::snprintf(text, sizeof text, "the foothold gave way: F_z fell from its peak %.1f N to %.1f N", output_.peak_force, filtered);
      abort(in.time, StatusCode::kFootholdCollapsed, text);
    }
    if (!output_.aborted && guard_.update(in.commanded_height, in.measured_height, force > parameters_.contact_threshold))
      abort(in.time, StatusCode::kSteppingLimit, "stepping on stopped: " + guard_.reason());
  }
  double reference = 0.0;
  if (ramping_) {
    const double s = ramp_duration_ > 0.0 ? std::clamp((in.time - ramp_start_) / ramp_duration_, 0.0, 1.0) : 1.0;
    reference = (1.0 - s) * ramp_from_;  // stepping off without K: linear to 0
  } else {
    switch (command_.method) {
      case BalanceMethod::kPositionAndForce:
        reference = updater_.update(in.time, force);  // Eq. 2
        break;
      case BalanceMethod::kForceOnly: {
        const double wanted = command_.reference_force > 0.0 ? command_.reference_force : parameters_.force_only_reference;
        const double blend = parameters_.force.blend_time > 0.0
                                 ? std::clamp((in.time - press_start_) / parameters_.force.blend_time, 0.0, 1.0)
                                 : 1.0;
        reference = blend * wanted;
        break;
      }
      case BalanceMethod::kPositionOnly:
        reference = 0.0;
        break;
    }
  }
  output_.reference_force = reference;
  // Stepping on stops at the force limit (the force-only method: at its reference force).
  if (command_.phase == BalancerPhase::kPress && !output_.aborted && !output_.stop_stepping) {
    if (command_.method == BalanceMethod::kPositionAndForce && filtered >= parameters_.force.max_force)
      output_.stop_stepping = true;
    if (command_.method == BalanceMethod::kForceOnly &&
        filtered >= (command_.reference_force > 0.0 ? command_.reference_force : parameters_.force_only_reference))
      output_.stop_stepping = true;
  }
  // Eq. 1 around the support sole's origin, limited by x_Z^lim (Eq. 3-4).
  const Eigen::Vector2d shift = cogShift(in.support_origin, in.swing, reference, parameters_.mass, parameters_.gravity);
  output_.cog_offset = limitZmpShift(shift, in.support_yaw, parameters_.zmp);
  if (command_.phase == BalancerPhase::kRelease && ramping_ && in.time >= ramp_start_ + ramp_duration_) {
    command_.phase = BalancerPhase::kIdle;
    ramping_ = false;
  }
  return output_;
}

}  // namespace safe_locomotion::control
