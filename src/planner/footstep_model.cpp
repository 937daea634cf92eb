#include "safe_locomotion/planner/footstep_model.hpp"
#include "yaml_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace safe_locomotion::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSlack = 1e-9;

double required(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node[key]) throw std::runtime_error(where + ": missing key '" + key + "'");
  try {
    return node[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where + ": key '" + key + "' is not a number");
  }
}

std::vector<double> numberList(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node[key] || !node[key].IsSequence() || node[key].size() == 0) {
    throw std::runtime_error(where + ": '" + key + "' must be a non-empty list of numbers");
  }
  std::vector<double> values;
  for (const auto& item : node[key]) {
    try {
      values.push_back(item.as<double>());
    } catch (const YAML::Exception&) {
      throw std::runtime_error(where + ": '" + key + "' holds a non-number");
    }
  }
  return values;
}

}  // namespace

StepOffset relativeStep(const FootPose2D& stance, const FootPose2D& swing, Leg swing_leg) {
  const double c = std::cos(stance.yaw);
  const double s = std::sin(stance.yaw);
  const double wx = swing.x - stance.x;
  const double wy = swing.y - stance.y;
  const double side = swing_leg == Leg::kLeft ? 1.0 : -1.0;
  StepOffset step;
  step.dx = c * wx + s * wy;
  step.lateral = side * (-s * wx + c * wy);
  step.turn = side * wrapAngle(swing.yaw - stance.yaw);
  return step;
}

double soleSeparation(const terrain::SoleShape& sole, const FootPose2D& a, const FootPose2D& b) {
  const Eigen::Vector2d t(b.x - a.x, b.y - a.y);
  const Eigen::Vector2d axes[4] = {{std::cos(a.yaw), std::sin(a.yaw)}, {-std::sin(a.yaw), std::cos(a.yaw)},
                                   {std::cos(b.yaw), std::sin(b.yaw)}, {-std::sin(b.yaw), std::cos(b.yaw)}};
  const double hl = 0.5 * sole.length;
  const double hw = 0.5 * sole.width;
  double separation = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& axis : axes) {
    const double ra = hl * std::abs(axis.dot(axes[0])) + hw * std::abs(axis.dot(axes[1]));
    const double rb = hl * std::abs(axis.dot(axes[2])) + hw * std::abs(axis.dot(axes[3]));
    separation = std::max(separation, std::abs(t.dot(axis)) - ra - rb);
  }
  return separation;
}

bool withinStepLimits(const FootstepModel& model, const FootPose2D& stance, const FootPose2D& swing, Leg swing_leg,
                      std::string* why) {
  const StepOffset step = relativeStep(stance, swing, swing_leg);
  const StepLimits& l = model.limits;
  const char* failed = nullptr;
  if (step.dx > l.max_forward + kSlack) failed = "forward";
  else if (step.dx < -l.max_backward - kSlack) failed = "backward";
  else if (step.lateral < l.min_lateral - kSlack) failed = "lateral (too close or crossing)";
  else if (step.lateral > l.max_lateral + kSlack) failed = "lateral (too wide)";
  else if (step.turn > l.max_turn_out + kSlack) failed = "turn outward";
  else if (step.turn < -l.max_turn_in - kSlack) failed = "turn inward";
  else if (soleSeparation(model.sole, stance, swing) < l.min_sole_gap - kSlack) failed = "soles overlap";
  if (failed != nullptr && why != nullptr) *why = std::string("step limit exceeded: ") + failed;
  return failed == nullptr;
}

FootPose2D stanceFoot(const StancePose& stance, Leg leg, double separation) {
  const double side = leg == Leg::kLeft ? 0.5 * separation : -0.5 * separation;
  return {stance.x - side * std::sin(stance.yaw), stance.y + side * std::cos(stance.yaw), stance.yaw};
}

