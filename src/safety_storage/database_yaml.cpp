#include "database_yaml.hpp"

#include "safe_locomotion/safety/trial_validation.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <system_error>

namespace safe_locomotion::safety_storage::detail {
namespace {

constexpr const char* kFormatName = "safe_locomotion/safety_cost_database";

// Shortest text that reads back as exactly the same double (duplicates are matched exactly).
std::string exact(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void emitNumber(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << exact(value);
}

void emitText(YAML::Emitter& out, const char* key, const std::string& value) {
  out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
}

void emitTrial(YAML::Emitter& out, const Trial& trial) {
  const auto& p = trial.foothold.position;
  const auto& q = trial.foothold.orientation;
  out << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << trial.id;
  emitNumber(out, "stamp", trial.stamp);
  emitText(out, "frame_id", trial.foothold.frame_id);
  out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << exact(p.x()) << exact(p.y())
      << exact(p.z()) << YAML::EndSeq;
  out << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginSeq << exact(q.x()) << exact(q.y())
      << exact(q.z()) << exact(q.w()) << YAML::EndSeq;
  emitNumber(out, "delta_force", trial.delta_force);
  emitNumber(out, "delta_position", trial.delta_position);
  emitNumber(out, "stiffness", trial.stiffness);
  emitNumber(out, "safety_cost", trial.safety_cost);
  emitText(out, "source", trial.source);
  out << YAML::EndMap;
}

void emitMaterial(YAML::Emitter& out, const MaterialRecord& material) {
  out << YAML::BeginMap;
  emitText(out, "label", material.label);
  out << YAML::Key << "manual_cost" << YAML::Value;
  if (material.manual_cost) {
    out << exact(*material.manual_cost);
  } else {
    out << YAML::Null;
  }
  emitNumber(out, "first_update", material.first_update);
  emitNumber(out, "last_update", material.last_update);
  const MaterialEntry& c = material.combined;
  out << YAML::Key << "combined" << YAML::Value << YAML::Flow << YAML::BeginMap;
  emitNumber(out, "safety_cost", c.safety_cost);
  emitNumber(out, "stiffness", c.stiffness);
  emitNumber(out, "stiffness_spread", c.stiffness_spread);
  out << YAML::Key << "trial_count" << YAML::Value << c.trial_count;
  out << YAML::Key << "manual" << YAML::Value << c.manual << YAML::EndMap;
  out << YAML::Key << "trials" << YAML::Value;
  if (material.trials.empty()) out << YAML::Flow;  // "trials: []"
  out << YAML::BeginSeq;
  for (const Trial& trial : material.trials) emitTrial(out, trial);
  out << YAML::EndSeq << YAML::EndMap;
}

// ---- reading: every accessor throws FormatError naming the field ----

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string at(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw FormatError((where.empty() ? std::string("top level") : where) + ": " + what);
}

void requireMap(const YAML::Node& node, const std::string& where, std::initializer_list<const char*> allowed) {
  if (!node.IsMap()) fail(where, "must be a mapping");
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    bool known = false;
    for (const char* name : allowed) known = known || key == name;
    if (!known) fail(at(where, key), "unknown key");
  }
}

YAML::Node field(const YAML::Node& map, const std::string& where, const char* key) {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) fail(at(where, key), "missing");
  return node;
}

double number(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar() || node.Tag() == "!") fail(where, "must be a number");
  const std::string& text = node.Scalar();
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value)) {
    fail(where, "must be a finite number, got '" + text + "'");
  }
  return value;
}

double numberField(const YAML::Node& map, const std::string& where, const char* key) {
  return number(field(map, where, key), at(where, key));
}

std::string text(const YAML::Node& map, const std::string& where, const char* key) {
  const YAML::Node node = field(map, where, key);
  if (!node.IsScalar()) fail(at(where, key), "must be a string");
  return node.Scalar();
}

