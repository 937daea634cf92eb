// The one YAML configuration reader: every key optional (the caller's struct holds the default),
// unknown keys and wrong types are errors that name the file, the key path and the line, so a typo
// never silently falls back to a default. ROS-free (yaml-cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace safe_locomotion {

/// A configuration file is missing, malformed or out of range; what() names the file, key and line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  /// Loads `path`; throws ConfigError when it cannot be opened or parsed.
  static YamlReader fromFile(const std::string& path);
  /// Parses `text`, reported as `name` in errors; throws ConfigError on a YAML error.
  static YamlReader fromString(const std::string& text, const std::string& name);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  /// Throws ConfigError "file:line: 'key': why".
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& why) const;
  /// `node` must be a map whose keys are all in `keys`.
  void expectKeys(const YAML::Node& node, const std::string& where, const std::set<std::string>& keys) const;
  /// `node` must be a list.
  void expectList(const YAML::Node& node, const std::string& where) const;
  /// Reads node[key] into `value` when present (floating point values must be finite).
  template <typename T>
  void read(const YAML::Node& node, const std::string& key, const std::string& where, T& value) const {
    const YAML::Node child = node[key];
    if (!child) return;
    const std::string path = join(where, key);
    try {
      value = child.as<T>();
    } catch (const YAML::Exception&) {
      fail(child, path, "wrong type");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) fail(child, path, "must be finite");
    }
  }
  /// "where.key", or "key" at the top level.
  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  YamlReader(YAML::Node root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}
  YAML::Node root_;
  std::string file_;
};

}  // namespace safe_locomotion
