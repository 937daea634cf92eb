// The safety-cost database: per material label, what the robot measured. ROS-free, on SQLite.
// The validation and the mathematics (Eq. 5, Eq. 6, the robust statistics) are the `safety` library's;
// this library (`safety_storage`) adds the file, its schema and the YAML export.
//
// Storage: one SQLite file, WAL journal, synchronous=FULL, one transaction per write, a versioned
// schema (PRAGMA user_version) migrated forward on open. Every trial is its own row and is never
// rewritten; a material's combined values are computed from its trials when read:
//   stiffness        = median of the trials' k (robust to a bad press)          [N/m]
//   stiffness_spread = 1.4826 * median absolute deviation of the trials' k       [N/m]
//   safety_cost      = Eq. 6 of the combined stiffness with the current parameters, unless a manual
//                      cost was set for the label (it then overrides until the label is reset).
// A label with neither trials nor a manual cost is unknown (known = false), distinct from cost 0.
//
// Every argument is checked against its valid range (safety/trial_validation.hpp: labels, numbers;
// paths: non-empty, <= 4096 bytes, no NUL) before anything is read or written; a refused request
// returns kInvalidArgument and changes nothing. No call throws.
#pragma once

#include "safe_locomotion/safety/outcome.hpp"
#include "safe_locomotion/safety/safety_cost.hpp"
#include "safe_locomotion/safety/trial.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace safe_locomotion::safety_storage {

// The storage speaks the safety core's types.
using safety::Outcome;
using safety::OutcomeCode;
using safety::SafetyCostParameters;
using safety::StampedPose;
using safety::Trial;

/// What the database knows about one material.
struct MaterialEntry {
  std::string label;
  bool known{false};             ///< false: never measured and no manual cost
  double safety_cost{0.0};       ///< [-]
  double stiffness{0.0};         ///< combined k [N/m]; 0 when no trial
  double stiffness_spread{0.0};  ///< [N/m]
  std::uint32_t trial_count{0};
  bool manual{false};            ///< safety_cost is a manual override
  double first_update{0.0};      ///< [s since the Unix epoch]; 0 when unknown
  double last_update{0.0};       ///< [s since the Unix epoch]; 0 when unknown
};

struct ResetReport {
  std::uint32_t materials_deleted{0};
  std::uint32_t trials_deleted{0};
  std::string backup_path;       ///< YAML export written before deleting; "" when nothing was deleted
};

struct TransferReport {
  std::uint32_t materials{0};
  std::uint32_t trials_added{0};     ///< import: new trials; export: trials written
  std::uint32_t trials_skipped{0};   ///< import: identical trial already present
};

class SafetyCostDatabase {
 public:
  static constexpr int kSchemaVersion = 1;

  /// Opens (creating if absent) the database at `path`. Never modifies or deletes a file that is not
  /// a safe_locomotion database. Errors (kStorageError unless said): parent directory missing, file
  /// not a SQLite database or corrupt, schema newer than this build, invalid parameters or path
  /// (kInvalidArgument). A read-only file (or one in a read-only directory) opens without creating
  /// anything beside it; writes then fail with kStorageError.
  static Outcome open(const std::string& path, const SafetyCostParameters& parameters,
                      std::unique_ptr<SafetyCostDatabase>* database);

  ~SafetyCostDatabase();
  SafetyCostDatabase(const SafetyCostDatabase&) = delete;
  SafetyCostDatabase& operator=(const SafetyCostDatabase&) = delete;

  /// Validates and stores a trial; fills its id, stamp, stiffness, safety_cost and source. Rejects
  /// (kInvalidArgument, nothing stored) an invalid label, frame or source, dF, dP, dF/dP or a given
  /// stiffness outside its range, a given stiffness more than 2 % from dF/dP, a position outside
  /// +-1e6 m, a quaternion that is not unit (an all-zero one included).
  Outcome recordTrial(Trial* trial, MaterialEntry* updated = nullptr);

  /// Manual safety cost for a label (in [0, kMaxManualCost]); overrides the trials until the label is reset.
  Outcome setCost(const std::string& label, double safety_cost, MaterialEntry* updated = nullptr);

  /// Manual stiffness (in [kMinStiffness, kMaxStiffness] N/m): stored as a trial with source "manual" (dF = k * 1 mm, dP = 1 mm).
  Outcome setStiffness(const std::string& label, double stiffness, MaterialEntry* updated = nullptr);

  /// One material; an unknown (never stored) label gives kOk with known = false.
  Outcome get(const std::string& label, MaterialEntry* entry) const;

  /// Every material, sorted by label.
  Outcome list(std::vector<MaterialEntry>* entries) const;

  /// Stored trials, oldest first; `label` "" = all labels, else a valid label.
  Outcome trials(const std::string& label, std::vector<Trial>* trials) const;

  /// Deletes one label ("" = all) with its trials after writing a YAML backup next to the database
  /// file. `confirm` false -> kConfirmationRequired and nothing changes.
  Outcome reset(bool confirm, const std::string& label, ResetReport* report);

  /// Writes every material and trial to a YAML file (docs/safety_cost_database.md describes it).
  /// An existing file is kept unless `overwrite`; only a regular file whose mode bits allow writing,
  /// in a directory whose mode bits allow writing, is ever replaced (root included).
  Outcome exportYaml(const std::string& path, bool overwrite, TransferReport* report) const;

  /// Merges a YAML export: trials not already present (same label, stamp, dF, dP) are added, manual
  /// costs are taken when the label has none. All or nothing: a bad file changes nothing. Only a
  /// regular file of at most 64 MiB is read (a directory, /dev/null or a FIFO is kStorageError).
  Outcome importYaml(const std::string& path, TransferReport* report);

  /// PRAGMA integrity_check; kOk with message "ok", else kStorageError with SQLite's answer.
  Outcome integrityCheck() const;

  const SafetyCostParameters& parameters() const { return parameters_; }
  const std::string& path() const { return path_; }

 private:
  struct Connection;
  SafetyCostDatabase(std::string path, SafetyCostParameters parameters, std::unique_ptr<Connection> connection);

  std::string path_;
  SafetyCostParameters parameters_;
  std::unique_ptr<Connection> connection_;
};

}  // namespace safe_locomotion::safety_storage
