#include "database_file.hpp"

#include "database_schema.hpp"
#include "file_permissions.hpp"

#include <array>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace safe_locomotion::safety_storage::detail {
namespace {

namespace fs = std::filesystem;

constexpr int kBusyTimeoutMs = 5000;

// First 16 bytes of every SQLite 3 file; a non-empty file without them is not a database.
bool hasSqliteHeader(const fs::path& path) {
  static constexpr char kMagic[16] = "SQLite format 3";  // 15 characters and the terminating NUL
  std::array<char, 16> header{};
  std::ifstream file(path, std::ios::binary);
  return file.read(header.data(), header.size()) && std::memcmp(header.data(), kMagic, sizeof(kMagic)) == 0;
}

// "file:" URI for a path, percent-encoding every byte outside the unreserved set and '/'.
std::string fileUri(const fs::path& path, const char* query) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string uri = "file:";
  for (unsigned char c : fs::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 0xF];
    }
  }
  return uri + "?" + query;
}

// Opens and proves the file readable with one query; throws StorageFailure on any failure.
SqliteHandle openProbed(const std::string& name, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &raw, flags | SQLITE_OPEN_EXRESCODE, nullptr);
  SqliteHandle db(raw);
  check(db.get(), rc, "opening");
  check(db.get(), sqlite3_busy_timeout(db.get(), kBusyTimeoutMs), "setting the busy timeout");
  queryInt64(db.get(), "SELECT count(*) FROM sqlite_master");
  return db;
}

// Read-only connection, also for judging a file before it is known to be ours. A plain read-only
// connection to a WAL database creates -wal and -shm files beside it (whenever the directory lets
// it, as it always does for root) and leaves them there. So without a writer's -wal file the
// immutable form is used: it reads only the file itself (no -wal/-shm, no locks, no checkpoint) and
// is exact while no writer is active (none of our processes writes a file it judges read-only).
// With a -wal file a writer may be active: read through it.
SqliteHandle openReadOnly(const fs::path& path) {
  if (fs::exists(path.string() + "-wal")) return openProbed(path.string(), SQLITE_OPEN_READONLY);
  return openProbed(fileUri(path, "immutable=1"), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
}

void configureForWriting(sqlite3* db) {
  if (queryText(db, "PRAGMA journal_mode = WAL") != "wal") throw StorageFailure("could not enable the WAL journal");
  execute(db, "PRAGMA synchronous = FULL");
  execute(db, "PRAGMA foreign_keys = ON");
}

OpenedDatabase createNew(const fs::path& path) {
  SqliteHandle db;
  try {
    db = openProbed(path.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    configureForWriting(db.get());
    migrateToCurrent(db.get());
  } catch (const StorageFailure& failure) {
    db.reset();
    std::error_code ignored;  // the file is ours: do not leave a half-made one behind
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path.string() + suffix, ignored);
    throw StorageFailure("cannot create the database: " + std::string(failure.what()));
  }
  return {std::move(db), false};
}

}  // namespace

OpenedDatabase openDatabaseFile(const std::string& path_text) {
  const fs::path path(path_text);
  const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const auto fail = [&](const std::string& reason) {
    return StorageFailure("database '" + path_text + "': " + reason);
  };
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw fail("directory '" + directory.string() + "' does not exist (it is not created)");
  }
  const bool directory_writable = writableByModeBits(directory);
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    if (!directory_writable) throw fail("does not exist and directory '" + directory.string() + "' is read-only");
    try {
      return createNew(path);
    } catch (const StorageFailure& failure) {
      throw fail(failure.what());
    }
  }
  if (!fs::is_regular_file(status)) throw fail("is not a regular file");
  const auto size = fs::file_size(path, error);
  if (error) throw fail("cannot read its size: " + error.message());
  if (size > 0 && !hasSqliteHeader(path)) throw fail("is not a SQLite database (no SQLite header); left untouched");

  const bool may_write = directory_writable && writableByModeBits(path);
  std::string reason;
  SchemaVerdict verdict = SchemaVerdict::kNeedsMigration;  // an empty file is an empty SQLite database
  if (size > 0) {
    // Judge without writing anything: no checkpoint on close, no -wal/-shm files left beside it.
    try {
      verdict = judge(readSchemaState(openReadOnly(path).get()), &reason);
    } catch (const StorageFailure& failure) {
      throw fail(std::string("cannot be read as a SQLite database (") + failure.what() + "); left untouched");
    }
    if (verdict == SchemaVerdict::kRefused) throw fail(reason + "; left untouched");
  }
  if (!may_write) {
    if (verdict != SchemaVerdict::kCurrent) throw fail("needs initialising or migrating but is read-only");
    try {
      return {openReadOnly(path), true};
    } catch (const StorageFailure& failure) {
      throw fail(failure.what());
    }
  }
  try {
    SqliteHandle db = openProbed(path.string(), SQLITE_OPEN_READWRITE);
    configureForWriting(db.get());
    if (verdict != SchemaVerdict::kCurrent) migrateToCurrent(db.get());
    return {std::move(db), false};
  } catch (const StorageFailure& failure) {
    if (verdict != SchemaVerdict::kCurrent) throw fail(failure.what());
  }
  try {
    return {openReadOnly(path), true};  // e.g. locked for writing elsewhere: reads still work
  } catch (const StorageFailure& failure) {
    throw fail(failure.what());
  }
}

}  // namespace safe_locomotion::safety_storage::detail