std::string validate(const FootstepModel& m) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(m.sole.length) || !positive(m.sole.width)) return "sole length and width must be > 0 [m]";
  const SwingLimits& w = m.swing;
  if (!(std::isfinite(w.max_apex) && std::isfinite(w.min_apex) && w.min_apex >= 0.0 && w.min_apex <= w.max_apex)) {
    return "swing: need 0 <= min_apex <= max_apex, finite [m]";
  }
  if (!std::isfinite(w.clearance) || w.clearance < 0.0) return "swing: clearance must be finite and >= 0 [m]";
  const StepLimits& l = m.limits;
  if (!positive(l.max_forward) || !non_negative(l.max_backward)) return "need max_forward > 0 and max_backward >= 0 [m]";
  if (!positive(l.min_lateral) || !std::isfinite(l.max_lateral) || l.max_lateral < l.min_lateral) {
    return "need 0 < min_lateral <= max_lateral [m]";
  }
  if (!non_negative(l.max_turn_out) || !non_negative(l.max_turn_in) || l.max_turn_out >= M_PI || l.max_turn_in >= M_PI) {
    return "turn limits must be in [0, pi) [rad]";
  }
  if (!non_negative(l.max_step_up) || !non_negative(l.max_step_down)) return "step up/down limits must be >= 0 [m]";
  if (!std::isfinite(l.min_sole_gap)) return "min_sole_gap must be finite [m]";
  if (!std::isfinite(m.nominal_separation) || m.nominal_separation < l.min_lateral ||
      m.nominal_separation > l.max_lateral) {
    return "nominal_separation must be within [min_lateral, max_lateral] [m]";
  }
  if (m.successors.empty()) return "the successor set is empty";
  for (const StepOffset& s : m.successors) {
    const FootPose2D stance;
    const FootPose2D swing{s.dx, s.lateral, s.turn};  // a left swing foot from a right stance
    std::string why;
    if (!std::isfinite(s.dx + s.lateral + s.turn) || !withinStepLimits(m, stance, swing, Leg::kLeft, &why)) {
      std::ostringstream text;
      text << "successor (dx " << s.dx << ", lateral " << s.lateral << ", turn " << s.turn << ") is outside the limits"
           << (why.empty() ? "" : ": " + why);
      return text.str();
    }
  }
  return {};
}

FootstepModel parseFootstepModel(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = parseYamlMap(yaml_text, source_name);
  FootstepModel model;
  const YAML::Node sole = root["sole"];
  if (!sole) throw std::runtime_error(source_name + ": missing key 'sole'");
  model.sole.length = required(sole, "length", source_name + ": sole");
  model.sole.width = required(sole, "width", source_name + ": sole");
  model.nominal_separation = required(root, "nominal_separation", source_name);
  const YAML::Node limits = root["limits"];
  if (!limits) throw std::runtime_error(source_name + ": missing key 'limits'");
  const std::string lw = source_name + ": limits";
  model.limits.max_forward = required(limits, "max_forward", lw);
  model.limits.max_backward = required(limits, "max_backward", lw);
  model.limits.min_lateral = required(limits, "min_lateral", lw);
  model.limits.max_lateral = required(limits, "max_lateral", lw);
  model.limits.max_turn_out = required(limits, "max_turn_out_deg", lw) * kDeg;
  model.limits.max_turn_in = required(limits, "max_turn_in_deg", lw) * kDeg;
  model.limits.max_step_up = required(limits, "max_step_up", lw);
  model.limits.max_step_down = required(limits, "max_step_down", lw);
  model.limits.min_sole_gap = limits["min_sole_gap"] ? required(limits, "min_sole_gap", lw) : 0.0;
  model.limits.max_stride_with_height = limits["max_stride_with_height"]
                                            ? required(limits, "max_stride_with_height", lw)
                                            : model.limits.max_forward;
  if (limits["height_change_threshold"])
    model.limits.height_change_threshold = required(limits, "height_change_threshold", lw);
  // Swing clearance (optional section; absent keys keep their defaults).
  if (const YAML::Node swing = root["swing"]) {
    const std::string ww = source_name + ": swing";
    if (swing["max_apex"]) model.swing.max_apex = required(swing, "max_apex", ww);
    if (swing["min_apex"]) model.swing.min_apex = required(swing, "min_apex", ww);
    if (swing["clearance"]) model.swing.clearance = required(swing, "clearance", ww);
  }
  const YAML::Node successors = root["successors"];
  if (!successors) throw std::runtime_error(source_name + ": missing key 'successors'");
  const std::string sw = source_name + ": successors";
  // The grid dx x lateral x turn, keeping the combinations inside the limits.
  const std::vector<double> dx = numberList(successors, "dx", sw);
  const std::vector<double> lateral = numberList(successors, "lateral", sw);
  const std::vector<double> turn = numberList(successors, "turn_deg", sw);
  for (double t : turn) {
    for (double y : lateral) {
      for (double x : dx) {
        const StepOffset step{x, y, t * kDeg};
        if (withinStepLimits(model, FootPose2D{}, FootPose2D{x, y, t * kDeg}, Leg::kLeft)) {
          model.successors.push_back(step);
        }
      }
    }
  }
  const std::string error = validate(model);
  if (!error.empty()) throw std::runtime_error(source_name + ": " + error);
  return model;
}

FootstepModel loadFootstepModel(const std::string& path) {
  return parseFootstepModel(readTextFile(path, "footstep model file"), path);
}

}  // namespace safe_locomotion::planner
