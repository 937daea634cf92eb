// Whole-file text I/O for exports, backups and imports: a reader never sees a half-written file, the
// permission bits are honoured even by root, and only regular files are read or replaced.
#pragma once

#include "safe_locomotion/safety/outcome.hpp"

#include <cstddef>
#include <string>

namespace safe_locomotion::safety_storage::detail {

using safety::Outcome;
using safety::OutcomeCode;

/// Longest path accepted in a request [bytes] (Linux PATH_MAX).
constexpr std::size_t kMaxPathBytes = 4096;
/// Largest file readTextFile() reads [bytes]: an export of about 10^5 trials.
constexpr std::size_t kMaxReadBytes = 64u << 20;

/// Empty when `path` can name a file (non-empty, at most kMaxPathBytes, no NUL byte), else the reason.
std::string validatePath(const std::string& path);

/// Writes `text` to a temporary file beside `path`, syncs it, then moves it into place. An existing
/// `path` is kept (kStorageError, `*exists` set when given) unless `overwrite`. kStorageError, and
/// nothing written, when the directory or an existing `path` has every write bit cleared (whoever
/// runs it) or cannot be written, or when `path` exists and is not a regular file (a directory,
/// /dev/null, a FIFO). kInvalidArgument when validatePath() refuses `path`.
Outcome writeTextFile(const std::string& path, const std::string& text, bool overwrite, bool* exists = nullptr);

/// Reads a whole regular file of at most kMaxReadBytes without ever blocking; kNotFound when it does
/// not exist, kInvalidArgument when the path is invalid or the file too large, kStorageError when it
/// is not a regular file or cannot be read.
Outcome readTextFile(const std::string& path, std::string* text);

}  // namespace safe_locomotion::safety_storage::detail
