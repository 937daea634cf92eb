// File and document reading for the planner's YAML loaders (private to src/planner).
#pragma once

#include "safe_locomotion/common/text_file.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace safe_locomotion::planner {

/// The text of `path`; throws std::runtime_error "<path>: cannot open the <what>" when unreadable.
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::optional<std::string> text = readWholeFile(path);
  if (!text) throw std::runtime_error(path + ": cannot open the " + what);
  return std::move(*text);
}

/// The document's top-level map; throws std::runtime_error "<source>: YAML syntax: ..." or
/// "<source>: top level must be a map".
inline YAML::Node parseYamlMap(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source_name + ": YAML syntax: " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(source_name + ": top level must be a map");
  return root;
}

}  // namespace safe_locomotion::planner
