#include "safe_locomotion/control/cog_shift.hpp"

namespace safe_locomotion::control {

Eigen::Vector2d shiftedCog(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double reference_force, double mass,
                           double gravity) {
  const double weight = mass * gravity;
  return (cog * (weight - reference_force) + swing * reference_force) / weight;  // Eq. 1
}

Eigen::Vector2d cogShift(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double reference_force, double mass,
                         double gravity) {
  return shiftedCog(cog, swing, reference_force, mass, gravity) - cog;
}

Eigen::Vector2d supportCentreOfPressure(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double force,
                                        double mass, double gravity) {
  const double weight = mass * gravity;
  return (weight * cog - force * swing) / (weight - force);
}

}  // namespace safe_locomotion::control
