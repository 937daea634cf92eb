#include "safe_locomotion/safety_storage/safety_cost_database.hpp"

#include "database_file.hpp"
#include "database_yaml.hpp"
#include "safe_locomotion/safety/robust_statistics.hpp"
#include "safe_locomotion/safety/trial_validation.hpp"
#include "sqlite_statement.hpp"
#include "text_file.hpp"

#include <chrono>
#include <ctime>
#include <exception>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace safe_locomotion::safety_storage {

struct SafetyCostDatabase::Connection {
  detail::SqliteHandle db;
  bool read_only{false};
};

namespace {

using detail::Statement;
using detail::StorageFailure;
using detail::Transaction;

double now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

Outcome invalid(std::string message) { return Outcome::error(OutcomeCode::kInvalidArgument, std::move(message)); }

// Runs `body`, turning storage failures (and anything unexpected) into kStorageError: the API never throws.
template <typename Body>
Outcome guarded(const std::string& path, Body&& body) {
  try {
    return body();
  } catch (const StorageFailure& failure) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path + "': " + failure.what());
  } catch (const std::exception& error) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path + "': unexpected error: " + error.what());
  }
}

// ---- reading ----

struct MaterialRow {
  std::string label;
  std::optional<double> manual_cost;
  double first_update{0.0};
  double last_update{0.0};
};

constexpr const char* kTrialColumns =
    "id, stamp, label, frame_id, position_x, position_y, position_z, orientation_x, orientation_y, "
    "orientation_z, orientation_w, delta_force, delta_position, stiffness, safety_cost, source";

Trial trialFrom(const Statement& row) {
  Trial trial;
  trial.id = row.columnInt64(0);
  trial.stamp = row.columnDouble(1);
  trial.label = row.columnText(2);
  trial.foothold.frame_id = row.columnText(3);
  trial.foothold.position = Eigen::Vector3d(row.columnDouble(4), row.columnDouble(5), row.columnDouble(6));
  trial.foothold.orientation =
      Eigen::Quaterniond(row.columnDouble(10), row.columnDouble(7), row.columnDouble(8), row.columnDouble(9));
  trial.delta_force = row.columnDouble(11);
  trial.delta_position = row.columnDouble(12);
  trial.stiffness = row.columnDouble(13);
  trial.safety_cost = row.columnDouble(14);
  trial.source = row.columnText(15);
  return trial;
}

// Label "" = every label.
std::vector<MaterialRow> readMaterials(sqlite3* db, const std::string& label) {
  Statement query(db,
                  "SELECT label, manual_cost, first_update, last_update FROM materials "
                  "WHERE ?1 = '' OR label = ?1 ORDER BY label");
  query.bind(1, label);
  std::vector<MaterialRow> rows;
  while (query.step()) {
    MaterialRow row;
    row.label = query.columnText(0);
    if (!query.columnIsNull(1)) row.manual_cost = query.columnDouble(1);
    row.first_update = query.columnDouble(2);
    row.last_update = query.columnDouble(3);
    rows.push_back(std::move(row));
  }
  return rows;
}

// Label "" = every label; oldest first.
std::vector<Trial> readTrials(sqlite3* db, const std::string& label) {
  const std::string sql = std::string("SELECT ") + kTrialColumns +
                          " FROM trials WHERE ?1 = '' OR label = ?1 ORDER BY stamp, id";
  Statement query(db, sql.c_str());
  query.bind(1, label);
  std::vector<Trial> trials;
  while (query.step()) trials.push_back(trialFrom(query));
  return trials;
}

std::map<std::string, std::vector<double>> readStiffnesses(sqlite3* db, const std::string& label) {
  Statement query(db, "SELECT label, stiffness FROM trials WHERE ?1 = '' OR label = ?1");
  query.bind(1, label);
  std::map<std::string, std::vector<double>> stiffnesses;
  while (query.step()) stiffnesses[query.columnText(0)].push_back(query.columnDouble(1));
  return stiffnesses;
}

