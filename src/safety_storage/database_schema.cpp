#include "database_schema.hpp"

#include "safe_locomotion/safety_storage/safety_cost_database.hpp"
#include "sqlite_statement.hpp"

#include <algorithm>
#include <string>

namespace safe_locomotion::safety_storage::detail {
namespace {

constexpr int kCurrentVersion = SafetyCostDatabase::kSchemaVersion;

// Version 1: one row per material (manual cost, update times), one row per trial. Combined values
// are not stored: they are computed from the trials when read.
void migrateV0ToV1(sqlite3* db) {
  execute(db,
          "CREATE TABLE materials ("
          "  label        TEXT PRIMARY KEY NOT NULL CHECK (length(label) > 0),"
          "  manual_cost  REAL CHECK (manual_cost IS NULL OR manual_cost >= 0),"
          "  first_update REAL NOT NULL,"
          "  last_update  REAL NOT NULL"
          ");"
          "CREATE TABLE trials ("
          "  id             INTEGER PRIMARY KEY AUTOINCREMENT,"
          "  stamp          REAL NOT NULL,"
          "  label          TEXT NOT NULL REFERENCES materials(label),"
          "  frame_id       TEXT NOT NULL,"
          "  position_x     REAL NOT NULL,"
          "  position_y     REAL NOT NULL,"
          "  position_z     REAL NOT NULL,"
          "  orientation_x  REAL NOT NULL,"
          "  orientation_y  REAL NOT NULL,"
          "  orientation_z  REAL NOT NULL,"
          "  orientation_w  REAL NOT NULL,"
          "  delta_force    REAL NOT NULL CHECK (delta_force > 0),"
          "  delta_position REAL NOT NULL CHECK (delta_position > 0),"
          "  stiffness      REAL NOT NULL CHECK (stiffness > 0),"
          "  safety_cost    REAL NOT NULL CHECK (safety_cost >= 0),"
          "  source         TEXT NOT NULL"
          ");"
          "CREATE INDEX trials_by_label ON trials(label);");
}

// kMigrations[v] takes a database from version v to v + 1. A new version adds one function here.
using Migration = void (*)(sqlite3*);
constexpr Migration kMigrations[] = {migrateV0ToV1};
static_assert(sizeof(kMigrations) / sizeof(kMigrations[0]) == kCurrentVersion,
              "one migration per schema version");

bool has(const SchemaState& state, const char* name) {
  return std::find(state.objects.begin(), state.objects.end(), name) != state.objects.end();
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

}  // namespace

SchemaState readSchemaState(sqlite3* db) {
  SchemaState state;
  state.application_id = queryInt64(db, "PRAGMA application_id");
  state.user_version = queryInt64(db, "PRAGMA user_version");
  Statement objects(db, "SELECT name FROM sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY name");
  while (objects.step()) state.objects.push_back(objects.columnText(0));
  state.quick_check = queryText(db, "PRAGMA quick_check(1)");
  return state;
}

SchemaVerdict judge(const SchemaState& state, std::string* reason) {
  if (state.quick_check != "ok") {
    *reason = "the database is corrupt (quick_check: " + state.quick_check + ")";
    return SchemaVerdict::kRefused;
  }
  if (state.application_id == 0 && state.user_version == 0 && state.objects.empty()) {
    return SchemaVerdict::kNeedsMigration;  // an empty SQLite file: ours to initialise
  }
  if (state.application_id != kApplicationId) {
    *reason = "it is a SQLite database of another application (application_id " +
              std::to_string(state.application_id) + ", user_version " + std::to_string(state.user_version) +
              ", objects: " + joined(state.objects) + ")";
    return SchemaVerdict::kRefused;
  }
  if (state.user_version > kCurrentVersion) {
    *reason = "its schema version " + std::to_string(state.user_version) + " is newer than this build's " +
              std::to_string(kCurrentVersion) + "; use a newer safe_locomotion";
    return SchemaVerdict::kRefused;
  }
  if (state.user_version < 1) {
    *reason = "its schema version " + std::to_string(state.user_version) + " is invalid";
    return SchemaVerdict::kRefused;
  }
  if (state.user_version < kCurrentVersion) return SchemaVerdict::kNeedsMigration;
  if (!has(state, "materials") || !has(state, "trials")) {
    *reason = "it is damaged: schema version " + std::to_string(state.user_version) +
              " but tables missing (objects: " + joined(state.objects) + ")";
    return SchemaVerdict::kRefused;
  }
  return SchemaVerdict::kCurrent;
}

void migrateToCurrent(sqlite3* db) {
  Transaction transaction(db, Transaction::Kind::kWrite);
  const SchemaState state = readSchemaState(db);  // again, now that no other writer can interfere
  std::string reason;
  const SchemaVerdict verdict = judge(state, &reason);
  if (verdict == SchemaVerdict::kRefused) throw StorageFailure("cannot migrate: " + reason);
  if (verdict == SchemaVerdict::kCurrent) return;  // someone else migrated it meanwhile
  for (auto version = state.user_version; version < kCurrentVersion; ++version) kMigrations[version](db);
  // Pragmas take no bound parameters; both values are compile-time integers.
  execute(db, ("PRAGMA application_id = " + std::to_string(kApplicationId)).c_str());
  execute(db, ("PRAGMA user_version = " + std::to_string(kCurrentVersion)).c_str());
  transaction.commit();
}

}  // namespace safe_locomotion::safety_storage::detail
