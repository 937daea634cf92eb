// The safety-cost database: Table IV through the database, robust combination of trials, bad input,
// files that are not ours, read-only files, reset with backup, YAML export/import.
#include "safe_locomotion/safety/robust_statistics.hpp"
#include "safe_locomotion/safety_storage/safety_cost_database.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace safe_locomotion::safety_storage;
using safe_locomotion::safety::kMadToSigma;
using safe_locomotion::safety::safetyCost;

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// A fresh directory under /tmp, removed (with write permission restored) at the end of the test.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/test_safety_cost_database_XXXXXX";
    if (mkdtemp(name) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = name;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
    for (const auto& entry : fs::directory_iterator(path_, ignored)) {
      fs::permissions(entry.path(), fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::add, ignored);
    }
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string bytesOf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream content;
  content << file.rdbuf();
  return content.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
}

std::unique_ptr<SafetyCostDatabase> openOrFail(const std::string& path, const SafetyCostParameters& parameters = {}) {
  std::unique_ptr<SafetyCostDatabase> database;
  const Outcome outcome = SafetyCostDatabase::open(path, parameters, &database);
  EXPECT_TRUE(outcome.isOk()) << path << ": " << outcome.message;
  return database;
}

Trial press(const std::string& label, double delta_force, double delta_position, double stiffness = 0.0) {
  Trial trial;
  trial.label = label;
  trial.foothold.frame_id = "map";
  trial.foothold.position = Eigen::Vector3d(1.0, 0.5, 0.02);
  trial.delta_force = delta_force;
  trial.delta_position = delta_position;
  trial.stiffness = stiffness;
  return trial;
}

void record(SafetyCostDatabase& database, Trial trial) {
  const Outcome outcome = database.recordTrial(&trial);
  ASSERT_TRUE(outcome.isOk()) << trial.label << ": " << outcome.message;
}

// A trial of stiffness k [N/m] as a 1 mm press.
void recordStiffness(SafetyCostDatabase& database, const std::string& label, double k) {
  record(database, press(label, k * 1e-3, 1e-3));
}

std::vector<MaterialEntry> listOf(const SafetyCostDatabase& database) {
  std::vector<MaterialEntry> entries;
  const Outcome outcome = database.list(&entries);
  EXPECT_TRUE(outcome.isOk()) << outcome.message;
  return entries;
}

std::size_t trialCount(const SafetyCostDatabase& database) {
  std::vector<Trial> trials;
  const Outcome outcome = database.trials("", &trials);
  EXPECT_TRUE(outcome.isOk()) << outcome.message;
  return trials.size();
}

void expectSameEntries(const std::vector<MaterialEntry>& actual, const std::vector<MaterialEntry>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const MaterialEntry& a = actual[i];
    const MaterialEntry& e = expected[i];
    EXPECT_EQ(a.label, e.label) << i;
    EXPECT_EQ(a.known, e.known) << e.label;
    EXPECT_EQ(a.safety_cost, e.safety_cost) << e.label;
    EXPECT_EQ(a.stiffness, e.stiffness) << e.label;
    EXPECT_EQ(a.stiffness_spread, e.stiffness_spread) << e.label;
    EXPECT_EQ(a.trial_count, e.trial_count) << e.label;
    EXPECT_EQ(a.manual, e.manual) << e.label;
    EXPECT_EQ(a.first_update, e.first_update) << e.label;
    EXPECT_EQ(a.last_update, e.last_update) << e.label;
  }
}

// Everything of a trial except its row id, which a re-import assigns anew.
void expectSameTrials(const std::vector<Trial>& actual, const std::vector<Trial>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const Trial& a = actual[i];
    const Trial& e = expected[i];
    EXPECT_EQ(a.label, e.label) << i;
    EXPECT_EQ(a.stamp, e.stamp) << i;
    EXPECT_EQ(a.foothold.frame_id, e.foothold.frame_id) << i;
    EXPECT_EQ(a.foothold.position, e.foothold.position) << i;
    EXPECT_EQ(a.foothold.orientation.coeffs(), e.foothold.orientation.coeffs()) << i;
    EXPECT_EQ(a.delta_force, e.delta_force) << i;
    EXPECT_EQ(a.delta_position, e.delta_position) << i;
    EXPECT_EQ(a.stiffness, e.stiffness) << i;
    EXPECT_EQ(a.safety_cost, e.safety_cost) << i;
    EXPECT_EQ(a.source, e.source) << i;
  }
}

// Raw SQLite access, to look at the file as another program would.
std::string sqlText(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string result = "<error>";
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      const auto* text = sqlite3_column_text(statement, 0);
      result = text != nullptr ? reinterpret_cast<const char*>(text) : "";
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return result;
}

void sqlExecute(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error != nullptr ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << sql << ": " << message;
}

std::vector<fs::path> backupsIn(const fs::path& directory) {
  std::vector<fs::path> backups;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().filename().string().find(".backup-") != std::string::npos) backups.push_back(entry.path());
  }
  return backups;
}

// A database with three materials: sponge (two presses), metal_frame (Table IV), concrete (manual cost).
void populate(SafetyCostDatabase& database) {
  record(database, press("sponge", 18.1, 2.24e-3));
  record(database, press("sponge", 17.5, 2.30e-3));
  record(database, press("metal_frame", 107.0, 3.82e-3, 2.81e4));
  Outcome outcome = database.setCost("concrete", 0.0);
  ASSERT_TRUE(outcome.isOk()) << outcome.message;
}

}  // namespace

// ---- the paper's numbers ----

