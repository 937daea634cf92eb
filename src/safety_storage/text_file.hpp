// Whole-file text I/O for exports and backups: a reader never sees a half-written file.
#pragma once

#include "safe_locomotion/safety/outcome.hpp"

#include <string>

namespace safe_locomotion::safety_storage::detail {

using safety::Outcome;
using safety::OutcomeCode;

/// Writes `text` to a temporary file beside `path`, syncs it, then moves it into place. An existing
/// `path` is kept (kStorageError, `*exists` set when given) unless `overwrite`.
Outcome writeTextFile(const std::string& path, const std::string& text, bool overwrite, bool* exists = nullptr);

/// Reads a whole file; kNotFound when it does not exist, kStorageError when it cannot be read.
Outcome readTextFile(const std::string& path, std::string* text);

}  // namespace safe_locomotion::safety_storage::detail
