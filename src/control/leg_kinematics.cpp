#include "safe_locomotion/control/leg_kinematics.hpp"

#include "safe_locomotion/control/leg_joint_trig.hpp"
#include "safe_locomotion/control/recent_answers.hpp"
#include "safe_locomotion/control/unit_axis_rotation.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace safe_locomotion::control {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Joint axes in their own frames, chain order.
const std::array<Eigen::Vector3d, kLegJoints>& jointAxes() {
  static const std::array<Eigen::Vector3d, kLegJoints> axes{
      Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  return axes;
}

// The same axes as unit-axis indices (x 0, y 1, z 2).
constexpr std::array<int, kLegJoints> kJointAxisIndex{2, 0, 1, 1, 1, 0};

// Offsets before each joint; the seventh is the sole offset.
std::array<Eigen::Vector3d, kLegJoints + 1> offsets(const LegGeometry& g) {
  return {g.hip_offset, g.hip_yaw_to_roll, g.hip_roll_to_pitch, g.thigh,
          g.shank,      g.ankle_pitch_to_roll, g.ankle_to_sole};
}

// Rotation vector of R_target R_actual^T (the rotation still to go), in the waist frame [rad].
Eigen::Vector3d rotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& actual) {
  const Eigen::AngleAxisd error(target * actual.transpose());
  return error.axis() * error.angle();
}

Vector6d poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual) {
  Vector6d e;
  e.head<3>() = target.translation() - actual.translation();
  e.tail<3>() = rotationError(target.linear(), actual.linear());
  return e;
}

bool withinTolerance(const Vector6d& e, const IkOptions& options) {
  return e.head<3>().norm() <= options.position_tolerance && e.tail<3>().norm() <= options.orientation_tolerance;
}

}  // namespace

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kJointLimit: return "joint_limit";
    case IkStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

namespace {

// The sole's pose down the chain, and each joint's position and axis when `joints` is given (the
// Jacobian's need; the forward kinematics skips them).
Eigen::Isometry3d walkChain(const LegGeometry& geometry, const LegJoints& q, LegChainPose* joints) {
  const auto offset = offsets(geometry);
  const LegJointTrig trig = legJointTrig(q);  // the mass model turns by the same angles
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegJoints); ++i) {
    frame.translate(offset[i]);
    if (joints) {
      joints->joint_position[i] = frame.translation();
      joints->joint_axis[i] = frame.linear() * jointAxes()[i];
    }
    rotateAboutUnitAxis(frame.linear(), kJointAxisIndex[i], trig.sin[i], trig.cos[i]);
  }
  frame.translate(offset[kLegJoints]);
  return frame;
}

}  // namespace

LegChainPose legChainPose(const LegGeometry& geometry, const LegJoints& q) {
  LegChainPose pose;
  pose.sole = walkChain(geometry, q, &pose);
  return pose;
}

Eigen::Isometry3d legForwardKinematics(const LegGeometry& geometry, const LegJoints& q) {
  // A control tick asks again for the same legs and joints: the measured joints (state estimate,
  // measured COM, landing feedback), and an IK's seed (the previous solve's answer, whose sole it
  // computed last) where the analytic answer misses. Per thread, so concurrent callers share nothing; keyed by the bits of the
  // joints and of the geometry's offsets (the chain gives the same bits for the same bits).
  constexpr std::size_t kKeyLength = kLegJoints + 3 * (kLegJoints + 1);
  thread_local RecentAnswers<kKeyLength, Eigen::Isometry3d, 8> answers;  // a tick's poses: 2 measured, 2 per IK round and leg
  KeyWriter<kKeyLength> key;
  key.addVector(q);
  for (const Eigen::Vector3d& offset : offsets(geometry)) key.addVector(offset);
  return answers.get(key.key(), [&] { return walkChain(geometry, q, nullptr); });
}

Eigen::Matrix<double, 6, 6> legJacobian(const LegGeometry& geometry, const LegJoints& q) {
  const LegChainPose pose = legChainPose(geometry, q);
  Eigen::Matrix<double, 6, 6> J;
  for (std::size_t i = 0; i < kLegJoints; ++i) {
    const Eigen::Vector3d& a = pose.joint_axis[i];
    J.block<3, 1>(0, static_cast<Eigen::Index>(i)) = a.cross(pose.sole.translation() - pose.joint_position[i]);
    J.block<3, 1>(3, static_cast<Eigen::Index>(i)) = a;
  }
  return J;
}

