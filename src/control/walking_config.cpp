#include "safe_locomotion/control/walking_config.hpp"

#include "safe_locomotion/common/text_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <optional>

namespace safe_locomotion::control {
namespace {

// Reads the keys of one map section into fields; rejects unknown keys and non-numbers.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_, "must be a map");
  }

  Section& number(const char* key, double& field) {
    known_[key] = true;
    if (!node_ || node_.IsNull() || !node_[key]) return *this;
    const YAML::Node value = node_[key];
    if (!value.IsScalar()) fail(where(key), "must be a number");
    try {
      field = value.as<double>();
    } catch (const YAML::Exception&) {
      fail(where(key), "must be a number, got '" + value.Scalar() + "'");
    }
    if (!std::isfinite(field)) fail(where(key), "must be finite");
    return *this;
  }

  Section& flag(const char* key, bool& field) {
    known_[key] = true;
    if (!node_ || node_.IsNull() || !node_[key]) return *this;
    const YAML::Node value = node_[key];
    if (!value.IsScalar()) fail(where(key), "must be true or false");
    try {
      field = value.as<bool>();
    } catch (const YAML::Exception&) {
      fail(where(key), "must be true or false");
    }
    return *this;
  }

  Section& integer(const char* key, int& field) {
    double value = field;
    number(key, value);
    if (value != std::floor(value) || value < 1 || value > 1e6) fail(where(key), "must be an integer in [1, 1e6]");
    field = static_cast<int>(value);
    return *this;
  }

  Section& vector3(const char* key, Eigen::Vector3d& field) {
    known_[key] = true;
    if (!node_ || node_.IsNull() || !node_[key]) return *this;
    const YAML::Node value = node_[key];
    if (!value.IsSequence() || value.size() != 3) fail(where(key), "must be a list of 3 numbers");
    for (std::size_t i = 0; i < 3; ++i) {
      try {
        field(static_cast<Eigen::Index>(i)) = value[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(where(key), "must be a list of 3 numbers");
      }
    }
    if (!field.allFinite()) fail(where(key), "must be finite");
    return *this;
  }

  Section& section(const char* key, const std::function<void(Section&)>& read) {
    known_[key] = true;
    Section child(node_ && node_.IsMap() ? node_[key] : YAML::Node(), where(key), source_);
    read(child);
    child.rejectUnknown();
    return *this;
  }

  void rejectUnknown() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!known_.count(key)) fail(where(key.c_str()), "unknown key");
    }
  }

 private:
  std::string where(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw WalkingConfigError(source_ + ": " + where + ": " + why);
  }

  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::map<std::string, bool> known_;
};

}  // namespace

std::string validate(const WalkingControllerConfig& c) {
  if (std::string e = validate(c.preview); !e.empty()) return "preview: " + e;
  if (std::string e = validate(c.gait); !e.empty()) return "gait: " + e;
  if (std::string e = validate(c.stance); !e.empty()) return "stance: " + e;
  if (std::string e = validate(c.balance); !e.empty()) return "balance: " + e;
  if (!(c.ik.position_tolerance > 0.0) || !(c.ik.orientation_tolerance > 0.0) || c.ik.max_iterations < 1)
    return "ik: tolerances must be > 0 and max_iterations >= 1";
  if (!c.cog_in_waist.allFinite()) return "cog_in_waist must be finite";
  if (!(c.compliance.leg_compliance >= 0.0) || !(c.compliance.filter_time >= 0.0) ||
      !(c.compliance.robot_weight > 0.0) ||
      !std::isfinite(c.compliance.leg_compliance + c.compliance.filter_time + c.compliance.robot_weight))
    return "compliance: leg_compliance and filter_time must be finite and >= 0, robot_weight > 0";
  if (!(std::abs(c.compliance.sole_tilt_gain) <= 2.0) || !(std::abs(c.compliance.sole_tilt_damping) <= 1.0) ||
      !(c.compliance.tilt_filter_time >= 0.0 && std::isfinite(c.compliance.tilt_filter_time)))
    return "compliance: sole_tilt_gain must be in [-2, 2], sole_tilt_damping in [-1, 1] [s], tilt_filter_time >= 0";
  if (!(c.landing.ramp_time >= 0.0) || !(c.landing.decay_time >= 0.0) || !(c.landing.max_offset > 0.0) ||
      !std::isfinite(c.landing.ramp_time + c.landing.decay_time + c.landing.max_offset))
    return "landing_feedback: ramp_time and decay_time must be finite and >= 0, max_offset > 0";
  if (std::string e = validate(c.cop); !e.empty()) return e;
  return "";
}

