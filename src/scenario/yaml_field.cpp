#include "yaml_field.hpp"

#include "safe_locomotion/scenario/scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <system_error>
#include <utility>

namespace safe_locomotion::scenario::detail {
namespace {

// yaml-cpp gives quoted scalars the non-specific tag "!"; plain scalars get "?".
bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

// YAML 1.2 spellings of the special floats, which std::from_chars does not know.
bool isYamlNan(const std::string& s) { return s == ".nan" || s == ".NaN" || s == ".NAN"; }
bool isYamlInf(const std::string& s) {
  std::string body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.erase(0, 1);
  return body == ".inf" || body == ".Inf" || body == ".INF";
}

std::string quote(const std::string& s) {
  constexpr std::size_t kMaxShown = 40;
  return "'" + (s.size() > kMaxShown ? s.substr(0, kMaxShown) + "..." : s) + "'";
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::string source_name)
    : node_(std::move(node)), path_(), source_(std::make_shared<const std::string>(std::move(source_name))) {}

YamlField::YamlField(YAML::Node node, std::string path, std::shared_ptr<const std::string> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

std::string YamlField::where() const { return path_.empty() ? "top level" : path_; }

void YamlField::fail(const std::string& why) const {
  std::string message = *source_ + ": " + where() + ": " + why;
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  if (!mark.is_null()) message += " (line " + std::to_string(mark.line + 1) + ")";
  throw ScenarioError(message);
}

std::string YamlField::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: return quote(node_.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

YamlField YamlField::child(const YAML::Node& node, const std::string& suffix) const {
  return YamlField(node, path_.empty() ? suffix : path_ + "." + suffix, source_);
}

void YamlField::expectMap(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) fail("keys must be plain names");
    const std::string key = entry.first.Scalar();
    const YamlField at = child(entry.second, key);
    if (!seen.insert(key).second) at.fail("duplicate key '" + key + "'");
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* k) { return key == k; });
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
      YamlField(entry.first, at.path_, source_).fail("unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

YamlField YamlField::required(const char* key) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  const YAML::Node value = node_[key];
  if (!value.IsDefined()) {
    // Point the path at the missing key, the line at its parent.
    YamlField missing = child(node_, key);
    missing.fail("missing required key '" + std::string(key) + "'");
  }
  return child(value, key);
}

std::optional<YamlField> YamlField::optional(const char* key) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  const YAML::Node value = node_[key];
  if (!value.IsDefined()) return std::nullopt;
  return child(value, key);
}

std::vector<std::pair<std::string, YamlField>> YamlField::entries() const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  std::vector<std::pair<std::string, YamlField>> result;
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) fail("keys must be plain names");
    const std::string key = entry.first.Scalar();
    YamlField value = child(entry.second, key);
    if (!seen.insert(key).second) value.fail("duplicate key '" + key + "'");
    result.emplace_back(key, std::move(value));
  }
  return result;
}

std::vector<YamlField> YamlField::elements() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  std::vector<YamlField> result;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    result.push_back(YamlField(node_[i], path_ + "[" + std::to_string(i) + "]", source_));
  }
  return result;
}

void YamlField::expectScalar(const char* expected) const {
  if (!node_.IsScalar()) fail(std::string("expected ") + expected + ", got " + describe());
}

double YamlField::number() const {
  expectScalar("a number");
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected a number, got the quoted string " + quote(s));
  if (isYamlNan(s)) fail("NaN is not allowed");
  if (isYamlInf(s)) fail("infinity is not allowed");
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;  // YAML allows "+1.5"; from_chars does not
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail("number " + quote(s) + " is out of range");
  if (ec != std::errc() || ptr != end || begin == end) fail("expected a number, got " + quote(s));
  if (std::isnan(value)) fail("NaN is not allowed");
  if (std::isinf(value)) fail("infinity is not allowed");
  return value;
}

double YamlField::positive(const char* unit) const {
  const double value = number();
  if (value <= 0.0) fail("must be > 0 " + std::string(unit) + ", got " + node_.Scalar());
  return value;
}

double YamlField::nonNegative(const char* unit) const {
  const double value = number();
  if (value < 0.0) fail("must be >= 0 " + std::string(unit) + ", got " + node_.Scalar());
  return value;
}

std::vector<double> YamlField::numbers(std::size_t count) const {
  if (!node_.IsSequence() || node_.size() != count) {
    fail("expected a list of " + std::to_string(count) + " number" + (count == 1 ? "" : "s") + ", got " +
         (node_.IsSequence() ? "a list of " + std::to_string(node_.size()) : describe()));
  }
  std::vector<double> values;
  for (const YamlField& element : elements()) values.push_back(element.number());
  return values;
}

long long YamlField::integer(long long min, long long max) const {
  expectScalar("an integer");
  const std::string& s = node_.Scalar();
  if (isQuoted(node_)) fail("expected an integer, got the quoted string " + quote(s));
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value, 10);
  if (ec != std::errc() || ptr != end || begin == end) fail("expected an integer, got " + quote(s));
  if (value < min || value > max) {
    fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + s);
  }
  return value;
}

bool YamlField::boolean() const {
  expectScalar("true or false");
  const std::string& s = node_.Scalar();
  if (!isQuoted(node_)) {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("expected true or false, got " + quote(s));
}

std::string YamlField::text() const {
  expectScalar("a string");
  if (node_.Scalar().empty()) fail("must not be empty");
  return node_.Scalar();
}

}  // namespace safe_locomotion::scenario::detail