// The combined values of a material, computed from its trials (see the header).
MaterialEntry combine(const MaterialRow& row, const std::vector<double>& stiffnesses,
                      const SafetyCostParameters& parameters) {
  MaterialEntry entry;
  entry.label = row.label;
  entry.trial_count = static_cast<std::uint32_t>(stiffnesses.size());
  entry.known = entry.trial_count > 0 || row.manual_cost.has_value();
  if (!entry.known) return entry;
  entry.first_update = row.first_update;
  entry.last_update = row.last_update;
  if (!stiffnesses.empty()) {
    entry.stiffness = safety::median(stiffnesses);
    entry.stiffness_spread = safety::robustSpread(stiffnesses);
  }
  entry.manual = row.manual_cost.has_value();
  entry.safety_cost = entry.manual ? *row.manual_cost : safety::safetyCost(entry.stiffness, parameters);
  return entry;
}

MaterialEntry readEntry(sqlite3* db, const std::string& label, const SafetyCostParameters& parameters) {
  const std::vector<MaterialRow> rows = readMaterials(db, label);
  if (rows.empty()) {
    MaterialEntry unknown;
    unknown.label = label;
    return unknown;
  }
  const auto stiffnesses = readStiffnesses(db, label);
  const auto found = stiffnesses.find(label);
  return combine(rows.front(), found != stiffnesses.end() ? found->second : std::vector<double>{}, parameters);
}

detail::DatabaseDump readDump(sqlite3* db, const std::string& label, const SafetyCostParameters& parameters) {
  detail::DatabaseDump dump;
  dump.exported_at = now();
  dump.parameters = parameters;
  std::map<std::string, std::vector<Trial>> trials_by_label;
  for (Trial& trial : readTrials(db, label)) trials_by_label[trial.label].push_back(std::move(trial));
  for (const MaterialRow& row : readMaterials(db, label)) {
    detail::MaterialRecord record;
    record.label = row.label;
    record.manual_cost = row.manual_cost;
    record.first_update = row.first_update;
    record.last_update = row.last_update;
    record.trials = std::move(trials_by_label[row.label]);
    std::vector<double> stiffnesses;
    for (const Trial& trial : record.trials) stiffnesses.push_back(trial.stiffness);
    record.combined = combine(row, stiffnesses, parameters);
    dump.materials.push_back(std::move(record));
  }
  return dump;
}

std::size_t trialCount(const detail::DatabaseDump& dump) {
  std::size_t count = 0;
  for (const auto& material : dump.materials) count += material.trials.size();
  return count;
}

// ---- writing (always inside a write transaction) ----

// Creates the material row or widens its update interval to include [first, last].
void touchMaterial(sqlite3* db, const std::string& label, double first, double last) {
  Statement upsert(db,
                   "INSERT INTO materials (label, manual_cost, first_update, last_update) VALUES (?1, NULL, ?2, ?3) "
                   "ON CONFLICT (label) DO UPDATE SET first_update = min(first_update, excluded.first_update), "
                   "last_update = max(last_update, excluded.last_update)");
  upsert.bind(1, label).bind(2, first).bind(3, last);
  upsert.run();
}

// One prepared INSERT, reused for every trial of an import.
Statement trialInsert(sqlite3* db) {
  const std::string sql = std::string("INSERT INTO trials (") + kTrialColumns +
                          ") VALUES (NULL, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)";
  return Statement(db, sql.c_str());
}

std::int64_t insertTrial(sqlite3* db, Statement& insert, const Trial& trial) {
  insert.reset();
  const auto& p = trial.foothold.position;
  const auto& q = trial.foothold.orientation;
  insert.bind(1, trial.stamp).bind(2, trial.label).bind(3, trial.foothold.frame_id);
  insert.bind(4, p.x()).bind(5, p.y()).bind(6, p.z());
  insert.bind(7, q.x()).bind(8, q.y()).bind(9, q.z()).bind(10, q.w());
  insert.bind(11, trial.delta_force).bind(12, trial.delta_position).bind(13, trial.stiffness);
  insert.bind(14, trial.safety_cost).bind(15, trial.source);
  insert.run();
  return sqlite3_last_insert_rowid(db);
}

// What makes two trials the same on import: label, stamp, dF and dP, compared exactly.
using TrialKey = std::tuple<std::string, double, double, double>;

TrialKey keyOf(const Trial& trial) {
  return {trial.label, trial.stamp, trial.delta_force, trial.delta_position};
}

