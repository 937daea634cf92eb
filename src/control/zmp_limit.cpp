#include "safe_locomotion/control/zmp_limit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace safe_locomotion::control {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0, double d = 0.0, double e = 0.0,
                   double f = 0.0, double g = 0.0) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, a, b, c, d, e, f, g);
  return text;
}

}  // namespace

const char* toString(SteppingDirection direction) {
  switch (direction) {
    case SteppingDirection::kForward: return "forward";
    case SteppingDirection::kBackward: return "backward";
    case SteppingDirection::kSideways: return "sideways";
  }
  return "unknown";
}

SteppingDirection steppingDirection(const Eigen::Vector2d& support, double support_yaw, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - support;
  const double c = std::cos(support_yaw), s = std::sin(support_yaw);
  const double x = c * d.x() + s * d.y();
  if (x > kDirectionDeadband) return SteppingDirection::kForward;
  if (x < -kDirectionDeadband) return SteppingDirection::kBackward;
  return SteppingDirection::kSideways;
}

const ZmpMargins& ZmpLimitParameters::of(SteppingDirection direction) const {
  switch (direction) {
    case SteppingDirection::kBackward: return backward;
    case SteppingDirection::kSideways: return sideways;
    case SteppingDirection::kForward: break;
  }
  return forward;
}

double maxZmpShift(double max_reference_force, double max_stride, double mass, double gravity) {
  return std::abs(max_reference_force * max_stride / (mass * gravity));  // Eq. 3
}

std::string validate(const ZmpLimitParameters& p, double max_reference_force, double mass, double gravity) {
  if (!(mass > 0.0 && gravity > 0.0 && max_reference_force > 0.0 && std::isfinite(mass * gravity * max_reference_force)))
    return "ZMP limit: mass, gravity and max_reference_force must be finite and > 0";
  for (SteppingDirection direction : {SteppingDirection::kForward, SteppingDirection::kBackward, SteppingDirection::kSideways}) {
    const ZmpMargins& m = p.of(direction);
    const std::string name = toString(direction);
    const bool finite = std::isfinite(m.front_margin) && std::isfinite(m.rear_margin) && std::isfinite(m.limit) &&
                        std::isfinite(m.max_stride);
    if (!finite || m.front_margin <= 0.0 || m.rear_margin <= 0.0 || m.limit <= 0.0 || m.max_stride <= 0.0)
      return "ZMP limit (" + name + "): front_margin, rear_margin, limit and max_stride must be finite and > 0 [m]";
    const double shift = maxZmpShift(max_reference_force, m.max_stride, mass, gravity);
    if (!(shift - m.rear_margin < m.limit)) {
      return "ZMP limit (" + name + "): Eq. 4 requires dx_Z^max - x_r^mgn < x_Z^lim, with dx_Z^max = |f_ref^max x_s^max / (M g)|" +
             format(" = |%.1f N x %.3f m / (%.2f kg x %.3f m/s^2)| = %.4f m (Eq. 3), but %.4f m - %.4f m",
                    max_reference_force, m.max_stride, mass, gravity, shift, shift, m.rear_margin) +
             format(" = %.4f m is not < x_Z^lim = %.4f m: the remaining shift would push the support ZMP past the rear edge",
                    shift - m.rear_margin, m.limit);
    }
    if (!(m.limit < m.front_margin)) {
      return "ZMP limit (" + name + "): Eq. 4 requires x_Z^lim < x_f^mgn" +
             format(", but x_Z^lim = %.4f m is not < x_f^mgn = %.4f m: a collapsing foothold would leave the ZMP outside the support sole",
                    m.limit, m.front_margin);
    }
  }
  return "";
}

Eigen::Vector2d limitZmpShift(const Eigen::Vector2d& shift, double support_yaw, const ZmpLimitParameters& p) {
  const double c = std::cos(support_yaw), s = std::sin(support_yaw);
  double x = c * shift.x() + s * shift.y(), y = -s * shift.x() + c * shift.y();
  x = std::clamp(x, -p.backward.limit, p.forward.limit);
  y = std::clamp(y, -p.sideways.limit, p.sideways.limit);
  return {c * x - s * y, s * x + c * y};
}

}  // namespace safe_locomotion::control
