#include "safe_locomotion/control/cop_stabilizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {

std::string validate(const CopStabilizerParameters& p) {
  if (!(p.dcm_gain == 0.0 || (p.dcm_gain > 1.0 && p.dcm_gain <= 10.0)))
    return "cop_stabilizer: dcm_gain must be 0 (off) or in (1, 10]";
  if (!(p.cop_gain >= 0.0 && p.cop_gain <= 1000.0)) return "cop_stabilizer: cop_gain must be in [0, 1000] [rad/(s m)]";
  if (!(p.return_time > 0.0 && std::isfinite(p.return_time)) || !(p.release_time > 0.0 && std::isfinite(p.release_time)))
    return "cop_stabilizer: return_time and release_time must be > 0 [s]";
  if (!(p.max_tilt > 0.0 && p.max_tilt <= 0.5)) return "cop_stabilizer: max_tilt must be in (0, 0.5] [rad]";
  if (!(p.cop_margin >= 0.0 && p.cop_margin < 0.05)) return "cop_stabilizer: cop_margin must be in [0, 0.05) [m]";
  if (!(p.velocity_filter_time >= 0.0 && std::isfinite(p.velocity_filter_time)))
    return "cop_stabilizer: velocity_filter_time must be >= 0 [s]";
  return "";
}

CopStabilizer::CopStabilizer(CopStabilizerParameters parameters) : parameters_(parameters) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
}

void CopStabilizer::reset() {
  have_com_ = false;
  com_velocity_.setZero();
  tilt_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

void CopStabilizer::measureCom(const Eigen::Vector3d& com, double dt) {
  if (!com.allFinite() || !(dt > 0.0)) return;
  if (have_com_) {
    const double alpha = parameters_.velocity_filter_time > 0.0 ? std::min(1.0, dt / parameters_.velocity_filter_time) : 1.0;
    com_velocity_ += alpha * ((com - com_) / dt - com_velocity_);
  }
  com_ = com;
  have_com_ = true;
}

const Eigen::Vector3d& CopStabilizer::update(std::size_t j, double dt, const BodyTarget& target, const SoleCopInput& input) {
  Eigen::Vector3d& tilt = tilt_.at(j);
  const bool active = enabled() && have_com_ && input.single_support && input.measured.contact;
  Eigen::Vector3d rate = -tilt / (input.measured.contact ? parameters_.return_time : parameters_.release_time);
  if (active) {
    const double height = std::max(0.3, target.cog.z() - target.zmp_reference.z());
    const double omega = std::sqrt(9.80665 / height);
    const Eigen::Vector3d error = ((com_ - input.measured_sole.translation()) - (target.cog - input.sole.translation())) +
                                  (com_velocity_ - target.cog_velocity) / omega;
    dcm_error_ = error.head<2>();
    // The desired CoP in the sole's frame, kept inside the sole: beyond its edge no tilt helps.
    const Eigen::Matrix3d axes = input.sole.linear();
    Eigen::Vector3d desired = axes.transpose() * (target.zmp_reference - input.sole.translation());
    desired.head<2>() += parameters_.dcm_gain * (axes.transpose().topLeftCorner<2, 2>() * dcm_error_);
    const Eigen::Vector2d half = 0.5 * input.sole_size - Eigen::Vector2d::Constant(parameters_.cop_margin);
    desired.x() = std::clamp(desired.x(), -half.x(), half.x());
    desired.y() = std::clamp(desired.y(), -half.y(), half.y());
    desired_cop_ = input.sole * Eigen::Vector3d(desired.x(), desired.y(), 0.0);
    const Eigen::Vector3d measured = axes.transpose() * (input.measured.zmp - input.sole.translation());
    // Pressing the sole's +x edge down (a turn about +y) moves the CoP to +x; the +y edge (a turn
    // about -x) to +y.
    const Eigen::Vector2d error_in_sole = desired.head<2>() - measured.head<2>();
    rate += parameters_.cop_gain * (axes * Eigen::Vector3d(-error_in_sole.y(), error_in_sole.x(), 0.0));
  }
  tilt += dt * rate;
  const double angle = tilt.norm();
  if (angle > parameters_.max_tilt) tilt *= parameters_.max_tilt / angle;
  return tilt;
}

}  // namespace safe_locomotion::control
