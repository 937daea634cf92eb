#include "safe_locomotion/common/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <vector>

namespace safe_locomotion {

std::optional<std::string> readWholeFile(const std::string& path, std::size_t max_bytes) {
  if (path.empty() || path.find('\0') != std::string::npos) return std::nullopt;
  // O_NONBLOCK: a FIFO without a writer, or a kernel file that waits for data, fails instead of hanging.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> result;
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) <= max_bytes) {
    std::string content;
    std::vector<char> buffer(1 << 16);
    bool ok = true;
    for (;;) {
      const ssize_t n = ::read(fd, buffer.data(), buffer.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ok = n == 0;
        break;
      }
      content.append(buffer.data(), static_cast<std::size_t>(n));
      if (content.size() > max_bytes) {  // grew while being read
        ok = false;
        break;
      }
    }
    if (ok) result = std::move(content);
  }
  ::close(fd);
  return result;
}

}  // namespace safe_locomotion
