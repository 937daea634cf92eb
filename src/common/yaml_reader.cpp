#include "safe_locomotion/common/yaml_reader.hpp"

namespace safe_locomotion {

YamlReader YamlReader::fromFile(const std::string& path) {
  try {
    return YamlReader(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("cannot open '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML error: " + e.what());
  }
}

YamlReader YamlReader::fromString(const std::string& text, const std::string& name) {
  try {
    return YamlReader(YAML::Load(text), name);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ": YAML error: " + e.what());
  }
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& why) const {
  std::string where = file_;
  if (node.IsDefined() && node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  throw ConfigError(where + ": '" + key + "': " + why);
}

void YamlReader::expectKeys(const YAML::Node& node, const std::string& where, const std::set<std::string>& keys) const {
  if (!node.IsMap()) fail(node, where, "must be a map");
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (keys.count(key) == 0) fail(item.first, join(where, key), "unknown key");
  }
}

void YamlReader::expectList(const YAML::Node& node, const std::string& where) const {
  if (!node.IsSequence()) fail(node, where, "must be a list");
}

}  // namespace safe_locomotion
