// The database's versioned schema: how a file is recognised, and the forward migrations.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <vector>

namespace safe_locomotion::safety_storage::detail {

/// PRAGMA application_id of every safe_locomotion safety-cost database ("SLCD").
constexpr std::int32_t kApplicationId = 0x534C4344;

/// What a SQLite file says about itself.
struct SchemaState {
  std::int64_t application_id{0};
  std::int64_t user_version{0};
  std::vector<std::string> objects;  ///< names in sqlite_master (tables, indexes, ...)
  std::string quick_check;           ///< PRAGMA quick_check: "ok" when sound
};

enum class SchemaVerdict {
  kCurrent,       ///< ours, at the current version: use as is
  kNeedsMigration,///< ours at an older version, or an empty file: migrate forward
  kRefused,       ///< not ours, newer, or damaged: do not touch
};

/// Reads the state with read-only queries; throws StorageFailure when the file cannot be read.
SchemaState readSchemaState(sqlite3* db);

/// Judges a state against this build; `reason` gets a sentence when refused.
SchemaVerdict judge(const SchemaState& state, std::string* reason);

/// Brings an empty or older database to the current version in one transaction (BEGIN IMMEDIATE);
/// re-checks the version inside it, so concurrent openers migrate once. Throws StorageFailure.
void migrateToCurrent(sqlite3* db);

}  // namespace safe_locomotion::safety_storage::detail
