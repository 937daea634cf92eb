// Thin RAII layer over the SQLite C API: connection handle, prepared statement, transaction.
// Failures throw StorageFailure, which the database turns into a kStorageError outcome.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace safe_locomotion::safety_storage::detail {

/// A SQLite call failed; what() names the operation and SQLite's message.
class StorageFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SqliteCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using SqliteHandle = std::unique_ptr<sqlite3, SqliteCloser>;

/// Throws StorageFailure "<what>: <SQLite's message>" unless `rc` is SQLITE_OK, SQLITE_ROW or SQLITE_DONE.
void check(sqlite3* db, int rc, const std::string& what);

/// Runs SQL text without parameters (schema statements, BEGIN/COMMIT, pragmas).
void execute(sqlite3* db, const char* sql);

/// A prepared statement; parameters are bound by 1-based index, never spliced into the SQL.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, const std::string& value);
  Statement& bindNull(int index);

  /// Advances: true when a row is available, false when done; throws on error.
  bool step();
  /// Steps a statement that returns no row (INSERT, UPDATE, DELETE).
  void run();
  /// Clears the bindings and rewinds, so the statement can run again.
  void reset();

  double columnDouble(int column) const;
  std::int64_t columnInt64(int column) const;
  std::string columnText(int column) const;
  bool columnIsNull(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_{nullptr};
};

/// BEGIN on construction; ROLLBACK on destruction unless commit() succeeded, so that an error
/// anywhere in between stores nothing.
class Transaction {
 public:
  enum class Kind { kRead, kWrite };  ///< kRead: BEGIN DEFERRED; kWrite: BEGIN IMMEDIATE
  Transaction(sqlite3* db, Kind kind);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  sqlite3* db_;
  bool open_{false};
};

/// Single-value helpers for pragmas and counts.
std::int64_t queryInt64(sqlite3* db, const char* sql);
std::string queryText(sqlite3* db, const char* sql);

}  // namespace safe_locomotion::safety_storage::detail