WalkingControllerConfig parseWalkingControllerConfig(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw WalkingConfigError(source + ": not valid YAML: " + e.what());
  }
  WalkingControllerConfig c;
  double control_period = c.preview.dt;
  Section top(root, "", source);
  top.number("control_period", control_period)
      .vector3("cog_in_waist", c.cog_in_waist)
      .section("preview", [&](Section& s) {
        s.number("cog_height", c.preview.cog_height)
            .number("gravity", c.preview.gravity)
            .number("preview_time", c.preview.preview_time)
            .number("zmp_weight", c.preview.zmp_weight)
            .number("input_weight", c.preview.input_weight);
      })
      .section("gait", [&](Section& s) {
        s.number("step_time", c.gait.step_time)
            .number("double_support_ratio", c.gait.double_support_ratio)
            .number("swing_height", c.gait.swing_height)
            .number("swing_horizontal_delay", c.gait.swing_horizontal_delay)
            .number("start_hold_time", c.gait.start_hold_time)
            .number("initial_double_support_time", c.gait.initial_double_support_time)
            .number("final_double_support_time", c.gait.final_double_support_time)
            .number("settle_time", c.gait.settle_time)
            .number("max_swing_speed", c.gait.max_swing_speed)
            .number("max_swing_yaw_rate", c.gait.max_swing_yaw_rate)
            .number("reach_drop_start", c.gait.reach_drop_start)
            .number("reach_drop_gain", c.gait.reach_drop_gain);
      })
      .section("stance", [&](Section& s) {
        s.number("max_linear_velocity", c.stance.max_linear_velocity)
            .number("max_angular_velocity", c.stance.max_angular_velocity)
            .number("position_tolerance", c.stance.position_tolerance)
            .number("orientation_tolerance", c.stance.orientation_tolerance)
            .number("max_cog_distance", c.stance.max_cog_distance)
            .number("max_sole_distance", c.stance.max_sole_distance);
      })
      .section("balance", [&](Section& s) { s.number("contact_force_threshold", c.balance.contact_force_threshold); })
      .section("compliance", [&](Section& s) {
        s.number("leg_compliance", c.compliance.leg_compliance)
            .number("robot_weight", c.compliance.robot_weight)
            .number("filter_time", c.compliance.filter_time)
            .number("sole_tilt_gain", c.compliance.sole_tilt_gain)
            .number("sole_tilt_damping", c.compliance.sole_tilt_damping)
            .number("tilt_filter_time", c.compliance.tilt_filter_time);
      })
      .section("landing_feedback", [&](Section& s) {
        s.flag("enabled", c.landing.enabled)
            .number("ramp_time", c.landing.ramp_time)
            .number("decay_time", c.landing.decay_time)
            .number("max_offset", c.landing.max_offset);
      })
      .section("cop_stabilizer", [&](Section& s) {
        s.number("dcm_gain", c.cop.dcm_gain)
            .number("cop_gain", c.cop.cop_gain)
            .number("return_time", c.cop.return_time)
            .number("release_time", c.cop.release_time)
            .number("max_tilt", c.cop.max_tilt)
            .number("cop_margin", c.cop.cop_margin)
            .number("velocity_filter_time", c.cop.velocity_filter_time);
      })
      .section("ik", [&](Section& s) {
        s.number("position_tolerance", c.ik.position_tolerance)
            .number("orientation_tolerance", c.ik.orientation_tolerance)
            .integer("max_iterations", c.ik.max_iterations);
      });
  top.rejectUnknown();
  c.preview.dt = control_period;
  c.stance.dt = control_period;
  if (std::string error = validate(c); !error.empty()) throw WalkingConfigError(source + ": " + error);
  return c;
}

WalkingControllerConfig loadWalkingControllerConfig(const std::string& path) {
  const std::optional<std::string> text = readWholeFile(path);
  if (!text) throw WalkingConfigError(path + ": cannot open");
  return parseWalkingControllerConfig(*text, path);
}

}  // namespace safe_locomotion::control
