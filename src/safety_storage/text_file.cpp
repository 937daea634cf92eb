#include "text_file.hpp"

#include "file_permissions.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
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

std::string validatePath(const std::string& path) {
  if (path.empty()) return "path is empty";
  if (path.size() > kMaxPathBytes) {
    return "path is " + std::to_string(path.size()) + " bytes long, more than " + std::to_string(kMaxPathBytes);
  }
  if (path.find('\0') != std::string::npos) return "path contains a NUL byte";
  return {};
}

Outcome writeTextFile(const std::string& path, const std::string& text, bool overwrite, bool* exists) {
  if (exists != nullptr) *exists = false;
  const std::string problem = validatePath(path);
  if (!problem.empty()) return Outcome::error(OutcomeCode::kInvalidArgument, "file " + problem);
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    return storageError(path, "directory '" + directory.string() + "' does not exist");
  }
  const fs::file_status status = fs::status(target, error);  // a symbolic link is judged by its target
  if (fs::exists(status)) {
    // rename() would replace a device node (/dev/null) or an empty directory: only regular files are replaced.
    if (!fs::is_regular_file(status)) {
      if (exists != nullptr) *exists = true;
      return storageError(path, fs::is_directory(status) ? "is a directory" : "is not a regular file; left untouched");
    }
    if (!overwrite) {
      if (exists != nullptr) *exists = true;
      return storageError(path, "exists and overwrite was not requested; left untouched");
    }
    if (!writableByModeBits(target)) return storageError(path, "is read-only; left untouched");
  }
  if (!writableByModeBits(directory)) {
    return storageError(path, "directory '" + directory.string() + "' is read-only; nothing written");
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
  const std::string problem = validatePath(path);
  if (!problem.empty()) return Outcome::error(OutcomeCode::kInvalidArgument, "file " + problem);
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) return Outcome::error(OutcomeCode::kNotFound, "file '" + path + "' does not exist");
  if (!fs::is_regular_file(status)) return storageError(path, "is not a regular file");
  // O_NONBLOCK: a file swapped for a FIFO, or a kernel file that waits for data, fails instead of hanging.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return storageError(path, "cannot be opened: " + systemError());
  const auto fail = [&](Outcome outcome) {
    ::close(fd);
    return outcome;
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return fail(storageError(path, "is not a regular file"));
  const auto too_large = [&] {
    return Outcome::error(OutcomeCode::kInvalidArgument, "file '" + path + "' is larger than " +
                                                             std::to_string(kMaxReadBytes >> 20) + " MiB");
  };
  if (static_cast<std::uintmax_t>(info.st_size) > kMaxReadBytes) return fail(too_large());
  std::string content;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(storageError(path, "cannot be read: " + systemError()));
    if (n == 0) break;
    content.append(buffer.data(), static_cast<std::size_t>(n));
    if (content.size() > kMaxReadBytes) return fail(too_large());  // grew while being read
  }
  ::close(fd);
  *text = std::move(content);
  return Outcome::ok();
}

}  // namespace safe_locomotion::safety_storage::detail