TEST(SafetyCostDatabase, TableIvThroughTheDatabase) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  Trial sponge = press("sponge", 18.1, 2.24e-3);
  MaterialEntry updated;
  ASSERT_TRUE(database->recordTrial(&sponge, &updated).isOk());
  EXPECT_GT(sponge.id, 0);
  EXPECT_GT(sponge.stamp, 1.6e9);  // filled with the wall time
  EXPECT_EQ(sponge.source, "ascertainment");
  EXPECT_NEAR(sponge.stiffness, 8.08e3, 5.0);  // Eq. 5, Table IV rounding
  EXPECT_NEAR(sponge.safety_cost, 8.59, 0.01);
  EXPECT_EQ(updated.label, "sponge");
  EXPECT_EQ(updated.trial_count, 1u);
  record(*database, press("metal_frame", 107.0, 3.82e-3, 2.81e4));

  const auto entries = listOf(*database);
  ASSERT_EQ(entries.size(), 2u);
  const struct {
    const char* label;
    double stiffness;
    double safety_cost;
  } table_iv[] = {{"metal_frame", 2.81e4, 2.35}, {"sponge", 8.08e3, 8.59}};  // sorted by label
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(entries[i].label, table_iv[i].label);
    EXPECT_TRUE(entries[i].known) << table_iv[i].label;
    EXPECT_FALSE(entries[i].manual) << table_iv[i].label;
    EXPECT_EQ(entries[i].trial_count, 1u) << table_iv[i].label;
    EXPECT_NEAR(entries[i].stiffness, table_iv[i].stiffness, 5.0) << table_iv[i].label;
    EXPECT_NEAR(entries[i].safety_cost, table_iv[i].safety_cost, 0.01) << table_iv[i].label;
    EXPECT_EQ(entries[i].stiffness_spread, 0.0) << table_iv[i].label;
    EXPECT_GT(entries[i].first_update, 0.0) << table_iv[i].label;
    EXPECT_LE(entries[i].first_update, entries[i].last_update) << table_iv[i].label;
  }
}

TEST(SafetyCostDatabase, UnknownIsDistinctFromCostZero) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  MaterialEntry entry;
  ASSERT_TRUE(database->get("asphalt", &entry).isOk());
  EXPECT_FALSE(entry.known);
  EXPECT_EQ(entry.label, "asphalt");
  EXPECT_EQ(entry.trial_count, 0u);

  record(*database, press("steel", 100.0, 1e-3));  // k = 1e5 > k_off: measured, cost 0
  ASSERT_TRUE(database->setCost("concrete", 0.0).isOk());
  for (const char* label : {"steel", "concrete"}) {
    ASSERT_TRUE(database->get(label, &entry).isOk()) << label;
    EXPECT_TRUE(entry.known) << label;
    EXPECT_EQ(entry.safety_cost, 0.0) << label;
  }
  EXPECT_TRUE(database->get("concrete", &entry).isOk());
  EXPECT_TRUE(entry.manual);
  EXPECT_EQ(entry.trial_count, 0u);
  EXPECT_EQ(listOf(*database).size(), 2u);  // the unknown label was not stored by asking
}

TEST(SafetyCostDatabase, MedianOfTrialsResistsAnOutlier) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  for (double k : {1e4, 9e4, 1.1e4}) recordStiffness(*database, "grass", k);
  MaterialEntry entry;
  ASSERT_TRUE(database->get("grass", &entry).isOk());
  EXPECT_EQ(entry.trial_count, 3u);
  EXPECT_NEAR(entry.stiffness, 1.1e4, 1e-6);
  EXPECT_NEAR(entry.stiffness_spread, kMadToSigma * 1e3, 1e-6);
  EXPECT_NEAR(entry.safety_cost, safetyCost(1.1e4), 1e-9);  // the mean 3.7e4 would give about 1.0
  EXPECT_GT(entry.safety_cost, 7.0);
}

TEST(SafetyCostDatabase, CostIsComputedOnReadWithCurrentParameters) {
  TempDir dir;
  const std::string path = dir.file("costs.db");
  {
    auto database = openOrFail(path);
    ASSERT_TRUE(database);
    record(*database, press("sponge", 18.1, 2.24e-3));
  }
  SafetyCostParameters doubled;
  doubled.weight = 10.0;
  auto database = openOrFail(path, doubled);
  ASSERT_TRUE(database);
  MaterialEntry entry;
  ASSERT_TRUE(database->get("sponge", &entry).isOk());
  EXPECT_NEAR(entry.safety_cost, 2.0 * 8.59, 0.02);
  std::vector<Trial> trials;
  ASSERT_TRUE(database->trials("sponge", &trials).isOk());
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_NEAR(trials[0].safety_cost, 8.59, 0.01);  // as recorded, with w = 5
}

TEST(SafetyCostDatabase, ManualCostOverridesUntilReset) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  record(*database, press("sponge", 18.1, 2.24e-3));
  MaterialEntry entry;
  ASSERT_TRUE(database->setCost("sponge", 3.0, &entry).isOk());
  EXPECT_TRUE(entry.manual);
  EXPECT_EQ(entry.safety_cost, 3.0);
  EXPECT_EQ(entry.trial_count, 1u);
  record(*database, press("sponge", 18.0, 2.2e-3));
  ASSERT_TRUE(database->get("sponge", &entry).isOk());
  EXPECT_EQ(entry.safety_cost, 3.0);
  EXPECT_EQ(entry.trial_count, 2u);
  ResetReport report;
  ASSERT_TRUE(database->reset(true, "sponge", &report).isOk());
  record(*database, press("sponge", 18.1, 2.24e-3));
  ASSERT_TRUE(database->get("sponge", &entry).isOk());
  EXPECT_FALSE(entry.manual);
  EXPECT_NEAR(entry.safety_cost, 8.59, 0.01);
}

