#include "safe_locomotion/control/ascertainment_config.hpp"

#include "safe_locomotion/common/yaml_reader.hpp"

namespace safe_locomotion::control {
namespace {

void readMargins(const YamlReader& r, const YAML::Node& node, const std::string& where, ZmpMargins& m) {
  if (!node) return;
  r.expectKeys(node, where, {"front_margin", "rear_margin", "limit", "max_stride"});
  r.read(node, "front_margin", where, m.front_margin);
  r.read(node, "rear_margin", where, m.rear_margin);
  r.read(node, "limit", where, m.limit);
  r.read(node, "max_stride", where, m.max_stride);
}

void load(const YamlReader& r, AscertainmentConfig& out) {
  AscertainmentConfig c = out;
  const YAML::Node& root = r.root();
  if (!root || root.IsNull()) return;
  r.expectKeys(root, "", {"method", "motion", "balancer", "zmp_limit", "estimator"});
  if (root["method"]) {
    std::string name;
    r.read(root, "method", "", name);
    if (!parseBalanceMethod(name, &c.method))
      r.fail(root["method"], "method", "must be position_and_force, position_only or force_only");
  }
  if (const YAML::Node m = root["motion"]) {
    r.expectKeys(m, "motion", {"cog_speed", "swing_speed", "lift_height", "approach_height", "settle_time", "step_on_time",
                               "wait_time", "check_time", "step_off_time", "stepping_amount", "force_only_extra",
                               "envelope_tolerance"});
    MotionParameters& p = c.motion;
    r.read(m, "cog_speed", "motion", p.cog_speed);
    r.read(m, "swing_speed", "motion", p.swing_speed);
    r.read(m, "lift_height", "motion", p.lift_height);
    r.read(m, "approach_height", "motion", p.approach_height);
    r.read(m, "settle_time", "motion", p.settle_time);
    r.read(m, "step_on_time", "motion", p.step_on_time);
    r.read(m, "wait_time", "motion", p.wait_time);
    r.read(m, "check_time", "motion", p.check_time);
    r.read(m, "step_off_time", "motion", p.step_off_time);
    r.read(m, "stepping_amount", "motion", p.stepping_amount);
    r.read(m, "force_only_extra", "motion", p.force_only_extra);
    r.read(m, "envelope_tolerance", "motion", p.envelope_tolerance);
    if (const std::string e = validate(p); !e.empty()) r.fail(m, "motion", e);
  }
  if (const YAML::Node b = root["balancer"]) {
    r.expectKeys(b, "balancer", {"gain", "update_rate", "blend_time", "max_force", "contact_threshold", "force_only_reference",
                                 "stepping_tolerance", "force_filter_time", "collapse_ratio", "collapse_min_peak", "sensor_timeout", "abort_time",
                                 "mass", "gravity"});
    BalancerParameters& p = c.balancer;
    r.read(b, "gain", "balancer", p.force.gain);
    r.read(b, "update_rate", "balancer", p.force.update_rate);
    r.read(b, "blend_time", "balancer", p.force.blend_time);
    r.read(b, "max_force", "balancer", p.force.max_force);
    r.read(b, "contact_threshold", "balancer", p.contact_threshold);
    r.read(b, "force_only_reference", "balancer", p.force_only_reference);
    r.read(b, "stepping_tolerance", "balancer", p.stepping.tolerance);
    r.read(b, "force_filter_time", "balancer", p.force_filter_time);
    r.read(b, "collapse_ratio", "balancer", p.collapse_ratio);
    r.read(b, "collapse_min_peak", "balancer", p.collapse_min_peak);
    r.read(b, "sensor_timeout", "balancer", p.sensor_timeout);
    r.read(b, "abort_time", "balancer", p.abort_time);
    r.read(b, "mass", "balancer", p.mass);
    r.read(b, "gravity", "balancer", p.gravity);
  }
  if (const YAML::Node z = root["zmp_limit"]) {
    r.expectKeys(z, "zmp_limit", {"forward", "backward", "sideways"});
    readMargins(r, z["forward"], "zmp_limit.forward", c.balancer.zmp.forward);
    readMargins(r, z["backward"], "zmp_limit.backward", c.balancer.zmp.backward);
    readMargins(r, z["sideways"], "zmp_limit.sideways", c.balancer.zmp.sideways);
  }
  if (const YAML::Node e = root["estimator"]) {
    r.expectKeys(e, "estimator", {"max_force_std", "max_force_drift", "max_position_drift", "crossing_force_band",
                                  "min_delta_position"});
    r.read(e, "max_force_std", "estimator", c.estimator.max_force_std);
    r.read(e, "max_force_drift", "estimator", c.estimator.max_force_drift);
    r.read(e, "max_position_drift", "estimator", c.estimator.max_position_drift);
    r.read(e, "crossing_force_band", "estimator", c.estimator.crossing_force_band);
    r.read(e, "min_delta_position", "estimator", c.estimator.min_delta_position);
  }
  c.balancer.stepping.reference_amount = c.motion.stepping_amount;
  c.estimator.contact_threshold = c.balancer.contact_threshold;
  if (const std::string e = validate(c); !e.empty()) throw ConfigError(r.file() + ": " + e);
  out = c;
}

}  // namespace

std::string validate(const AscertainmentConfig& c) {
  if (std::string e = validate(c.motion); !e.empty()) return e;
  if (std::string e = validate(c.balancer); !e.empty()) return e;
  if (!(c.balancer.stepping.reference_amount == c.motion.stepping_amount))
    return "balancer stepping reference must equal motion.stepping_amount";
  safety::StiffnessEstimatorParameters e = c.estimator;
  e.contact_threshold = c.balancer.contact_threshold;
  if (std::string error = safety::validate(e); !error.empty()) return "estimator: " + error;
  return "";
}

void loadAscertainmentConfig(const std::string& path, AscertainmentConfig& config) {
  load(YamlReader::fromFile(path), config);
}

void loadAscertainmentConfigText(const std::string& text, const std::string& name, AscertainmentConfig& config) {
  load(YamlReader::fromString(text, name), config);
}

}  // namespace safe_locomotion::control
