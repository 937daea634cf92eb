#include "safe_locomotion/control/stance_mode.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace safe_locomotion::control {
namespace {

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

// Moves `from` toward `to` by at most `max_step` along the straight line [m].
Eigen::Vector3d approachPosition(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double max_step) {
  const Eigen::Vector3d delta = to - from;
  const double distance = delta.norm();
  return distance <= max_step ? to : (from + delta * (max_step / distance)).eval();
}

// Rotates `from` toward `to` by at most `max_angle` along the geodesic [rad].
Eigen::Matrix3d approachRotation(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to, double max_angle) {
  const Eigen::Quaterniond q_from(from);
  const Eigen::Quaterniond q_to(to);
  const double angle = q_from.angularDistance(q_to);
  if (angle <= max_angle) return to;
  return q_from.slerp(max_angle / angle, q_to).normalized().toRotationMatrix();
}

}  // namespace

std::string validate(const StanceParameters& p) {
  if (!positiveFinite(p.dt)) return "dt must be a finite number > 0 [s]";
  if (!positiveFinite(p.max_linear_velocity)) return "max_linear_velocity must be a finite number > 0 [m/s]";
  if (!positiveFinite(p.max_angular_velocity)) return "max_angular_velocity must be a finite number > 0 [rad/s]";
  if (!positiveFinite(p.position_tolerance)) return "position_tolerance must be a finite number > 0 [m]";
  if (!positiveFinite(p.orientation_tolerance)) return "orientation_tolerance must be a finite number > 0 [rad]";
  if (!positiveFinite(p.max_cog_distance)) return "max_cog_distance must be a finite number > 0 [m]";
  if (!positiveFinite(p.max_sole_distance)) return "max_sole_distance must be a finite number > 0 [m]";
  return "";
}

StanceMode::StanceMode(const StanceParameters& parameters) : parameters_(parameters) {
  if (std::string error = validate(parameters); !error.empty()) throw std::invalid_argument("StanceMode: " + error);
}

std::string StanceMode::start(const BodyTarget& current) {
  if (!current.cog.allFinite()) return "current COG is not finite";
  if (!isValidPose(current.sole[0]) || !isValidPose(current.sole[1]))
    return "current sole poses must be finite rigid transforms";
  current_ = current;
  current_.time = 0.0;
  current_.cog_velocity.setZero();
  current_.cog_acceleration.setZero();
  current_.step_index = -1;
  current_.support = {true, true};
  target_ = StanceTarget{};
  target_.cog = current.cog;
  started_ = true;
  return "";
}

std::string StanceMode::command(const StanceTarget& target) {
  if (!started_) return "stance mode not started";
  if (!target.cog.allFinite()) return "COG target is not finite";
  // Quasi-static: a bound far above the defaults would move the COG faster than the preview-free
  // stance mode can balance (1e300 m/s jumped to the target in one tick).
  if (!(target.max_linear_velocity >= 0.0 && target.max_linear_velocity <= kMaxStanceLinearVelocity))
    return "max_linear_velocity must be in [0, 0.2] (0 = default) [m/s]";
  if (!(target.max_angular_velocity >= 0.0 && target.max_angular_velocity <= kMaxStanceAngularVelocity))
    return "max_angular_velocity must be in [0, 1] (0 = default) [rad/s]";
  Eigen::Vector3d support_centre = 0.5 * (current_.sole[0].translation() + current_.sole[1].translation());
  if (target.swing_leg) {
    if (*target.swing_leg != Leg::kLeft && *target.swing_leg != Leg::kRight) return "swing leg must be LEFT or RIGHT";
    // Handing the swing from one leg to the other directly would leave the first sole wherever it
    // is (perhaps in the air) as the new support: go through double support (no swing leg) first.
    if (target_.swing_leg && *target_.swing_leg != *target.swing_leg)
      return "swing leg cannot change from one leg to the other; command double support first";
    if (!isValidPose(target.swing_sole)) return "swing sole target must be a finite rigid transform";
    // A new swing leg may only start from where that sole is now; the support sole is the other one.
    support_centre = current_.sole[index(otherLeg(*target.swing_leg))].translation();
    const double reach = (target.swing_sole.translation() - support_centre).norm();
    if (reach > parameters_.max_sole_distance) {
      std::ostringstream message;
      message << "swing sole target is " << reach << " m from the support sole, more than max_sole_distance "
              << parameters_.max_sole_distance << " m";
      return message.str();
    }
  }
  const double offset = (target.cog.head<2>() - support_centre.head<2>()).norm();
  if (offset > parameters_.max_cog_distance) {
    std::ostringstream message;
    message << "COG target is " << offset << " m (horizontally) from the support, more than max_cog_distance "
            << parameters_.max_cog_distance << " m";
    return message.str();
  }
  // The horizontal distance bounds the target; its height too (a COG 1e300 m up was taken, and the
  // stance mode never converged: the robot stood in stance mode with its IK failing).
  const double rise = target.cog.z() - current_.cog.z();
  if (std::abs(rise) > kMaxStanceCogHeightChange) {
    std::ostringstream message;
    message << "COG target is " << rise << " m above the current COG; at most " << kMaxStanceCogHeightChange
            << " m up or down";
    return message.str();
  }
  target_ = target;
  return "";
}

const BodyTarget& StanceMode::step() {
  if (!started_) return current_;
  const double dt = parameters_.dt;
  const double v = target_.max_linear_velocity > 0.0 ? target_.max_linear_velocity : parameters_.max_linear_velocity;
  const double w = target_.max_angular_velocity > 0.0 ? target_.max_angular_velocity : parameters_.max_angular_velocity;

  const Eigen::Vector3d previous_cog = current_.cog;
  const Eigen::Vector3d previous_velocity = current_.cog_velocity;
  current_.cog = approachPosition(current_.cog, target_.cog, v * dt);
  current_.cog_velocity = (current_.cog - previous_cog) / dt;
  current_.cog_acceleration = (current_.cog_velocity - previous_velocity) / dt;
  current_.support = {true, true};
  double ground = 0.5 * (current_.sole[0].translation().z() + current_.sole[1].translation().z());
  if (target_.swing_leg) {
    Eigen::Isometry3d& sole = current_.sole[index(*target_.swing_leg)];
    sole.translation() = approachPosition(sole.translation(), target_.swing_sole.translation(), v * dt);
    sole.linear() = approachRotation(sole.linear(), target_.swing_sole.linear(), w * dt);
    current_.support[index(*target_.swing_leg)] = false;
    ground = current_.sole[index(otherLeg(*target_.swing_leg))].translation().z();
  }
  // Quasi-static: the ZMP is the COG's ground projection.
  current_.zmp_reference << current_.cog.head<2>(), ground;
  current_.model_zmp = current_.zmp_reference;
  current_.waist_yaw = meanYaw(yawOf(current_.sole[0]), yawOf(current_.sole[1]));
  current_.time += dt;
  return current_;
}

bool StanceMode::converged() const {
  if (!started_) return false;
  if ((current_.cog - target_.cog).norm() > parameters_.position_tolerance) return false;
  if (!target_.swing_leg) return true;
  const Eigen::Isometry3d& sole = current_.sole[index(*target_.swing_leg)];
  const Eigen::Quaterniond q(sole.linear());
  return (sole.translation() - target_.swing_sole.translation()).norm() <= parameters_.position_tolerance &&
         q.angularDistance(Eigen::Quaterniond(target_.swing_sole.linear())) <= parameters_.orientation_tolerance;
}

}  // namespace safe_locomotion::control