TEST(SafetyCostDatabase, ManualStiffnessIsAManualTrial) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  MaterialEntry entry;
  ASSERT_TRUE(database->setStiffness("metal_frame", 2.81e4, &entry).isOk());
  EXPECT_FALSE(entry.manual);
  EXPECT_NEAR(entry.safety_cost, 2.35, 0.01);
  std::vector<Trial> trials;
  ASSERT_TRUE(database->trials("metal_frame", &trials).isOk());
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].source, "manual");
  EXPECT_EQ(trials[0].stiffness, 2.81e4);
  EXPECT_DOUBLE_EQ(trials[0].delta_position, 1e-3);
  EXPECT_DOUBLE_EQ(trials[0].delta_force, 28.1);
}

TEST(SafetyCostDatabase, PersistsAcrossReopen) {
  TempDir dir;
  const std::string path = dir.file("costs.db");
  std::vector<MaterialEntry> before;
  std::vector<Trial> trials_before;
  {
    auto database = openOrFail(path);
    ASSERT_TRUE(database);
    populate(*database);
    before = listOf(*database);
    ASSERT_TRUE(database->trials("", &trials_before).isOk());
  }
  auto database = openOrFail(path);
  ASSERT_TRUE(database);
  expectSameEntries(listOf(*database), before);
  std::vector<Trial> trials_after;
  ASSERT_TRUE(database->trials("", &trials_after).isOk());
  expectSameTrials(trials_after, trials_before);
  EXPECT_EQ(trials_after.front().id, trials_before.front().id);
}

// ---- bad input ----

TEST(SafetyCostDatabase, RejectsBadTrialsAndStoresNothing) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  record(*database, press("sponge", 18.1, 2.24e-3));
  const auto before = listOf(*database);
  const struct {
    const char* name;
    std::function<void(Trial&)> spoil;
  } cases[] = {
      {"empty label", [](Trial& t) { t.label.clear(); }},
      {"NaN dF", [](Trial& t) { t.delta_force = kNan; }},
      {"Inf dF", [](Trial& t) { t.delta_force = kInf; }},
      {"negative dF", [](Trial& t) { t.delta_force = -18.1; }},
      {"zero dF", [](Trial& t) { t.delta_force = 0.0; }},
      {"NaN dP", [](Trial& t) { t.delta_position = kNan; }},
      {"Inf dP", [](Trial& t) { t.delta_position = kInf; }},
      {"negative dP", [](Trial& t) { t.delta_position = -2.24e-3; }},
      {"zero dP", [](Trial& t) { t.delta_position = 0.0; }},
      {"NaN stiffness", [](Trial& t) { t.stiffness = kNan; }},
      {"Inf stiffness", [](Trial& t) { t.stiffness = kInf; }},
      {"negative stiffness", [](Trial& t) { t.stiffness = -8.08e3; }},
      {"stiffness 3 % above dF/dP", [](Trial& t) { t.stiffness = 1.03 * t.delta_force / t.delta_position; }},
      {"stiffness 3 % below dF/dP", [](Trial& t) { t.stiffness = 0.97 * t.delta_force / t.delta_position; }},
      {"zero quaternion", [](Trial& t) { t.foothold.orientation = Eigen::Quaterniond(0, 0, 0, 0); }},
      {"quaternion of norm 2", [](Trial& t) { t.foothold.orientation = Eigen::Quaterniond(2, 0, 0, 0); }},
      {"NaN quaternion", [](Trial& t) { t.foothold.orientation = Eigen::Quaterniond(kNan, 0, 0, 0); }},
      {"NaN position", [](Trial& t) { t.foothold.position.x() = kNan; }},
      {"negative stamp", [](Trial& t) { t.stamp = -1.0; }},
      // Hostile values that used to get through: c_s = inf stored and published, an exception
      // instead of a status, a raw SQL error, an embedded NUL stored.
      {"denormal dF over 1 m", [](Trial& t) { t.delta_force = 1e-320; t.delta_position = 1.0; }},
      {"1e308 N over 1e-308 m", [](Trial& t) { t.delta_force = 1e308; t.delta_position = 1e-308; }},
      {"label starting with NUL", [](Trial& t) { t.label = std::string("\0sponge", 7); }},
      {"label with an embedded NUL", [](Trial& t) { t.label = std::string("spo\0nge", 7); }},
      {"label of 10^5 bytes", [](Trial& t) { t.label = std::string(100000, 'x'); }},
      {"position 1e300 m", [](Trial& t) { t.foothold.position.z() = 1e300; }},
      {"frame with a NUL", [](Trial& t) { t.foothold.frame_id = std::string("map\0odom", 8); }},
  };
  for (const auto& c : cases) {
    Trial trial = press("sponge", 18.1, 2.24e-3);
    c.spoil(trial);
    const Outcome outcome = database->recordTrial(&trial);
    EXPECT_EQ(outcome.code, OutcomeCode::kInvalidArgument) << c.name << ": " << outcome.message;
    EXPECT_FALSE(outcome.message.empty()) << c.name;
    EXPECT_EQ(trial.id, 0) << c.name;
  }
  const struct {
    const char* name;
    std::function<Outcome()> call;
  } setters[] = {
      {"negative manual cost", [&] { return database->setCost("sponge", -1.0); }},
      {"NaN manual cost", [&] { return database->setCost("sponge", kNan); }},
      {"Inf manual cost", [&] { return database->setCost("sponge", kInf); }},
      {"manual cost, empty label", [&] { return database->setCost("", 1.0); }},
      {"NaN manual stiffness", [&] { return database->setStiffness("sponge", kNan); }},
      {"negative manual stiffness", [&] { return database->setStiffness("sponge", -5.0); }},
      {"zero manual stiffness", [&] { return database->setStiffness("sponge", 0.0); }},
      {"manual stiffness, empty label", [&] { return database->setStiffness("", 1e4); }},
      {"manual cost 1e300", [&] { return database->setCost("sponge", 1e300); }},
      {"manual cost, label starting with NUL", [&] { return database->setCost(std::string("\0a", 2), 1.0); }},
      {"manual stiffness 1e300", [&] { return database->setStiffness("sponge", 1e300); }},
      {"manual stiffness denormal", [&] { return database->setStiffness("sponge", 1e-320); }},
      {"get, label starting with NUL", [&] { MaterialEntry e; return database->get(std::string("\0sponge", 7), &e); }},
      {"trials, label with a NUL", [&] { std::vector<Trial> t; return database->trials(std::string("sponge\0", 7), &t); }},
      {"reset, label starting with NUL", [&] { ResetReport r; return database->reset(true, std::string("\0sponge", 7), &r); }},
      {"reset, label of 10^5 bytes", [&] { ResetReport r; return database->reset(true, std::string(100000, 's'), &r); }},
  };
  for (const auto& s : setters) {
    const Outcome outcome = s.call();
    EXPECT_EQ(outcome.code, OutcomeCode::kInvalidArgument) << s.name << ": " << outcome.message;
  }
  EXPECT_EQ(trialCount(*database), 1u);
  expectSameEntries(listOf(*database), before);
}