LegJoints analyticLegIk(const LegGeometry& g, const Eigen::Isometry3d& sole_in_waist) {
  const Eigen::Matrix3d R7 = sole_in_waist.linear();
  // Hip point (where the hip axes meet) and ankle point (where the ankle axes meet).
  const Eigen::Vector3d hip = g.hip_offset + g.hip_yaw_to_roll + g.hip_roll_to_pitch;
  const Eigen::Vector3d ankle =
      sole_in_waist.translation() - R7 * (g.ankle_to_sole + g.ankle_pitch_to_roll);
  const double A = g.thigh.norm();
  const double B = g.shank.norm();

  const Eigen::Vector3d r = R7.transpose() * (hip - ankle);  // ankle -> hip in the sole frame
  const double C = std::max(r.norm(), 1e-9);
  const double c_knee = std::clamp((C * C - A * A - B * B) / (2.0 * A * B), -1.0, 1.0);
  LegJoints q;
  q(3) = std::acos(c_knee);
  const double ankle_offset = std::asin(std::clamp(A * std::sin(M_PI - q(3)) / C, -1.0, 1.0));
  double roll = std::atan2(r.y(), r.z());
  if (roll > M_PI / 2) roll -= M_PI;
  if (roll < -M_PI / 2) roll += M_PI;
  q(5) = roll;
  q(4) = -std::atan2(r.x(), std::copysign(std::hypot(r.y(), r.z()), r.z())) - ankle_offset;
  Eigen::Matrix3d R = R7;  // R7 Rx(q5)^T Ry(q3 + q4)^T, turned in place
  rotateAboutUnitAxis(R, 0, -q(5));
  rotateAboutUnitAxis(R, 1, -(q(3) + q(4)));
  q(0) = std::atan2(-R(0, 1), R(1, 1));
  q(1) = std::atan2(R(2, 1), -R(0, 1) * std::sin(q(0)) + R(1, 1) * std::cos(q(0)));
  q(2) = std::atan2(-R(2, 0), R(2, 2));
  return q;
}

IkResult solveLegIk(const LegGeometry& geometry, const Eigen::Isometry3d& sole_in_waist,
                    const IkOptions& options, const LegJoints* seed) {
  IkResult result;
  if (seed) result.joints = *seed;
  if (std::string error = validate(geometry); !error.empty()) {
    result.message = "invalid leg geometry: " + error;
    return result;
  }
  if (!isValidPose(sole_in_waist)) {
    result.message = "target sole pose is not a finite rigid transform";
    return result;
  }
  if (seed && !seed->allFinite()) {
    result.message = "seed joint angles are not finite";
    return result;
  }

  LegJoints q = analyticLegIk(geometry, sole_in_waist);
  Vector6d e = poseError(sole_in_waist, legForwardKinematics(geometry, q));
  // The seed (the last answer) replaces the analytic start only where that misses: once the target
  // has moved at all the seed misses by the move, so it never won against an exact analytic answer.
  if (seed && !withinTolerance(e, options)) {
    const Vector6d e_seed = poseError(sole_in_waist, legForwardKinematics(geometry, *seed));
    if (e_seed.norm() < e.norm()) {
      q = *seed;
      e = e_seed;
    }
  }

  // Levenberg-Marquardt on the exact chain: exact when the analytic start already is, and it finds
  // the closest pose when the target is out of reach.
  double lambda = 1e-6;
  int iteration = 0;
  for (; iteration < options.max_iterations && !withinTolerance(e, options); ++iteration) {
    const Eigen::Matrix<double, 6, 6> J = legJacobian(geometry, q);
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    bool improved = false;
    while (lambda < 1e3) {
      const Vector6d dq = J.transpose() * (JJt + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
      const LegJoints candidate = q + dq;
      const Vector6d e_candidate = poseError(sole_in_waist, legForwardKinematics(geometry, candidate));
      if (e_candidate.norm() < e.norm()) {
        q = candidate;
        e = e_candidate;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;  // at a least-squares minimum: the closest pose there is
  }
  // e is the error of q so far: evaluated again only when wrapping changed an angle.
  const LegJoints unwrapped = q;
  for (int i = 0; i < kLegJoints; ++i) q(i) = wrapAngle(q(i));

  result.joints = q;
  result.iterations = iteration;
  const Vector6d final_error = q == unwrapped ? e : poseError(sole_in_waist, legForwardKinematics(geometry, q));
  result.position_error = final_error.head<3>().norm();
  result.orientation_error = final_error.tail<3>().norm();
  // The message stream only on a failure: this runs several times per control tick.
  if (!withinTolerance(final_error, options)) {
    result.status = IkStatus::kUnreachable;
    std::ostringstream message;
    message << "sole pose out of reach: closest pose misses by " << result.position_error << " m and "
            << result.orientation_error << " rad";
    result.message = message.str();
    return result;
  }
  for (int i = 0; i < kLegJoints; ++i) {
    if (q(i) < geometry.lower(i) - options.limit_margin || q(i) > geometry.upper(i) + options.limit_margin) {
      result.status = IkStatus::kJointLimit;
      result.limit_joint = i;
      std::ostringstream message;
      message << geometry.joint_names[static_cast<std::size_t>(i)] << " would be at " << q(i)
              << " rad, outside [" << geometry.lower(i) << ", " << geometry.upper(i) << "] rad";
      result.message = message.str();
      return result;
    }
  }
  result.status = IkStatus::kOk;
  return result;
}

IkResult solveLegIkWorld(const LegGeometry& geometry, const Eigen::Isometry3d& waist_in_world,
                         const Eigen::Isometry3d& sole_in_world, const IkOptions& options,
                         const LegJoints* seed) {
  if (!isValidPose(waist_in_world)) {
    IkResult result;
    if (seed) result.joints = *seed;
    result.message = "waist pose is not a finite rigid transform";
    return result;
  }
  return solveLegIk(geometry, waist_in_world.inverse(Eigen::Isometry) * sole_in_world, options, seed);
}

}  // namespace safe_locomotion::control
