// Where the robot is, from what a real robot measures: the stance sole is the anchor (it does not
// move while it carries load), leg kinematics from the joint encoders (with the legs' lumped
// compliance, which the encoders do not see, modelled from the measured force) and the waist IMU
// for the tilt and, through its gyro, the heading. The anchor is the ground under the sole (the
// rubber's compression is modelled from the force, so a sole that takes more load sinks). Gives the
// sole poses and the waist / base poses in the odometry frame. ROS-free.
#pragma once

#include "safe_locomotion/control/body_target.hpp"
#include "safe_locomotion/control/leg_geometry.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>

namespace safe_locomotion::control {

/// Fixed facts the estimator needs (from the robot description).
struct EstimatorModel {
  std::array<LegGeometry, 2> legs{defaultLegGeometry(Leg::kLeft), defaultLegGeometry(Leg::kRight)};
  std::array<Eigen::Isometry3d, 2> sensor_in_sole{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d imu_in_waist{Eigen::Isometry3d::Identity()};   ///< IMU frame in the waist frame
  Eigen::Isometry3d base_in_waist{Eigen::Isometry3d::Identity()};  ///< base_link in the waist frame
  double leg_stiffness{0.0};     ///< lumped leg compliance below the F/T sensor, along its z [N/m]; 0: rigid
  double leg_damping{0.0};       ///< its damping [N s/m]: the deflection lags the force by damping / stiffness
  double rubber_stiffness{0.0};  ///< whole-sole rubber between sole and ground [N/m]; 0: rigid
  double rubber_damping{0.0};    ///< its damping [N s/m]
};

struct EstimatorParameters {
  double contact_on{50.0};   ///< a foot becomes loaded above this normal force [N] (hrpsys Stabilizer)
  double contact_off{25.0};  ///< and unloaded below this one [N], < contact_on
  /// The anchor passes to the other sole once that one carries more than this share of the two
  /// soles' normal force (or the anchor is unloaded). A foothold's own compliance, which the
  /// encoders cannot see, then costs (2 share - 1) of its sink per weight shift: the unseen
  /// spring-back of the unloading anchor down to 1 - share of its load, less the unseen sink of the
  /// new one from share up. 1 holds the anchor until it is unloaded (the whole spring-back lost,
  /// ~5 mm a step on the Fig. 9 metal frame); at 0.5 the anchor flickers between soles standing
  /// evenly loaded, and each flick adds the legs' model error (flat walk 23 mm off, against 2.5 mm
  /// at 0.6-0.8).
  double anchor_handover_share{0.6};
  bool use_imu_tilt{true};   ///< waist roll and pitch from the IMU (else from the anchor sole)
  /// Waist heading from the gyro integrated (its bias calibrated while the robot first stands
  /// still), else from the anchor's kinematics, which cannot see a loaded sole twisting on the ground.
  bool use_gyro_heading{true};
  double gyro_bias_time{2.0};  ///< the bias is the mean gyro rate over the first this much standing still [s]
  double rest_rate{0.05};      ///< standing still: both feet loaded, the waist turning slower than this [rad/s]
  double rest_time{0.5};       ///< ... for at least this long [s]
};

/// Empty when valid, else why not.
std::string validate(const EstimatorParameters& parameters);

/// The estimate of one tick, in the odometry frame.
struct StateEstimate {
  bool valid{false};
  std::array<Eigen::Isometry3d, 2> sole{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  std::array<Eigen::Isometry3d, 2> sensor{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d waist{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d base{Eigen::Isometry3d::Identity()};
  std::array<bool, 2> loaded{false, false};  ///< normal force above the contact hysteresis
  Leg anchor{Leg::kLeft};                    ///< the sole the estimate hangs on
};

class StateEstimator {
 public:
  StateEstimator(EstimatorModel model, EstimatorParameters parameters);

  /// Starts from known sole poses (a localisation prior; the left sole anchors). "" or an error.
  std::string reset(const std::array<Eigen::Isometry3d, 2>& soles);
  /// Starts with the odometry frame on the ground between the feet (x along their mean heading),
  /// from the joints and forces of one sample. "" or an error.
  std::string resetAtOrigin(const std::array<LegJoints, 2>& joints, const std::array<double, 2>& normal_force);

  /// One sample `dt` after the last [s]: leg joints [rad], the normal force of each F/T sensor along
  /// its z [N], the waist IMU orientation (world from IMU; none: tilt from the anchor sole) and its
  /// gyro (IMU frame [rad/s]; none: the heading from the anchor). Returns the new estimate.
  const StateEstimate& update(double dt, const std::array<LegJoints, 2>& joints, const std::array<double, 2>& normal_force,
                              const std::optional<Eigen::Quaterniond>& imu_orientation,
                              const std::optional<Eigen::Vector3d>& imu_angular_velocity = std::nullopt);

  const StateEstimate& estimate() const { return estimate_; }
  bool initialized() const { return initialized_; }

  /// Sole frame in the waist frame from the encoders with the leg's compliance deflection `deflection`
  /// [m] folded in (the foot moves up the sensor's z by it).
  Eigen::Isometry3d soleInWaist(Leg leg, const LegJoints& q, double deflection) const;
  /// The gyro bias calibrated so far (in the waist frame) [rad/s]; the heading uses the gyro once
  /// gyro_bias_time of standing still is in it.
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  /// Current deflection of the leg compliance and compression of the rubber, by leg [m].
  const std::array<double, 2>& legDeflection() const { return leg_deflection_; }
  const std::array<double, 2>& rubberCompression() const { return rubber_compression_; }

 private:
  void compute(double dt, const std::array<LegJoints, 2>& joints, const std::optional<Eigen::Quaterniond>& imu_orientation,
               const std::optional<Eigen::Vector3d>& imu_angular_velocity);
  /// `waist_rotation` (tilt from the IMU, heading from the anchor `kinematic`) turned to the heading
  /// the gyro has tracked since the last tick; learns the gyro's bias while standing still.
  Eigen::Matrix3d gyroHeading(double dt, const Eigen::Matrix3d& waist_rotation, const Eigen::Matrix3d& kinematic,
                              const Eigen::Vector3d& gyro);
  /// `nominal` (the encoders' sole in the waist) with the leg's deflection folded in.
  Eigen::Isometry3d deflected(Leg leg, const Eigen::Isometry3d& nominal, double deflection) const;
  /// Settles the spring-damper states to the forces (after a reset) or advances them by dt.
  void filterSprings(double dt, const std::array<double, 2>& normal_force);
  /// The anchor's ground pose (below the sole by the rubber's compression) [m].
  Eigen::Isometry3d groundUnder(const Eigen::Isometry3d& sole, double compression) const;

  EstimatorModel model_;
  EstimatorParameters parameters_;
  bool initialized_{false};
  Eigen::Isometry3d anchor_ground_{Eigen::Isometry3d::Identity()};  ///< rubber surface under the anchor sole
  std::array<double, 2> leg_deflection_{0.0, 0.0};      ///< [m]
  std::array<double, 2> rubber_compression_{0.0, 0.0};  ///< [m]
  bool springs_settled_{false};
  // Gyro heading: the last tick's waist rotation (estimate and anchor kinematics alone) and the bias.
  bool heading_tracked_{false};
  Eigen::Matrix3d last_waist_rotation_{Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d last_kinematic_rotation_{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d gyro_bias_{Eigen::Vector3d::Zero()};
  double bias_time_{0.0};      ///< standing still averaged into the bias so far, up to gyro_bias_time [s]
  double rest_duration_{0.0};  ///< how long the robot has been standing still [s]
  StateEstimate estimate_;
};

}  // namespace safe_locomotion::control
