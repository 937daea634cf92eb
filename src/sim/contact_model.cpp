// Spring-damper -> ODE ERP/CFM, and the series combination of sole rubber and foothold.
#include "safe_locomotion/sim/contact_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safe_locomotion::sim {

SoftConstraint softConstraint(double kp, double kd, double h) {
  if (!(std::isfinite(kp) && std::isfinite(kd) && std::isfinite(h)) || !(kp > 0.0) || !(kd >= 0.0) || !(h > 0.0)) {
    throw std::invalid_argument("softConstraint: need finite kp > 0, kd >= 0, h > 0 (got kp=" + std::to_string(kp) +
                                ", kd=" + std::to_string(kd) + ", h=" + std::to_string(h) + ")");
  }
  // The implicit spring-damper that ODE's soft constraint integrates.
  const double denominator = h * kp + kd;
  return {h * kp / denominator, 1.0 / denominator};
}

double series(double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a + b)) {
    throw std::invalid_argument("series: need finite a, b > 0 (got " + std::to_string(a) + ", " + std::to_string(b) +
                                ")");
  }
  return 1.0 / (1.0 / a + 1.0 / b);
}

PointContact solePointContact(double k_material, double d_material, double k_rubber, double d_rubber, int points) {
  if (points <= 0) throw std::invalid_argument("solePointContact: need points > 0");
  PointContact contact;
  contact.stiffness = series(k_material, k_rubber) / points;
  // A zero damper in series carries no force: the series damping is then zero.
  contact.damping = (d_material > 0.0 && d_rubber > 0.0) ? series(d_material, d_rubber) / points : 0.0;
  return contact;
}

}  // namespace safe_locomotion::sim
