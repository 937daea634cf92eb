#include "safe_locomotion/perception/segmenter_config.hpp"

#include "safe_locomotion/perception/perception_error.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

namespace safe_locomotion::perception {

std::string validate(const SegmenterConfig& c) {
  if (c.class_names.empty()) return "class_names is empty";
  std::set<std::string> seen;
  for (const std::string& name : c.class_names) {
    if (name.empty()) return "class_names has an empty name";
    if (!seen.insert(name).second) return "class name '" + name + "' appears twice";
  }
  if (c.class_names.size() > 255) return "more than 255 classes do not fit an 8-bit label image";
  if (c.input_width <= 0 || c.input_height <= 0 || c.input_width % 32 || c.input_height % 32) {
    return "input_width and input_height must be positive multiples of 32 [px]";
  }
  if (!(std::isfinite(c.scale) && c.scale > 0.0)) return "scale must be finite and > 0";
  for (double m : c.mean) {
    if (!std::isfinite(m)) return "mean must be finite";
  }
  if (c.threads < 1) return "threads must be >= 1";
  return {};
}

void loadModelDescription(const std::string& yaml_path, SegmenterConfig& config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw PerceptionError("model description '" + yaml_path + "': " + e.what());
  }
  auto need = [&](const char* key) {
    if (!root[key]) throw PerceptionError("model description '" + yaml_path + "': missing key '" + key + "'");
    return root[key];
  };
  SegmenterConfig c = config;
  try {
    c.class_names = need("classes").as<std::vector<std::string>>();
    const auto mean = need("mean").as<std::vector<double>>();
    if (mean.size() != 3) throw PerceptionError("model description '" + yaml_path + "': mean needs 3 values");
    for (int i = 0; i < 3; ++i) c.mean[i] = mean[i];
    c.scale = need("scale").as<double>();
    c.input_width = need("input_width").as<int>();
    c.input_height = need("input_height").as<int>();
  } catch (const YAML::Exception& e) {
    throw PerceptionError("model description '" + yaml_path + "': " + e.what());
  }
  const std::string why = validate(c);
  if (!why.empty()) throw PerceptionError("model description '" + yaml_path + "': " + why);
  config = c;
}

}  // namespace safe_locomotion::perception