TEST(SafetyCostDatabase, AcceptsStiffnessWithinTwoPercent) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  for (double factor : {0.981, 1.0, 1.019}) {
    Trial trial = press("sponge", 18.1, 2.24e-3, factor * 18.1 / 2.24e-3);
    const Outcome outcome = database->recordTrial(&trial);
    EXPECT_TRUE(outcome.isOk()) << factor << ": " << outcome.message;
    EXPECT_EQ(trial.stiffness, factor * 18.1 / 2.24e-3) << factor;  // the given value is kept
  }
  EXPECT_EQ(trialCount(*database), 3u);
}

TEST(SafetyCostDatabase, RejectsInvalidParametersAndPaths) {
  TempDir dir;
  std::unique_ptr<SafetyCostDatabase> database;
  SafetyCostParameters bad;
  bad.weight = -5.0;
  EXPECT_EQ(SafetyCostDatabase::open(dir.file("costs.db"), bad, &database).code, OutcomeCode::kInvalidArgument);
  EXPECT_FALSE(fs::exists(dir.file("costs.db")));
  EXPECT_EQ(SafetyCostDatabase::open("", {}, &database).code, OutcomeCode::kInvalidArgument);
  EXPECT_FALSE(database);
}

TEST(SafetyCostDatabase, MissingDirectoryIsAStorageErrorAndNotCreated) {
  TempDir dir;
  const std::string missing = dir.file("no_such_dir");
  std::unique_ptr<SafetyCostDatabase> database;
  const Outcome outcome = SafetyCostDatabase::open(missing + "/costs.db", {}, &database);
  EXPECT_EQ(outcome.code, OutcomeCode::kStorageError);
  EXPECT_NE(outcome.message.find(missing), std::string::npos) << outcome.message;
  EXPECT_FALSE(database);
  EXPECT_FALSE(fs::exists(missing));
}

// ---- files that are not ours ----

TEST(SafetyCostDatabase, RefusesFilesThatAreNotOursAndLeavesThemUntouched) {
  TempDir dir;
  // Our own database, made newer than this build.
  const std::string newer = dir.file("newer.db");
  {
    auto database = openOrFail(newer);
    ASSERT_TRUE(database);
    record(*database, press("sponge", 18.1, 2.24e-3));
  }
  sqlExecute(newer, "PRAGMA user_version = 2");
  // Our own database with damaged pages after the first.
  const std::string corrupt = dir.file("corrupt.db");
  {
    auto database = openOrFail(corrupt);
    ASSERT_TRUE(database);
    for (int i = 0; i < 50; ++i) recordStiffness(*database, "label_" + std::to_string(i), 1e3 + i);
  }
  std::string damaged = bytesOf(corrupt);
  ASSERT_GT(damaged.size(), 3u * 4096u);
  for (std::size_t i = 4096; i < 3u * 4096u; ++i) damaged[i] = static_cast<char>(0x5A);
  writeText(corrupt, damaged);
  const std::string truncated = dir.file("truncated.db");
  {
    auto database = openOrFail(truncated);
    ASSERT_TRUE(database);
    for (int i = 0; i < 200; ++i) recordStiffness(*database, "label_" + std::to_string(i), 1e3 + i);
  }
  const std::string whole = bytesOf(truncated);
  writeText(truncated, whole.substr(0, whole.size() / 2));
  // Other files.
  const std::string text = dir.file("notes.db");
  writeText(text, "this is a text file, not a database\n");
  const std::string binary = dir.file("random.db");
  writeText(binary, std::string(8192, '\x7f'));
  const std::string foreign = dir.file("foreign.db");
  sqlExecute(foreign, "CREATE TABLE customers (id INTEGER PRIMARY KEY, name TEXT); INSERT INTO customers VALUES (1, 'a')");
  const std::string foreign_versioned = dir.file("foreign_versioned.db");
  sqlExecute(foreign_versioned,
             "CREATE TABLE materials (name TEXT); CREATE TABLE trials (x REAL); PRAGMA user_version = 1");

  for (const std::string& path : {newer, corrupt, truncated, text, binary, foreign, foreign_versioned}) {
    const std::string before = bytesOf(path);
    std::unique_ptr<SafetyCostDatabase> database;
    const Outcome outcome = SafetyCostDatabase::open(path, {}, &database);
    EXPECT_EQ(outcome.code, OutcomeCode::kStorageError) << path << ": " << outcome.message;
    EXPECT_NE(outcome.message.find(path), std::string::npos) << outcome.message;
    EXPECT_FALSE(database) << path;
    EXPECT_EQ(bytesOf(path), before) << path << " was modified";
    EXPECT_FALSE(fs::exists(path + "-wal") || fs::exists(path + "-shm")) << path << " got companion files";
  }
  EXPECT_EQ(sqlText(foreign, "SELECT name FROM customers"), "a");
  EXPECT_EQ(sqlText(newer, "PRAGMA user_version"), "2");
}

