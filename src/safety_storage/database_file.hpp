// Opening the database file: refuse what is not ours without touching it, prefer read-write and
// fall back to read-only, create only when the file does not exist.
#pragma once

#include "sqlite_statement.hpp"

#include <string>

namespace safe_locomotion::safety_storage::detail {

struct OpenedDatabase {
  SqliteHandle db;
  bool read_only{false};
};

/// Opens `path` as a safety-cost database at the current schema version (migrating or creating it
/// when writable). Throws StorageFailure with a sentence naming the file and the reason.
OpenedDatabase openDatabaseFile(const std::string& path);

}  // namespace safe_locomotion::safety_storage::detail
