#include "safe_locomotion/control/state_estimator.hpp"

#include "safe_locomotion/control/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_locomotion::control {

std::string validate(const EstimatorParameters& p) {
  if (!(p.contact_off >= 0.0 && p.contact_on > p.contact_off && std::isfinite(p.contact_on)))
    return "estimator: need 0 <= contact_off < contact_on [N]";
  if (!(p.anchor_handover_share >= 0.5 && p.anchor_handover_share <= 1.0))
    return "estimator: anchor_handover_share must be in [0.5, 1]";
  if (!(p.gyro_bias_time > 0.0 && std::isfinite(p.gyro_bias_time))) return "estimator: gyro_bias_time must be > 0 [s]";
  if (!(p.rest_rate >= 0.0 && std::isfinite(p.rest_rate))) return "estimator: rest_rate must be >= 0 [rad/s]";
  if (!(p.rest_time >= 0.0 && std::isfinite(p.rest_time))) return "estimator: rest_time must be >= 0 [s]";
  return "";
}

StateEstimator::StateEstimator(EstimatorModel model, EstimatorParameters parameters)
    : model_(std::move(model)), parameters_(parameters) {
  if (const std::string error = validate(parameters_); !error.empty()) throw std::invalid_argument(error);
  if (!(model_.leg_stiffness >= 0.0 && model_.leg_damping >= 0.0 && model_.rubber_stiffness >= 0.0 &&
        model_.rubber_damping >= 0.0))
    throw std::invalid_argument("estimator: stiffness and damping must be >= 0");
  for (const LegGeometry& leg : model_.legs)
    if (const std::string error = validate(leg); !error.empty()) throw std::invalid_argument("estimator: " + error);
}

Eigen::Isometry3d StateEstimator::deflected(Leg leg, const Eigen::Isometry3d& nominal, double deflection) const {
  if (deflection == 0.0) return nominal;
  const Eigen::Isometry3d& sensor_in_sole = model_.sensor_in_sole[index(leg)];
  return nominal * sensor_in_sole * Eigen::Translation3d(0.0, 0.0, deflection) * sensor_in_sole.inverse();
}

Eigen::Isometry3d StateEstimator::soleInWaist(Leg leg, const LegJoints& q, double deflection) const {
  return deflected(leg, legForwardKinematics(model_.legs[index(leg)], q), deflection);
}

namespace {

/// One spring-damper k x + c x' = F, advanced by dt exactly for a constant F (c = 0: x = F / k) [m].
double springStep(double x, double force, double stiffness, double damping, double dt) {
  if (stiffness <= 0.0) return 0.0;
  const double rest = std::max(0.0, force) / stiffness;  // a spring only pushes
  if (damping <= 0.0 || dt < 0.0) return rest;
  return rest + (x - rest) * std::exp(-dt * stiffness / damping);
}

// Angle of the twist about the world vertical in the swing-twist split of `rotation` [rad].
double twistAboutVertical(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q(rotation);
  return 2.0 * std::atan2(q.z(), q.w());
}

}  // namespace

void StateEstimator::filterSprings(double dt, const std::array<double, 2>& normal_force) {
  // Drive train and rubber are spring-dampers: their deflection lags the measured force by c / k
  // (39 ms and 13 ms on CHIDORI), which a static F / k would miss by millimetres while a foot unloads.
  const double step = springs_settled_ ? dt : -1.0;
  for (std::size_t j = 0; j < 2; ++j) {
    leg_deflection_[j] = springStep(leg_deflection_[j], normal_force[j], model_.leg_stiffness, model_.leg_damping, step);
    rubber_compression_[j] =
        springStep(rubber_compression_[j], normal_force[j], model_.rubber_stiffness, model_.rubber_damping, step);
  }
  springs_settled_ = true;
}

Eigen::Isometry3d StateEstimator::groundUnder(const Eigen::Isometry3d& sole, double compression) const {
  // The compressed rubber lets the sole frame (its bottom face) sink below the surface it stands on.
  return sole * Eigen::Translation3d(0.0, 0.0, compression);
}

std::string StateEstimator::reset(const std::array<Eigen::Isometry3d, 2>& soles) {
  if (!isValidPose(soles[0]) || !isValidPose(soles[1])) return "estimator: invalid start sole poses";
  anchor_ground_ = soles[0];  // the rubber's compression is taken from the first sample
  springs_settled_ = false;
  estimate_ = StateEstimate{};
  estimate_.anchor = Leg::kLeft;
  estimate_.sole = soles;
  heading_tracked_ = false;  // the heading starts from the new soles; the gyro's bias stays learned
  rest_duration_ = 0.0;
  initialized_ = true;
  return "";
}