// The keys of every stored trial, read once: one lookup per imported trial instead of a scan of
// its label's trials (importing 10^4 trials that are all present: 3.3 s -> 1.1 s, most of it YAML).
std::set<TrialKey> storedTrialKeys(sqlite3* db) {
  Statement query(db, "SELECT label, stamp, delta_force, delta_position FROM trials");
  std::set<TrialKey> keys;
  while (query.step()) {
    keys.emplace(query.columnText(0), query.columnDouble(1), query.columnDouble(2), query.columnDouble(3));
  }
  return keys;
}

std::string utcStamp(double seconds) {
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&time, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

// Writes `dump` to "<database>.backup-<UTC time>[-n].yaml", never replacing a file.
Outcome writeBackup(const std::string& database_path, const detail::DatabaseDump& dump, std::string* backup_path) {
  const std::string base = database_path + ".backup-" + utcStamp(dump.exported_at);
  const std::string text = detail::toYaml(dump);
  for (int attempt = 1; attempt <= 1000; ++attempt) {
    const std::string candidate = base + (attempt == 1 ? "" : "-" + std::to_string(attempt)) + ".yaml";
    bool exists = false;
    Outcome written = detail::writeTextFile(candidate, text, false, &exists);
    if (written) {
      *backup_path = candidate;
      return written;
    }
    if (!exists) return written;
  }
  return Outcome::error(OutcomeCode::kStorageError, "no free backup file name at '" + base + "*.yaml'");
}

}  // namespace

SafetyCostDatabase::SafetyCostDatabase(std::string path, SafetyCostParameters parameters,
                                       std::unique_ptr<Connection> connection)
    : path_(std::move(path)), parameters_(parameters), connection_(std::move(connection)) {}

SafetyCostDatabase::~SafetyCostDatabase() = default;

Outcome SafetyCostDatabase::open(const std::string& path, const SafetyCostParameters& parameters,
                                 std::unique_ptr<SafetyCostDatabase>* database) {
  if (database == nullptr) return invalid("no output database given");
  database->reset();
  const std::string problem = safety::validate(parameters);
  if (!problem.empty()) return invalid(problem);
  const std::string path_problem = detail::validatePath(path);
  if (!path_problem.empty()) return invalid("database " + path_problem);
  try {
    detail::OpenedDatabase opened = detail::openDatabaseFile(path);
    auto connection = std::make_unique<Connection>();
    connection->db = std::move(opened.db);
    connection->read_only = opened.read_only;
    database->reset(new SafetyCostDatabase(path, parameters, std::move(connection)));
    return Outcome::ok(opened.read_only ? "opened read-only: writes will fail" : "ok");
  } catch (const std::exception& error) {
    return Outcome::error(OutcomeCode::kStorageError, error.what());
  }
}

Outcome SafetyCostDatabase::recordTrial(Trial* trial, MaterialEntry* updated) {
  if (trial == nullptr) return invalid("no trial given");
  const std::string problem = safety::validateNewTrial(*trial);
  if (!problem.empty()) return invalid("trial rejected, nothing stored: " + problem);
  Trial stored = *trial;
  if (stored.stamp == 0.0) stored.stamp = now();
  if (stored.stiffness == 0.0) stored.stiffness = stored.delta_force / stored.delta_position;  // Eq. 5
  if (stored.source.empty()) stored.source = "ascertainment";
  try {
    stored.safety_cost = safety::safetyCost(stored.stiffness, parameters_);  // Eq. 6, parameters at record time
  } catch (const std::invalid_argument& error) {  // not reached: the ranges keep Eq. 6 finite
    return invalid(std::string("trial rejected, nothing stored: ") + error.what());
  }
  if (connection_->read_only) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path_ + "' is read-only; nothing stored");
  }
  MaterialEntry entry;
  const Outcome outcome = guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kWrite);
    touchMaterial(db, stored.label, stored.stamp, stored.stamp);
    Statement insert = trialInsert(db);
    stored.id = insertTrial(db, insert, stored);
    entry = readEntry(db, stored.label, parameters_);
    transaction.commit();
    return Outcome::ok();
  });
  if (!outcome) return outcome;
  *trial = stored;
  if (updated != nullptr) *updated = entry;
  return outcome;
}

