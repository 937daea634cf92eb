// Whole-file reading shared by every loader (URDF, scenarios, YAML configurations). ROS-free.
#pragma once

#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace safe_locomotion {

/// The whole content of the file at `path`; nullopt when it cannot be opened or read. Callers turn
/// that into their own error, naming the file and what it was for.
inline std::optional<std::string> readWholeFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) return std::nullopt;
  return text.str();
}

}  // namespace safe_locomotion