TEST(SafetyCostDatabase, NewAndEmptyFilesGetTheCurrentSchemaInWalMode) {
  TempDir dir;
  const std::string created = dir.file("created.db");
  const std::string empty = dir.file("empty.db");
  writeText(empty, "");
  for (const std::string& path : {created, empty}) {
    auto database = openOrFail(path);
    ASSERT_TRUE(database) << path;
    record(*database, press("sponge", 18.1, 2.24e-3));
    EXPECT_EQ(sqlText(path, "PRAGMA user_version"), std::to_string(SafetyCostDatabase::kSchemaVersion)) << path;
    EXPECT_EQ(sqlText(path, "PRAGMA journal_mode"), "wal") << path;
    EXPECT_EQ(sqlText(path, "SELECT count(*) FROM sqlite_master WHERE name IN ('materials', 'trials', "
                            "'trials_by_label')"),
              "3")
        << path;
    const Outcome check = database->integrityCheck();
    EXPECT_TRUE(check.isOk()) << check.message;
    EXPECT_EQ(check.message, "ok");
  }
}

// ---- read-only files ----

TEST(SafetyCostDatabase, ReadOnlyFileAndDirectoryReadButRefuseWrites) {
  for (const bool lock_directory : {false, true}) {
    TempDir dir;
    const std::string path = dir.file("costs.db");
    std::vector<MaterialEntry> before;
    {
      auto database = openOrFail(path);
      ASSERT_TRUE(database);
      populate(*database);
      before = listOf(*database);
    }
    const std::string export_path = dir.file("export.yaml");
    {
      auto database = openOrFail(path);
      ASSERT_TRUE(database);
      TransferReport report;
      ASSERT_TRUE(database->exportYaml(export_path, false, &report).isOk());
    }
    const std::string bytes = bytesOf(path);
    ASSERT_EQ(chmod(path.c_str(), 0444), 0);
    if (lock_directory) {
      ASSERT_EQ(chmod(dir.path().c_str(), 0555), 0);
    }
    const char* what = lock_directory ? "read-only directory" : "read-only file";

    auto database = openOrFail(path);
    ASSERT_TRUE(database) << what;
    expectSameEntries(listOf(*database), before);
    // An immutable snapshot: nothing is created beside the file, not even by root.
    EXPECT_FALSE(fs::exists(path + "-wal")) << what;
    EXPECT_FALSE(fs::exists(path + "-shm")) << what;
    MaterialEntry entry;
    EXPECT_TRUE(database->get("sponge", &entry).isOk()) << what;
    EXPECT_TRUE(entry.known) << what;
    Trial trial = press("sponge", 18.1, 2.24e-3);
    ResetReport reset;
    TransferReport transfer;
    const Outcome writes[] = {database->recordTrial(&trial), database->setCost("sponge", 1.0),
                              database->setStiffness("grass", 1e4), database->reset(true, "", &reset),
                              database->importYaml(export_path, &transfer)};
    for (const Outcome& outcome : writes) {
      EXPECT_EQ(outcome.code, OutcomeCode::kStorageError) << what << ": " << outcome.message;
    }
    EXPECT_EQ(trial.id, 0) << what;
    expectSameEntries(listOf(*database), before);
    database.reset();
    EXPECT_EQ(bytesOf(path), bytes) << what;
    EXPECT_TRUE(backupsIn(dir.path()).empty()) << what;
    EXPECT_FALSE(fs::exists(path + "-wal")) << what;
    EXPECT_FALSE(fs::exists(path + "-shm")) << what;
  }
}

// ---- reset ----

TEST(SafetyCostDatabase, ResetWithoutConfirmationChangesNothing) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  populate(*database);
  const auto before = listOf(*database);
  for (const char* label : {"", "sponge"}) {
    ResetReport report;
    const Outcome outcome = database->reset(false, label, &report);
    EXPECT_EQ(outcome.code, OutcomeCode::kConfirmationRequired) << "'" << label << "'";
    EXPECT_EQ(report.materials_deleted, 0u);
    EXPECT_TRUE(report.backup_path.empty());
  }
  expectSameEntries(listOf(*database), before);
  EXPECT_EQ(trialCount(*database), 3u);
  EXPECT_TRUE(backupsIn(dir.path()).empty());
}

