// Whole-file reading for the planner's YAML loaders (private to src/planner).
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace safe_locomotion::planner {

/// The text of `path`; throws std::runtime_error "<path>: cannot open the <what>" when unreadable.
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the " + what);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace safe_locomotion::planner
