// A YAML node together with the key path that led to it, so that every validation error can say
// which file, which key (e.g. `objects[2].size`) and which line. Private to the scenario loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace safe_locomotion::scenario::detail {

class YamlField {
 public:
  /// The document root of `source_name` (a file path or "<string>").
  YamlField(YAML::Node node, std::string source_name);

  /// Key path from the root, e.g. "objects[2].size"; "" for the root.
  const std::string& path() const { return path_; }
  /// The key path, or "top level" for the root (for messages).
  std::string where() const;

  /// Throws ScenarioError "<source>: <path>: <why> (line N)".
  [[noreturn]] void fail(const std::string& why) const;

  /// Fails unless this is a map whose keys are all unique and all in `allowed`.
  void expectMap(std::initializer_list<const char*> allowed) const;
  /// Child under `key`; fails with "missing required key" when absent.
  YamlField required(const char* key) const;
  /// Child under `key`, or nullopt when the key is absent.
  std::optional<YamlField> optional(const char* key) const;
  /// (key, value) pairs of a map with unique scalar keys, in file order; children's paths are "path.key".
  std::vector<std::pair<std::string, YamlField>> entries() const;
  /// Elements of a sequence, paths "path[i]"; fails unless this is a sequence.
  std::vector<YamlField> elements() const;

  /// A finite number (plain scalar, parsed exactly and locale-independently).
  double number() const;
  /// A finite number > 0; `unit` such as "[m]" is quoted in the message.
  double positive(const char* unit) const;
  /// A finite number >= 0.
  double nonNegative(const char* unit) const;
  /// A sequence of exactly `count` finite numbers.
  std::vector<double> numbers(std::size_t count) const;
  /// An integer in [min, max] (decimal digits only).
  long long integer(long long min, long long max) const;
  /// `true` or `false`.
  bool boolean() const;
  /// A non-empty scalar string.
  std::string text() const;

 private:
  YamlField(YAML::Node node, std::string path, std::shared_ptr<const std::string> source);
  YamlField child(const YAML::Node& node, const std::string& suffix) const;
  std::string describe() const;  // what the node is, for "got ..." in messages
  void expectScalar(const char* expected) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> source_;
};

}  // namespace safe_locomotion::scenario::detail