std::string StateEstimator::resetAtOrigin(const std::array<LegJoints, 2>& joints,
                                          const std::array<double, 2>& normal_force) {
  if (!joints[0].allFinite() || !joints[1].allFinite()) return "estimator: joints are not finite";
  // Waist at the identity, then the frame moved to the ground between the soles.
  const auto deflection = [this](double force) {
    return model_.leg_stiffness > 0.0 ? std::max(0.0, force) / model_.leg_stiffness : 0.0;
  };
  std::array<Eigen::Isometry3d, 2> soles{soleInWaist(Leg::kLeft, joints[0], deflection(normal_force[0])),
                                         soleInWaist(Leg::kRight, joints[1], deflection(normal_force[1]))};
  const Eigen::Vector3d middle = 0.5 * (soles[0].translation() + soles[1].translation());
  const double ground = std::min(soles[0].translation().z(), soles[1].translation().z());
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  origin.translation() << middle.x(), middle.y(), ground;
  origin.rotate(Eigen::AngleAxisd(meanYaw(yawOf(soles[0]), yawOf(soles[1])), Eigen::Vector3d::UnitZ()));
  for (Eigen::Isometry3d& sole : soles) sole = origin.inverse() * sole;
  return reset(soles);
}

const StateEstimate& StateEstimator::update(double dt, const std::array<LegJoints, 2>& joints,
                                            const std::array<double, 2>& normal_force,
                                            const std::optional<Eigen::Quaterniond>& imu_orientation,
                                            const std::optional<Eigen::Vector3d>& imu_angular_velocity) {
  if (!initialized_ || !std::isfinite(dt) || !joints[0].allFinite() || !joints[1].allFinite() || !std::isfinite(normal_force[0]) ||
      !std::isfinite(normal_force[1]) || (imu_orientation && !imu_orientation->coeffs().allFinite()) ||
      (imu_angular_velocity && !imu_angular_velocity->allFinite())) {
    estimate_.valid = false;
    return estimate_;
  }
  const bool first = !springs_settled_;
  for (std::size_t j = 0; j < 2; ++j) {
    const double threshold = estimate_.loaded[j] ? parameters_.contact_off : parameters_.contact_on;
    estimate_.loaded[j] = normal_force[j] > threshold;
  }
  // The anchor moves to the other sole once that one bears most of the load (or is the only loaded
  // one): the ground under that sole, where the chain through the old anchor put it at the last tick.
  // A foothold that sinks under a sole and springs back as it unloads (the Fig. 9 metal frame,
  // ~5 mm) otherwise drifts the estimate by its whole spring-back at every step on it.
  const Leg other = otherLeg(estimate_.anchor);
  const double total = std::max(0.0, normal_force[0]) + std::max(0.0, normal_force[1]);
  const bool other_bears_most =
      total > 0.0 && std::max(0.0, normal_force[index(other)]) > parameters_.anchor_handover_share * total;
  if (estimate_.loaded[index(other)] && (!estimate_.loaded[index(estimate_.anchor)] || other_bears_most)) {
    anchor_ground_ = groundUnder(estimate_.sole[index(other)], rubber_compression_[index(other)]);
    estimate_.anchor = other;
  }
  filterSprings(dt, normal_force);
  if (first) anchor_ground_ = groundUnder(anchor_ground_, rubber_compression_[index(estimate_.anchor)]);
  compute(dt, joints, imu_orientation, imu_angular_velocity);
  return estimate_;
}

