// The YAML export format of the safety-cost database (docs/safety_cost_database.md): writing it,
// and reading it back with every field checked before anything is stored.
#pragma once

#include "safe_locomotion/safety_storage/safety_cost_database.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace safe_locomotion::safety_storage::detail {

/// One material as exported.
struct MaterialRecord {
  std::string label;
  std::optional<double> manual_cost;  ///< [-]; empty when not set by hand
  double first_update{0.0};           ///< [s since the Unix epoch]
  double last_update{0.0};            ///< [s since the Unix epoch]
  MaterialEntry combined;             ///< written for the reader; ignored on import (recomputed)
  std::vector<Trial> trials;          ///< oldest first
};

/// A whole database (or one label of it) as exported.
struct DatabaseDump {
  std::int64_t schema_version{SafetyCostDatabase::kSchemaVersion};
  double exported_at{0.0};            ///< [s since the Unix epoch]
  SafetyCostParameters parameters;    ///< of the exporting database; informative on import
  std::vector<MaterialRecord> materials;
};

/// The export text of `dump`.
std::string toYaml(const DatabaseDump& dump);

/// Parses and validates an export; kInvalidArgument naming the first bad field (`source_name` is
/// used in messages), and `dump` untouched, when anything is wrong.
Outcome fromYaml(const std::string& text, const std::string& source_name, DatabaseDump* dump);

}  // namespace safe_locomotion::safety_storage::detail
