#include "safe_locomotion/control/landing_feedback.hpp"

#include <algorithm>
#include <cmath>

namespace safe_locomotion::control {
namespace {

double alphaOf(double dt, double time_constant) { return time_constant > 0.0 ? std::min(1.0, dt / time_constant) : 1.0; }

}  // namespace

Eigen::Isometry3d WaistOffset::transform(const Eigen::Vector3d& pivot) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(shift.x(), shift.y(), 0.0) + pivot);
  const double angle = rotation.norm();
  if (angle > 0.0) t.rotate(Eigen::AngleAxisd(angle, rotation / angle));
  t.translate(-pivot);
  return t;
}

void LandingFeedback::apply(double dt, const BodyTarget& target, const std::array<Eigen::Isometry3d, 2>& measured_soles,
                            const std::array<LegJoints, 2>& measured_joints, const BodyModel& body,
                            const IkOptions& options, BodyIkResult* ik) {
  if (!parameters_.enabled || !ik->ok()) return;
  const Eigen::Isometry3d planned = ik->waist;
  // The live correction: where the waist really is (from the one support leg), against the plan.
  WaistOffset live;
  bool have_live = false;
  if (target.support[0] != target.support[1]) {
    const std::size_t stance = target.support[0] ? 0 : 1;
    const Eigen::Isometry3d real =
        measured_soles[stance] * legForwardKinematics(body.legs[stance], measured_joints[stance]).inverse();
    const Eigen::AngleAxisd turn(real.linear() * planned.linear().transpose());
    live.shift = (real.translation() - planned.translation()).head<2>();
    live.rotation = turn.angle() * turn.axis();
    have_live = live.shift.norm() <= parameters_.max_offset && live.rotation.allFinite() && live.shift.allFinite();
    if (!have_live) live = {};
  }
  for (std::size_t j = 0; j < 2; ++j) {
    const bool swing = !target.support[j] && have_live;
    const double alpha = alphaOf(dt, swing ? parameters_.ramp_time : parameters_.decay_time);
    const WaistOffset wanted = swing ? live : WaistOffset{};
    WaistOffset& o = offset_[j];
    o.shift += alpha * (wanted.shift - o.shift);
    o.rotation += alpha * (wanted.rotation - o.rotation);
    if (o.shift.norm() < 1e-7 && o.rotation.norm() < 1e-7) o = {};
    if (o.zero()) continue;
    LegJoints seed = ik->legs[j].joints;
    const IkResult corrected =
        solveLegIkWorld(body.legs[j], o.transform(planned.translation()) * planned, target.sole[j], options, &seed);
    if (corrected.status == IkStatus::kOk) ik->legs[j] = corrected;
  }
}

}  // namespace safe_locomotion::control