void StateEstimator::compute(double dt, const std::array<LegJoints, 2>& joints,
                             const std::optional<Eigen::Quaterniond>& imu_orientation,
                             const std::optional<Eigen::Vector3d>& imu_angular_velocity) {
  // Each leg's forward kinematics once: the sensor sits above the spring, the sole below it.
  const std::array<Eigen::Isometry3d, 2> nominal{legForwardKinematics(model_.legs[0], joints[0]),
                                                 legForwardKinematics(model_.legs[1], joints[1])};
  const std::array<Eigen::Isometry3d, 2> in_waist{deflected(Leg::kLeft, nominal[0], leg_deflection_[0]),
                                                  deflected(Leg::kRight, nominal[1], leg_deflection_[1])};
  const std::size_t a = index(estimate_.anchor);
  const Eigen::Isometry3d anchor = anchor_ground_ * Eigen::Translation3d(0.0, 0.0, -rubber_compression_[a]);
  // Waist orientation: tilt from the IMU (a loaded sole rolls on its rubber, which the encoders
  // cannot see), heading through the anchor's kinematics (the IMU's own yaw drifts on a real robot)
  // and then, once the gyro's bias is calibrated, from the gyro (gyroHeading).
  const Eigen::Matrix3d kinematic = anchor.linear() * in_waist[a].linear().transpose();
  Eigen::Matrix3d waist_rotation = kinematic;
  if (imu_orientation && parameters_.use_imu_tilt) {
    const Eigen::Matrix3d imu_waist = imu_orientation->normalized().toRotationMatrix() *
                                      model_.imu_in_waist.linear().transpose();
    // The anchor does not twist about the vertical; its tilt may change: a sole on a soft foothold
    // pitches and rolls while it bears the load, and keeping the whole orientation it had when it
    // took the anchor turned that tilt into a heading error (0.7 deg after a metal-frame crossing).
    const Eigen::Matrix3d level = withYaw(imu_waist, 0.0);
    const double twist = twistAboutVertical(level * in_waist[a].linear() * anchor.linear().transpose());
    waist_rotation = Eigen::AngleAxisd(-twist, Eigen::Vector3d::UnitZ()).toRotationMatrix() * level;
    if (imu_angular_velocity && parameters_.use_gyro_heading)
      waist_rotation = gyroHeading(dt, waist_rotation, kinematic, *imu_angular_velocity);
  }
  Eigen::Isometry3d waist = Eigen::Isometry3d::Identity();
  waist.linear() = waist_rotation;
  waist.translation() = anchor.translation() - waist_rotation * in_waist[a].translation();
  estimate_.waist = waist;
  estimate_.base = waist * model_.base_in_waist;
  for (std::size_t j = 0; j < 2; ++j) {
    estimate_.sole[j] = waist * in_waist[j];
    // The anchor keeps its place on the ground; its tilt is the one the IMU and encoders see (a
    // loaded sole rolls on its rubber).
    if (j == a) estimate_.sole[j].translation() = anchor.translation();
    estimate_.sensor[j] = waist * nominal[j] * model_.sensor_in_sole[j];
  }
  estimate_.valid = true;
}

Eigen::Matrix3d StateEstimator::gyroHeading(double dt, const Eigen::Matrix3d& waist_rotation,
                                            const Eigen::Matrix3d& kinematic, const Eigen::Vector3d& gyro) {
  // A loaded sole twists a little on the ground (0.1-0.4 deg a step onto and off a tilting metal
  // frame), which the kinematic heading cannot see: over a 14-step walk they added to 0.65 deg,
  // 3 cm at 3 m. The gyro sees them. Its constant bias is calibrated once, over the first
  // gyro_bias_time the robot stands still (as a real robot does at start-up): the rests between
  // walks are no calibration, the whole robot still sways on its soles' rubber in yaw there, which
  // the encoders do not see (learning there put the bias 1e-4 rad/s off, 0.7 deg over 90 s).
  // Until the bias is calibrated the heading stays the kinematic one.
  Eigen::Matrix3d result = waist_rotation;
  if (heading_tracked_ && dt > 0.0) {
    const Eigen::AngleAxisd kinematic_turn(last_kinematic_rotation_.transpose() * kinematic);
    const double kinematic_yaw_rate = kinematic_turn.axis().z() * kinematic_turn.angle() / dt;  // about the waist's z
    const bool still = estimate_.loaded[0] && estimate_.loaded[1] && std::abs(kinematic_yaw_rate) < parameters_.rest_rate;
    rest_duration_ = still ? rest_duration_ + dt : 0.0;
    const Eigen::Vector3d measured = model_.imu_in_waist.linear() * gyro;  // waist frame
    if (rest_duration_ >= parameters_.rest_time && bias_time_ < parameters_.gyro_bias_time) {
      bias_time_ += dt;
      gyro_bias_ += (measured - gyro_bias_) * (dt / bias_time_);  // the running mean
    }
    if (bias_time_ >= parameters_.gyro_bias_time) {
      const Eigen::Vector3d rate = measured - gyro_bias_;
      const double speed = rate.norm();
      const Eigen::Matrix3d turned = speed > 0.0 ? Eigen::Matrix3d(last_waist_rotation_ * Eigen::AngleAxisd(speed * dt, rate / speed))
                                                 : last_waist_rotation_;
      result = withYaw(waist_rotation, yawOf(turned));
    }
  }
  heading_tracked_ = true;
  last_waist_rotation_ = result;
  last_kinematic_rotation_ = kinematic;
  return result;
}

}  // namespace safe_locomotion::control