Outcome SafetyCostDatabase::setCost(const std::string& label, double safety_cost, MaterialEntry* updated) {
  const std::string label_problem = safety::validateLabel(label);
  if (!label_problem.empty()) return invalid(label_problem + "; nothing stored");
  const std::string problem = safety::validateManualCost(safety_cost);
  if (!problem.empty()) return invalid("manual " + problem + "; nothing stored");
  if (connection_->read_only) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path_ + "' is read-only; nothing stored");
  }
  MaterialEntry entry;
  const Outcome outcome = guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kWrite);
    const double time = now();
    touchMaterial(db, label, time, time);
    Statement set(db, "UPDATE materials SET manual_cost = ?2 WHERE label = ?1");
    set.bind(1, label).bind(2, safety_cost);
    set.run();
    entry = readEntry(db, label, parameters_);
    transaction.commit();
    return Outcome::ok();
  });
  if (outcome && updated != nullptr) *updated = entry;
  return outcome;
}

Outcome SafetyCostDatabase::setStiffness(const std::string& label, double stiffness, MaterialEntry* updated) {
  const std::string problem = safety::validateManualStiffness(stiffness);
  if (!problem.empty()) return invalid(problem + "; nothing stored");
  constexpr double kManualPress = 1e-3;  // [m]: the manual trial reads as a 1 mm press
  Trial trial;
  trial.label = label;
  trial.delta_force = stiffness * kManualPress;
  trial.delta_position = kManualPress;
  trial.stiffness = stiffness;
  trial.source = "manual";
  return recordTrial(&trial, updated);
}

Outcome SafetyCostDatabase::get(const std::string& label, MaterialEntry* entry) const {
  if (entry == nullptr) return invalid("no output entry given");
  const std::string problem = safety::validateLabel(label);
  if (!problem.empty()) return invalid(problem);
  return guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kRead);
    *entry = readEntry(db, label, parameters_);
    transaction.commit();
    return Outcome::ok(entry->known ? "ok" : "label '" + label + "' is unknown");
  });
}

Outcome SafetyCostDatabase::list(std::vector<MaterialEntry>* entries) const {
  if (entries == nullptr) return invalid("no output list given");
  return guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kRead);
    const auto stiffnesses = readStiffnesses(db, "");
    std::vector<MaterialEntry> result;
    for (const MaterialRow& row : readMaterials(db, "")) {
      const auto found = stiffnesses.find(row.label);
      result.push_back(combine(row, found != stiffnesses.end() ? found->second : std::vector<double>{}, parameters_));
    }
    transaction.commit();
    *entries = std::move(result);
    return Outcome::ok();
  });
}

Outcome SafetyCostDatabase::trials(const std::string& label, std::vector<Trial>* trials) const {
  if (trials == nullptr) return invalid("no output list given");
  if (!label.empty()) {
    const std::string problem = safety::validateLabel(label);
    if (!problem.empty()) return invalid(problem);
  }
  return guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kRead);
    *trials = readTrials(db, label);
    transaction.commit();
    return Outcome::ok();
  });
}

Outcome SafetyCostDatabase::reset(bool confirm, const std::string& label, ResetReport* report) {
  if (report == nullptr) return invalid("no output report given");
  *report = ResetReport{};
  if (!label.empty()) {
    const std::string problem = safety::validateLabel(label);
    if (!problem.empty()) return invalid(problem + "; nothing deleted");
  }
  if (!confirm) {
    return Outcome::error(OutcomeCode::kConfirmationRequired, "reset needs confirm = true; nothing deleted");
  }
  if (connection_->read_only) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path_ + "' is read-only; nothing deleted");
  }
  ResetReport result;
  const Outcome outcome = guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    // The backup is written inside the write transaction, so it holds exactly what is deleted.
    Transaction transaction(db, Transaction::Kind::kWrite);
    const detail::DatabaseDump dump = readDump(db, label, parameters_);
    if (dump.materials.empty()) {
      if (!label.empty()) {
        return Outcome::error(OutcomeCode::kNotFound, "label '" + label + "' is not in the database; nothing deleted");
      }
      return Outcome::ok("the database is empty; nothing deleted");
    }
    const Outcome backup = writeBackup(path_, dump, &result.backup_path);
    if (!backup) return Outcome::error(backup.code, "backup failed, nothing deleted: " + backup.message);
    Statement delete_trials(db, "DELETE FROM trials WHERE ?1 = '' OR label = ?1");
    delete_trials.bind(1, label);
    delete_trials.run();
    result.trials_deleted = static_cast<std::uint32_t>(sqlite3_changes(db));
    Statement delete_materials(db, "DELETE FROM materials WHERE ?1 = '' OR label = ?1");
    delete_materials.bind(1, label);
    delete_materials.run();
    result.materials_deleted = static_cast<std::uint32_t>(sqlite3_changes(db));
    transaction.commit();
    return Outcome::ok("deleted; backup written to '" + result.backup_path + "'");
  });
  if (outcome) *report = result;
  return outcome;
}

