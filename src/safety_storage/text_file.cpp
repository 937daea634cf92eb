#include "text_file.hpp"

#include "safe_locomotion/common/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace safe_locomotion::safety_storage::detail {
namespace {

namespace fs = std::filesystem;

Outcome storageError(const std::string& path, const std::string& what) {
  return Outcome::error(OutcomeCode::kStorageError, "file '" + path + "': " + what);
}

std::string systemError() { return std::strerror(errno); }

bool writeAll(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

// So that the new directory entry survives a power cut too.
void syncDirectory(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

Outcome writeTextFile(const std::string& path, const std::string& text, bool overwrite, bool* exists) {
  if (exists != nullptr) *exists = false;
  if (path.empty()) return Outcome::error(OutcomeCode::kInvalidArgument, "file path is empty");
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    return storageError(path, "directory '" + directory.string() + "' does not exist");
  }
  if (fs::is_directory(target, error)) return storageError(path, "is a directory");
  if (!overwrite && fs::exists(target, error)) {
    if (exists != nullptr) *exists = true;
    return storageError(path, "exists and overwrite was not requested; left untouched");
  }
  std::string temporary_name = path + ".tmp-XXXXXX";
  std::vector<char> name_buffer(temporary_name.begin(), temporary_name.end());
  name_buffer.push_back('\0');
  const int fd = ::mkstemp(name_buffer.data());
  if (fd < 0) return storageError(path, "cannot create a temporary file: " + systemError());
  temporary_name = name_buffer.data();
  const bool written = ::fchmod(fd, 0644) == 0 && writeAll(fd, text) && ::fsync(fd) == 0;
  const std::string write_error = written ? "" : systemError();
  if (::close(fd) != 0 || !written) {
    ::unlink(temporary_name.c_str());
    return storageError(path, "cannot write: " + write_error);
  }
  if (overwrite) {
    if (::rename(temporary_name.c_str(), path.c_str()) != 0) {
      const std::string reason = systemError();
      ::unlink(temporary_name.c_str());
      return storageError(path, "cannot move into place: " + reason);
    }
  } else {
    // link() refuses an existing target atomically, unlike rename().
    const int linked = ::link(temporary_name.c_str(), path.c_str());
    const int link_errno = errno;
    ::unlink(temporary_name.c_str());
    if (linked != 0) {
      if (link_errno == EEXIST && exists != nullptr) *exists = true;
      return storageError(path, link_errno == EEXIST ? "exists and overwrite was not requested; left untouched"
                                                     : "cannot move into place: " + std::string(std::strerror(link_errno)));
    }
  }
  syncDirectory(directory);
  return Outcome::ok();
}

Outcome readTextFile(const std::string& path, std::string* text) {
  std::error_code error;
  if (!fs::exists(path, error)) return Outcome::error(OutcomeCode::kNotFound, "file '" + path + "' does not exist");
  if (!fs::is_regular_file(path, error)) return storageError(path, "is not a regular file");
  std::optional<std::string> content = readWholeFile(path);
  if (!content) return storageError(path, "cannot be opened or read");
  *text = std::move(*content);
  return Outcome::ok();
}

}  // namespace safe_locomotion::safety_storage::detail
