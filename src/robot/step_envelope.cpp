#include "safe_locomotion/robot/step_envelope.hpp"

#include "safe_locomotion/common/angles.hpp"
#include "safe_locomotion/common/yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace safe_locomotion::robot {

std::string validate(const StepEnvelope& e) {
  const double values[] = {e.max_forward, e.max_backward, e.min_lateral, e.max_lateral, e.max_turn_out,
                           e.max_turn_in, e.max_step_up, e.max_step_down, e.min_sole_gap,
                           e.max_stride_with_height, e.height_change_threshold};
  for (double v : values)
    if (!std::isfinite(v) || v < 0.0) return "step envelope: every limit must be finite and >= 0";
  if (e.min_lateral > e.max_lateral) return "step envelope: min_lateral must be <= max_lateral";
  if (e.max_turn_out >= M_PI || e.max_turn_in >= M_PI) return "step envelope: turns must be below 180 deg";
  return "";
}

void loadStepEnvelope(const std::string& path, StepEnvelope& envelope) {
  const YamlReader r = YamlReader::fromFile(path);
  const YAML::Node limits = r.root()["limits"];
  if (!limits) return;
  r.expectKeys(limits, "limits", {"max_forward", "max_backward", "min_lateral", "max_lateral", "max_turn_out_deg",
                                  "max_turn_in_deg", "max_step_up", "max_step_down", "min_sole_gap",
                                  "max_stride_with_height", "height_change_threshold"});
  StepEnvelope e = envelope;
  r.read(limits, "max_forward", "limits", e.max_forward);
  r.read(limits, "max_backward", "limits", e.max_backward);
  r.read(limits, "min_lateral", "limits", e.min_lateral);
  r.read(limits, "max_lateral", "limits", e.max_lateral);
  double turn_out = e.max_turn_out * 180.0 / M_PI, turn_in = e.max_turn_in * 180.0 / M_PI;
  r.read(limits, "max_turn_out_deg", "limits", turn_out);
  r.read(limits, "max_turn_in_deg", "limits", turn_in);
  e.max_turn_out = turn_out * M_PI / 180.0;
  e.max_turn_in = turn_in * M_PI / 180.0;
  r.read(limits, "max_step_up", "limits", e.max_step_up);
  r.read(limits, "max_step_down", "limits", e.max_step_down);
  r.read(limits, "min_sole_gap", "limits", e.min_sole_gap);
  r.read(limits, "max_stride_with_height", "limits", e.max_stride_with_height);
  r.read(limits, "height_change_threshold", "limits", e.height_change_threshold);
  if (const std::string error = validate(e); !error.empty()) r.fail(limits, "limits", error);
  envelope = e;
}

bool strideAllowed(const StepEnvelope& e, double dx, double dz, double tolerance) {
  return std::abs(dz) <= e.height_change_threshold || std::abs(dx) <= e.max_stride_with_height + tolerance;
}

StepOffset3D stepOffset(Leg swing, const Eigen::Isometry3d& stance_sole, const Eigen::Isometry3d& target) {
  const double yaw = yawOf(stance_sole);
  const Eigen::Vector3d d = target.translation() - stance_sole.translation();
  const double side = swing == Leg::kLeft ? 1.0 : -1.0;  // the left foot steps to the stance foot's +y
  StepOffset3D o;
  o.dx = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
  o.lateral = side * (-std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
  o.turn = side * wrapAngle(yawOf(target) - yaw);
  o.dz = d.z();
  return o;
}

std::string checkStep(const StepEnvelope& e, Leg swing, const Eigen::Isometry3d& stance_sole,
                      const Eigen::Isometry3d& target, double tolerance) {
  const StepOffset3D o = stepOffset(swing, stance_sole, target);
  const double angle_tolerance = tolerance / 0.1;
  std::ostringstream why;
  why.precision(3);
  if (o.dx > e.max_forward + tolerance) {
    why << o.dx << " m forward of the stance sole, more than max_forward " << e.max_forward << " m";
  } else if (-o.dx > e.max_backward + tolerance) {
    why << -o.dx << " m behind the stance sole, more than max_backward " << e.max_backward << " m";
  } else if (o.lateral < e.min_lateral - tolerance) {
    why << o.lateral << " m beside the stance sole, less than min_lateral " << e.min_lateral << " m (feet cross)";
  } else if (o.lateral > e.max_lateral + tolerance) {
    why << o.lateral << " m beside the stance sole, more than max_lateral " << e.max_lateral << " m";
  } else if (o.turn > e.max_turn_out + angle_tolerance) {
    why << o.turn * 180 / M_PI << " deg outward, more than max_turn_out " << e.max_turn_out * 180 / M_PI << " deg";
  } else if (-o.turn > e.max_turn_in + angle_tolerance) {
    why << -o.turn * 180 / M_PI << " deg inward, more than max_turn_in " << e.max_turn_in * 180 / M_PI << " deg";
  } else if (o.dz > e.max_step_up + tolerance) {
    why << o.dz << " m up, more than max_step_up " << e.max_step_up << " m";
  } else if (-o.dz > e.max_step_down + tolerance) {
    why << -o.dz << " m down, more than max_step_down " << e.max_step_down << " m";
  } else if (!strideAllowed(e, o.dx, o.dz, tolerance)) {
    why << std::abs(o.dx) << " m stride with " << o.dz << " m up, more than max_stride_with_height "
        << e.max_stride_with_height << " m";
  }
  return why.str();
}

}  // namespace safe_locomotion::robot
