// Whether the database may write a file or into a directory. Root ignores permission bits, so the
// bits are honoured explicitly: a file or directory whose write bits are all cleared (chmod 444 /
// 555) is read-only for everyone, root included.
#pragma once

#include <filesystem>

namespace safe_locomotion::safety_storage::detail {

/// True when `path` (file or directory, symbolic links followed) has a write permission bit set and
/// the process may write it.
bool writableByModeBits(const std::filesystem::path& path);

}  // namespace safe_locomotion::safety_storage::detail
