// Soft contact from physical stiffness and damping. ROS-free.
#pragma once

namespace safe_locomotion::sim {

/// ODE constraint softness equivalent to a spring-damper.
struct SoftConstraint {
  double erp{0.2};  ///< error reduction parameter [-]
  double cfm{0.0};  ///< constraint force mixing [m/(N s)]
};

/// ERP/CFM of a spring kp [N/m] with damper kd [N s/m] at time step h [s]:
/// ERP = h kp / (h kp + kd), CFM = 1 / (h kp + kd). Throws std::invalid_argument unless h > 0,
/// kp > 0, kd >= 0, all finite.
SoftConstraint softConstraint(double kp, double kd, double h);

/// Series combination of two springs (or dampers): 1/k = 1/a + 1/b [N/m]. Throws
/// std::invalid_argument unless a, b > 0.
double series(double a, double b);

/// Spring-damper of one contact point between a sole with `points` contact points and a material:
/// the material's whole-sole stiffness/damping in series with the sole rubber's, shared equally.
struct PointContact {
  double stiffness{0.0};  ///< per point [N/m]
  double damping{0.0};    ///< per point [N s/m]
};

/// Per-point contact of a sole on a material (whole-sole values in, per-point values out):
/// k_point = series(k_material, k_rubber) / points; same for damping.
PointContact solePointContact(double k_material, double d_material, double k_rubber, double d_rubber, int points);

}  // namespace safe_locomotion::sim
