#include "safe_locomotion/control/body_ik.hpp"

namespace safe_locomotion::control {

Eigen::Isometry3d waistPose(const BodyTarget& target, const Eigen::Vector3d& cog_in_waist) {
  Eigen::Isometry3d waist = Eigen::Isometry3d::Identity();
  waist.linear() = target.waistOrientation().toRotationMatrix();
  waist.translation() = target.cog - waist.linear() * cog_in_waist;
  return waist;
}

BodyIkResult solveBodyIk(const BodyTarget& target, const BodyModel& model, const IkOptions& options,
                         const std::array<LegJoints, 2>* seed) {
  BodyIkResult result;
  result.waist = waistPose(target, model.cog_in_waist);
  for (std::size_t j = 0; j < 2; ++j)
    result.legs[j] = solveLegIkWorld(model.legs[j], result.waist, target.sole[j], options, seed ? &(*seed)[j] : nullptr);
  return result;
}

}  // namespace safe_locomotion::control