std::vector<double> numbers(const YAML::Node& map, const std::string& where, const char* key, std::size_t count) {
  const YAML::Node node = field(map, where, key);
  if (!node.IsSequence() || node.size() != count) {
    fail(at(where, key), "must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) values.push_back(number(node[i], at(where, key) + "[" + std::to_string(i) + "]"));
  return values;
}

Trial readTrial(const YAML::Node& node, const std::string& where, const std::string& label) {
  requireMap(node, where, {"id", "stamp", "frame_id", "position", "orientation", "delta_force", "delta_position",
                           "stiffness", "safety_cost", "source"});
  Trial trial;
  trial.label = label;
  trial.stamp = numberField(node, where, "stamp");
  trial.foothold.frame_id = text(node, where, "frame_id");
  const auto p = numbers(node, where, "position", 3);
  trial.foothold.position = Eigen::Vector3d(p[0], p[1], p[2]);
  const auto q = numbers(node, where, "orientation", 4);
  trial.foothold.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);  // file order x y z w
  trial.delta_force = numberField(node, where, "delta_force");
  trial.delta_position = numberField(node, where, "delta_position");
  trial.stiffness = numberField(node, where, "stiffness");
  trial.safety_cost = numberField(node, where, "safety_cost");
  trial.source = text(node, where, "source");
  const std::string problem = safety::validateStoredTrial(trial);
  if (!problem.empty()) fail(where, problem);
  return trial;
}

MaterialRecord readMaterial(const YAML::Node& node, const std::string& where) {
  requireMap(node, where, {"label", "manual_cost", "first_update", "last_update", "combined", "trials"});
  MaterialRecord material;
  material.label = text(node, where, "label");
  const std::string label_problem = safety::validateLabel(material.label);
  if (!label_problem.empty()) fail(at(where, "label"), label_problem);
  const YAML::Node manual = field(node, where, "manual_cost");
  if (!manual.IsNull()) {
    material.manual_cost = number(manual, at(where, "manual_cost"));
    const std::string problem = safety::validateManualCost(*material.manual_cost);
    if (!problem.empty()) fail(at(where, "manual_cost"), problem);
  }
  material.first_update = numberField(node, where, "first_update");
  material.last_update = numberField(node, where, "last_update");
  if (material.first_update <= 0.0 || material.last_update < material.first_update) {
    fail(where, "first_update and last_update must satisfy 0 < first_update <= last_update [s]");
  }
  const YAML::Node trials = field(node, where, "trials");
  if (!trials.IsSequence()) fail(at(where, "trials"), "must be a list");
  for (std::size_t i = 0; i < trials.size(); ++i) {
    material.trials.push_back(readTrial(trials[i], at(where, "trials") + "[" + std::to_string(i) + "]", material.label));
  }
  if (material.trials.empty() && !material.manual_cost) fail(where, "has neither trials nor a manual cost");
  return material;
}

DatabaseDump readDump(const YAML::Node& root) {
  requireMap(root, "", {"format", "schema_version", "exported_at", "parameters", "materials"});
  if (text(root, "", "format") != kFormatName) fail("format", std::string("must be '") + kFormatName + "'");
  DatabaseDump dump;
  const double version = numberField(root, "", "schema_version");
  if (version != std::floor(version) || version < 1 || version > SafetyCostDatabase::kSchemaVersion) {
    fail("schema_version", "must be an integer from 1 to " + std::to_string(SafetyCostDatabase::kSchemaVersion));
  }
  dump.schema_version = static_cast<std::int64_t>(version);
  dump.exported_at = numberField(root, "", "exported_at");
  const YAML::Node parameters = field(root, "", "parameters");
  requireMap(parameters, "parameters", {"weight", "stiffness_offset"});
  dump.parameters.weight = numberField(parameters, "parameters", "weight");
  dump.parameters.stiffness_offset = numberField(parameters, "parameters", "stiffness_offset");
  const std::string problem = safety::validate(dump.parameters);
  if (!problem.empty()) fail("parameters", problem);
  const YAML::Node materials = field(root, "", "materials");
  if (!materials.IsSequence()) fail("materials", "must be a list");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const std::string where = "materials[" + std::to_string(i) + "]";
    dump.materials.push_back(readMaterial(materials[i], where));
    if (!labels.insert(dump.materials.back().label).second) fail(where, "label listed twice");
  }
  return dump;
}

}  // namespace

std::string toYaml(const DatabaseDump& dump) {
  YAML::Emitter out;
  out << YAML::Comment("safe_locomotion safety-cost database export; format: docs/safety_cost_database.md");
  out << YAML::BeginMap;
  emitText(out, "format", kFormatName);
  out << YAML::Key << "schema_version" << YAML::Value << dump.schema_version;
  emitNumber(out, "exported_at", dump.exported_at);
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  emitNumber(out, "weight", dump.parameters.weight);
  emitNumber(out, "stiffness_offset", dump.parameters.stiffness_offset);
  out << YAML::EndMap;
  out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
  for (const MaterialRecord& material : dump.materials) emitMaterial(out, material);
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Outcome fromYaml(const std::string& text, const std::string& source_name, DatabaseDump* dump) {
  try {
    *dump = readDump(YAML::Load(text));
    return Outcome::ok();
  } catch (const FormatError& error) {
    return Outcome::error(OutcomeCode::kInvalidArgument, "file '" + source_name + "': " + error.what() + "; nothing imported");
  } catch (const YAML::Exception& error) {
    return Outcome::error(OutcomeCode::kInvalidArgument,
                          "file '" + source_name + "' is not valid YAML: " + error.what() + "; nothing imported");
  }
}

}  // namespace safe_locomotion::safety_storage::detail