TEST(SafetyCostDatabase, ResetWritesABackupThatRestoresTheDatabase) {
  TempDir dir;
  const std::string path = dir.file("costs.db");
  auto database = openOrFail(path);
  ASSERT_TRUE(database);
  populate(*database);
  const auto before = listOf(*database);
  std::vector<Trial> trials_before;
  ASSERT_TRUE(database->trials("", &trials_before).isOk());

  ResetReport report;
  const Outcome outcome = database->reset(true, "", &report);
  ASSERT_TRUE(outcome.isOk()) << outcome.message;
  EXPECT_EQ(report.materials_deleted, 3u);
  EXPECT_EQ(report.trials_deleted, 3u);
  EXPECT_EQ(report.backup_path.rfind(path + ".backup-", 0), 0u) << report.backup_path;
  EXPECT_TRUE(fs::exists(report.backup_path));
  EXPECT_TRUE(listOf(*database).empty());
  MaterialEntry entry;
  ASSERT_TRUE(database->get("concrete", &entry).isOk());
  EXPECT_FALSE(entry.known);

  TransferReport transfer;
  const Outcome restored = database->importYaml(report.backup_path, &transfer);
  ASSERT_TRUE(restored.isOk()) << restored.message;
  EXPECT_EQ(transfer.trials_added, 3u);
  expectSameEntries(listOf(*database), before);
  std::vector<Trial> trials_after;
  ASSERT_TRUE(database->trials("", &trials_after).isOk());
  expectSameTrials(trials_after, trials_before);

  // A second reset within the same second gets its own backup file.
  ResetReport second;
  ASSERT_TRUE(database->reset(true, "", &second).isOk());
  EXPECT_NE(second.backup_path, report.backup_path);
  EXPECT_EQ(backupsIn(dir.path()).size(), 2u);
  ResetReport nothing;
  EXPECT_TRUE(database->reset(true, "", &nothing).isOk());
  EXPECT_TRUE(nothing.backup_path.empty());
  EXPECT_EQ(backupsIn(dir.path()).size(), 2u);
}

TEST(SafetyCostDatabase, ResetOfOneLabelKeepsTheOthers) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  populate(*database);
  ResetReport report;
  ASSERT_TRUE(database->reset(true, "sponge", &report).isOk());
  EXPECT_EQ(report.materials_deleted, 1u);
  EXPECT_EQ(report.trials_deleted, 2u);
  const auto entries = listOf(*database);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].label, "concrete");
  EXPECT_EQ(entries[1].label, "metal_frame");
  EXPECT_EQ(database->reset(true, "sponge", &report).code, OutcomeCode::kNotFound);
  EXPECT_EQ(listOf(*database).size(), 2u);
}

// ---- export and import ----

TEST(SafetyCostDatabase, ExportImportRoundTripIntoAnEmptyDatabase) {
  TempDir dir;
  auto source = openOrFail(dir.file("robot_a.db"));
  ASSERT_TRUE(source);
  populate(*source);
  Trial odd = press("grass", 30.0, 5e-3);
  odd.foothold.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  odd.foothold.frame_id = "odom";
  odd.source = "simulation";
  ASSERT_TRUE(source->recordTrial(&odd).isOk());
  const std::string export_path = dir.file("shared.yaml");
  TransferReport exported;
  ASSERT_TRUE(source->exportYaml(export_path, false, &exported).isOk());
  EXPECT_EQ(exported.materials, 4u);
  EXPECT_EQ(exported.trials_added, 4u);

  auto target = openOrFail(dir.file("robot_b.db"));
  ASSERT_TRUE(target);
  TransferReport imported;
  const Outcome outcome = target->importYaml(export_path, &imported);
  ASSERT_TRUE(outcome.isOk()) << outcome.message;
  EXPECT_EQ(imported.trials_added, 4u);
  EXPECT_EQ(imported.trials_skipped, 0u);
  expectSameEntries(listOf(*target), listOf(*source));
  std::vector<Trial> a, b;
  ASSERT_TRUE(source->trials("", &a).isOk());
  ASSERT_TRUE(target->trials("", &b).isOk());
  expectSameTrials(b, a);

  // The same file again: every trial is a duplicate.
  ASSERT_TRUE(target->importYaml(export_path, &imported).isOk());
  EXPECT_EQ(imported.trials_added, 0u);
  EXPECT_EQ(imported.trials_skipped, 4u);
  EXPECT_EQ(trialCount(*target), 4u);
}

TEST(SafetyCostDatabase, ExportKeepsAnExistingFileUnlessOverwriting) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  populate(*database);
  const std::string path = dir.file("existing.yaml");
  writeText(path, "precious\n");
  TransferReport report;
  const Outcome refused = database->exportYaml(path, false, &report);
  EXPECT_EQ(refused.code, OutcomeCode::kStorageError) << refused.message;
  EXPECT_EQ(bytesOf(path), "precious\n");
  const Outcome replaced = database->exportYaml(path, true, &report);
  ASSERT_TRUE(replaced.isOk()) << replaced.message;
  EXPECT_NE(bytesOf(path).find("metal_frame"), std::string::npos);
  EXPECT_EQ(database->exportYaml(dir.file("no_such_dir/x.yaml"), false, &report).code, OutcomeCode::kStorageError);
}

namespace {

fs::perms permissionsOf(const std::string& path) { return fs::status(path).permissions(); }

std::size_t entriesIn(const fs::path& directory) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(directory), fs::directory_iterator()));
}

}  // namespace

