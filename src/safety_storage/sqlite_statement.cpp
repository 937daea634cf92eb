#include "sqlite_statement.hpp"

namespace safe_locomotion::safety_storage::detail {

void check(sqlite3* db, int rc, const std::string& what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  const char* message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  throw StorageFailure(what + ": " + (message != nullptr ? message : sqlite3_errstr(rc)));
}

void execute(sqlite3* db, const char* sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    throw StorageFailure(std::string("'") + sql + "' failed: " + message);
  }
}

Statement::Statement(sqlite3* db, const char* sql) : db_(db) {
  check(db_, sqlite3_prepare_v2(db_, sql, -1, &statement_, nullptr), std::string("preparing '") + sql + "'");
}

Statement::~Statement() { sqlite3_finalize(statement_); }

Statement& Statement::bind(int index, double value) {
  check(db_, sqlite3_bind_double(statement_, index, value), "binding a number");
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  check(db_, sqlite3_bind_int64(statement_, index, value), "binding an integer");
  return *this;
}

Statement& Statement::bind(int index, const std::string& value) {
  check(db_, sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT),
        "binding a text");
  return *this;
}

Statement& Statement::bindNull(int index) {
  check(db_, sqlite3_bind_null(statement_, index), "binding null");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  check(db_, rc, std::string("running '") + sqlite3_sql(statement_) + "'");
  return false;
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

double Statement::columnDouble(int column) const { return sqlite3_column_double(statement_, column); }

std::int64_t Statement::columnInt64(int column) const { return sqlite3_column_int64(statement_, column); }

std::string Statement::columnText(int column) const {
  const auto* text = sqlite3_column_text(statement_, column);
  const int size = sqlite3_column_bytes(statement_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size)) : std::string();
}

bool Statement::columnIsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

Transaction::Transaction(sqlite3* db, Kind kind) : db_(db) {
  execute(db_, kind == Kind::kWrite ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
  open_ = true;
}

Transaction::~Transaction() {
  // Only reached with open_ on an error path: undo everything of this transaction.
  if (open_ && !sqlite3_get_autocommit(db_)) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  execute(db_, "COMMIT");
  open_ = false;
}

std::int64_t queryInt64(sqlite3* db, const char* sql) {
  Statement statement(db, sql);
  if (!statement.step()) throw StorageFailure(std::string("'") + sql + "' returned no row");
  return statement.columnInt64(0);
}

std::string queryText(sqlite3* db, const char* sql) {
  Statement statement(db, sql);
  if (!statement.step()) throw StorageFailure(std::string("'") + sql + "' returned no row");
  return statement.columnText(0);
}

}  // namespace safe_locomotion::safety_storage::detail
