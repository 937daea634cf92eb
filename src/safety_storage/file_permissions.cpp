#include "file_permissions.hpp"

#include <unistd.h>

#include <system_error>

namespace safe_locomotion::safety_storage::detail {

bool writableByModeBits(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::perms perms = fs::status(path, error).permissions();
  if (error) return false;
  const fs::perms write_bits = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  return (perms & write_bits) != fs::perms::none && ::access(path.c_str(), W_OK) == 0;
}

}  // namespace safe_locomotion::safety_storage::detail
