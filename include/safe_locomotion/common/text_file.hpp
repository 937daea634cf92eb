// Whole-file reading shared by every loader (URDF, scenarios, YAML configurations). ROS-free.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace safe_locomotion {

/// Files larger than this are refused by readWholeFile: no configuration comes near it, and a request
/// naming a huge file must not stall its node [bytes].
constexpr std::size_t kMaxTextFileBytes = 16u << 20;

/// The whole content of the regular file at `path`; nullopt when the path holds a NUL, names anything
/// but a regular file (a FIFO, a device, a directory), is larger than `max_bytes`, or cannot be opened
/// or read. Never blocks on a special file (opened non-blocking). Callers turn nullopt into their own
/// error, naming the file and what it was for.
std::optional<std::string> readWholeFile(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace safe_locomotion