Outcome SafetyCostDatabase::exportYaml(const std::string& path, bool overwrite, TransferReport* report) const {
  if (report == nullptr) return invalid("no output report given");
  *report = TransferReport{};
  const std::string path_problem = detail::validatePath(path);
  if (!path_problem.empty()) return invalid("export " + path_problem);
  detail::DatabaseDump dump;
  const Outcome read = guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kRead);
    dump = readDump(db, "", parameters_);
    transaction.commit();
    return Outcome::ok();
  });
  if (!read) return read;
  const Outcome written = detail::writeTextFile(path, detail::toYaml(dump), overwrite);
  if (!written) return written;
  report->materials = static_cast<std::uint32_t>(dump.materials.size());
  report->trials_added = static_cast<std::uint32_t>(trialCount(dump));
  return Outcome::ok("exported to '" + path + "'");
}

Outcome SafetyCostDatabase::importYaml(const std::string& path, TransferReport* report) {
  if (report == nullptr) return invalid("no output report given");
  *report = TransferReport{};
  const std::string path_problem = detail::validatePath(path);
  if (!path_problem.empty()) return invalid("import " + path_problem);
  std::string text;
  const Outcome read = detail::readTextFile(path, &text);
  if (!read) return read;
  detail::DatabaseDump dump;
  const Outcome parsed = detail::fromYaml(text, path, &dump);  // the whole file is checked first
  if (!parsed) return parsed;
  if (connection_->read_only) {
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path_ + "' is read-only; nothing imported");
  }
  TransferReport result;
  const Outcome outcome = guarded(path_, [&] {
    sqlite3* db = connection_->db.get();
    Transaction transaction(db, Transaction::Kind::kWrite);
    std::set<TrialKey> present = storedTrialKeys(db);
    Statement insert = trialInsert(db);
    for (const detail::MaterialRecord& material : dump.materials) {
      touchMaterial(db, material.label, material.first_update, material.last_update);
      if (material.manual_cost) {
        Statement set(db, "UPDATE materials SET manual_cost = ?2 WHERE label = ?1 AND manual_cost IS NULL");
        set.bind(1, material.label).bind(2, *material.manual_cost);
        set.run();
      }
      for (const Trial& trial : material.trials) {
        if (!present.insert(keyOf(trial)).second) {
          ++result.trials_skipped;  // stored before, or earlier in this file
        } else {
          insertTrial(db, insert, trial);
          ++result.trials_added;
        }
      }
      ++result.materials;
    }
    transaction.commit();
    return Outcome::ok();
  });
  if (!outcome) return outcome;
  *report = result;
  return Outcome::ok("imported " + std::to_string(result.trials_added) + " trials (" +
                     std::to_string(result.trials_skipped) + " already present) from '" + path + "'");
}

Outcome SafetyCostDatabase::integrityCheck() const {
  return guarded(path_, [&] {
    std::string answer;
    Statement check(connection_->db.get(), "PRAGMA integrity_check");
    while (check.step()) answer += (answer.empty() ? "" : "; ") + check.columnText(0);
    if (answer == "ok") return Outcome::ok("ok");
    return Outcome::error(OutcomeCode::kStorageError, "database '" + path_ + "': integrity_check: " + answer);
  });
}

}  // namespace safe_locomotion::safety_storage