TEST(SafetyCostDatabase, ExportHonoursModeBitsWhoeverRunsIt) {
  // The test runs as root in CI containers: root could write these, the export must not.
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  populate(*database);
  TransferReport report;

  const std::string read_only = dir.file("read_only.yaml");
  writeText(read_only, "precious\n");
  ASSERT_EQ(chmod(read_only.c_str(), 0444), 0);
  const Outcome refused = database->exportYaml(read_only, true, &report);
  EXPECT_EQ(refused.code, OutcomeCode::kStorageError) << refused.message;
  EXPECT_NE(refused.message.find("read-only"), std::string::npos) << refused.message;
  EXPECT_EQ(bytesOf(read_only), "precious\n");
  EXPECT_EQ(permissionsOf(read_only) & fs::perms::all, fs::perms(0444));

  const fs::path locked = dir.path() / "locked";
  fs::create_directory(locked);
  ASSERT_EQ(chmod(locked.c_str(), 0555), 0);
  const Outcome into_locked = database->exportYaml((locked / "export.yaml").string(), false, &report);
  EXPECT_EQ(into_locked.code, OutcomeCode::kStorageError) << into_locked.message;
  EXPECT_EQ(entriesIn(locked), 0u) << "not even a temporary file";
  chmod(locked.c_str(), 0755);
}

TEST(SafetyCostDatabase, ExportAndImportRefuseSpecialFilesAndBadPaths) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  populate(*database);
  const auto before = listOf(*database);
  TransferReport report;

  // rename() over /dev/null would replace the device node itself.
  for (const bool overwrite : {false, true}) {
    const Outcome dev_null = database->exportYaml("/dev/null", overwrite, &report);
    EXPECT_EQ(dev_null.code, OutcomeCode::kStorageError) << dev_null.message;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    const Outcome directory = database->exportYaml(dir.path().string(), overwrite, &report);
    EXPECT_EQ(directory.code, OutcomeCode::kStorageError) << directory.message;
  }
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const std::string truncated = dir.file("export");
  const Outcome with_nul = database->exportYaml(truncated + std::string("\0.yaml", 6), true, &report);
  EXPECT_EQ(with_nul.code, OutcomeCode::kInvalidArgument) << with_nul.message;
  EXPECT_FALSE(fs::exists(truncated)) << "the name up to the NUL must not be written";
  EXPECT_EQ(database->exportYaml(std::string(5000, 'a'), true, &report).code, OutcomeCode::kInvalidArgument);

  const std::string fifo = dir.file("pipe.yaml");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const std::string large = dir.file("large.yaml");
  {
    std::ofstream file(large);
  }
  fs::resize_file(large, (64u << 20) + 1);  // sparse: no 64 MiB written
  const struct {
    const char* name;
    std::string path;
    OutcomeCode expected;
  } imports[] = {
      {"/dev/null", "/dev/null", OutcomeCode::kStorageError},
      {"/dev/zero", "/dev/zero", OutcomeCode::kStorageError},
      {"a directory", dir.path().string(), OutcomeCode::kStorageError},
      {"a FIFO without a writer (must not block)", fifo, OutcomeCode::kStorageError},
      {"a file over 64 MiB", large, OutcomeCode::kInvalidArgument},
      {"a path with a NUL", dir.file("costs.db") + std::string("\0x", 2), OutcomeCode::kInvalidArgument},
      {"an empty path", "", OutcomeCode::kInvalidArgument},
  };
  for (const auto& c : imports) {
    const Outcome outcome = database->importYaml(c.path, &report);
    EXPECT_EQ(outcome.code, c.expected) << c.name << ": " << outcome.message;
    EXPECT_FALSE(outcome.message.empty()) << c.name;
  }
  expectSameEntries(listOf(*database), before);
}

namespace {

// A hand-written export in the documented format; `sponge_dp` is the second sponge trial's dP.
std::string handWrittenExport(const std::string& sponge_dp) {
  return "format: safe_locomotion/safety_cost_database\n"
         "schema_version: 1\n"
         "exported_at: 1700000100\n"
         "parameters: {weight: 5, stiffness_offset: 45000}\n"
         "materials:\n"
         "  - label: sponge\n"
         "    manual_cost: ~\n"
         "    first_update: 1700000000\n"
         "    last_update: 1700000010\n"
         "    trials:\n"
         "      - {stamp: 1700000000, frame_id: map, position: [0, 0, 0], orientation: [0, 0, 0, 1],\n"
         "         delta_force: 18.1, delta_position: 0.00224, stiffness: 8080.36, safety_cost: 8.59,\n"
         "         source: ascertainment}\n"
         "      - {stamp: 1700000010, frame_id: map, position: [0.1, 0, 0], orientation: [0, 0, 0, 1],\n"
         "         delta_force: 18.0, delta_position: " + sponge_dp + ", stiffness: 8035.71, safety_cost: 8.61,\n"
         "         source: ascertainment}\n"
         "  - label: wood\n"
         "    manual_cost: 1.5\n"
         "    first_update: 1700000005\n"
         "    last_update: 1700000005\n"
         "    trials: []\n";
}

}  // namespace

TEST(SafetyCostDatabase, ImportIsAllOrNothing) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  record(*database, press("metal_frame", 107.0, 3.82e-3));
  const auto before = listOf(*database);
  const struct {
    const char* name;
    std::string text;
  } bad_files[] = {
      {"negative dP in the last trial", handWrittenExport("-0.00224")},
      {"dP inconsistent with k", handWrittenExport("0.00300")},
      {"not YAML", "materials: [unclosed\n"},
      {"not an export", "hello: world\n"},
      {"newer schema", [] {
         std::string text = handWrittenExport("0.00224");
         return text.replace(text.find("schema_version: 1"), 17, "schema_version: 2");
       }()},
  };
  for (const auto& bad : bad_files) {
    const std::string path = dir.file("bad.yaml");
    writeText(path, bad.text);
    TransferReport report;
    const Outcome outcome = database->importYaml(path, &report);
    EXPECT_EQ(outcome.code, OutcomeCode::kInvalidArgument) << bad.name << ": " << outcome.message;
    EXPECT_EQ(report.trials_added, 0u) << bad.name;
    EXPECT_EQ(trialCount(*database), 1u) << bad.name;
    expectSameEntries(listOf(*database), before);
  }
  TransferReport report;
  EXPECT_EQ(database->importYaml(dir.file("missing.yaml"), &report).code, OutcomeCode::kNotFound);

  const std::string good = dir.file("good.yaml");
  writeText(good, handWrittenExport("0.00224"));
  const Outcome outcome = database->importYaml(good, &report);
  ASSERT_TRUE(outcome.isOk()) << outcome.message;
  EXPECT_EQ(report.materials, 2u);
  EXPECT_EQ(report.trials_added, 2u);
  MaterialEntry wood, sponge;
  ASSERT_TRUE(database->get("wood", &wood).isOk());
  EXPECT_TRUE(wood.known);
  EXPECT_TRUE(wood.manual);
  EXPECT_EQ(wood.safety_cost, 1.5);
  ASSERT_TRUE(database->get("sponge", &sponge).isOk());
  EXPECT_EQ(sponge.trial_count, 2u);
  EXPECT_EQ(sponge.first_update, 1700000000.0);
  EXPECT_EQ(sponge.last_update, 1700000010.0);
  std::vector<Trial> trials;
  ASSERT_TRUE(database->trials("sponge", &trials).isOk());
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[1].safety_cost, 8.61);  // as given in the file
  EXPECT_EQ(trials[1].source, "ascertainment");
}

TEST(SafetyCostDatabase, ImportKeepsAnExistingManualCost) {
  TempDir dir;
  auto database = openOrFail(dir.file("costs.db"));
  ASSERT_TRUE(database);
  ASSERT_TRUE(database->setCost("wood", 4.0).isOk());
  const std::string path = dir.file("good.yaml");
  writeText(path, handWrittenExport("0.00224"));
  TransferReport report;
  ASSERT_TRUE(database->importYaml(path, &report).isOk());
  MaterialEntry wood;
  ASSERT_TRUE(database->get("wood", &wood).isOk());
  EXPECT_EQ(wood.safety_cost, 4.0);
  EXPECT_LE(wood.first_update, 1700000005.0);  // widened to the imported history
}

TEST(SafetyCostDatabase, ManyWritesKeepTheDatabaseSound) {
  TempDir dir;
  const std::string path = dir.file("costs.db");
  auto database = openOrFail(path);
  ASSERT_TRUE(database);
  for (int i = 0; i < 100; ++i) recordStiffness(*database, i % 2 == 0 ? "sponge" : "grass", 8e3 + 10.0 * i);
  EXPECT_EQ(trialCount(*database), 100u);
  const Outcome check = database->integrityCheck();
  EXPECT_TRUE(check.isOk()) << check.message;
  EXPECT_EQ(sqlText(path, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(sqlText(path, "SELECT count(*) FROM trials"), "100");
}

// A writer killed with SIGKILL in the middle of a burst: every acknowledged trial is still there.
TEST(SafetyCostDatabase, AcknowledgedTrialsSurviveSigkill) {
  TempDir dir;
  const std::string path = dir.file("costs.db");
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the writer: acknowledges each stored trial's id on the pipe
    close(pipe_fds[0]);
    std::unique_ptr<SafetyCostDatabase> database;
    if (!SafetyCostDatabase::open(path, {}, &database).isOk()) _exit(1);
    for (int i = 0; i < 1000; ++i) {
      Trial trial = press("sponge", 18.1 + 0.001 * i, 2.24e-3);
      if (!database->recordTrial(&trial).isOk()) _exit(2);
      if (write(pipe_fds[1], &trial.id, sizeof(trial.id)) != static_cast<ssize_t>(sizeof(trial.id))) _exit(3);
    }
    _exit(0);
  }
  close(pipe_fds[1]);
  std::vector<std::int64_t> acknowledged;
  std::int64_t id = 0;
  while (acknowledged.size() < 100 && read(pipe_fds[0], &id, sizeof(id)) == static_cast<ssize_t>(sizeof(id))) {
    acknowledged.push_back(id);
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  while (read(pipe_fds[0], &id, sizeof(id)) == static_cast<ssize_t>(sizeof(id))) acknowledged.push_back(id);
  close(pipe_fds[0]);
  ASSERT_GE(acknowledged.size(), 100u) << "the writer stopped early, status " << status;

  auto database = openOrFail(path);
  ASSERT_TRUE(database);
  std::vector<Trial> trials;
  ASSERT_TRUE(database->trials("sponge", &trials).isOk());
  std::vector<std::int64_t> stored;
  for (const Trial& trial : trials) stored.push_back(trial.id);
  for (std::int64_t ack : acknowledged) {
    EXPECT_NE(std::find(stored.begin(), stored.end(), ack), stored.end()) << "acknowledged trial " << ack << " lost";
  }
  const Outcome check = database->integrityCheck();
  EXPECT_TRUE(check.isOk()) << check.message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
