// The one YAML reader: unknown keys, wrong types and non-finite numbers are errors naming the file,
// the key path and the line.
#include "safe_locomotion/common/yaml_reader.hpp"

#include <gtest/gtest.h>

namespace safe_locomotion {
namespace {

std::string errorOf(const std::string& text) {
  try {
    const YamlReader r = YamlReader::fromString(text, "test.yaml");
    r.expectKeys(r.root(), "", {"a", "b"});
    double a = 0.0;
    r.read(r.root(), "a", "", a);
    if (const YAML::Node b = r.root()["b"]) {
      r.expectKeys(b, "b", {"c"});
      int c = 0;
      r.read(b, "c", "b", c);
    }
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ErrorsNameFileKeyPathAndLine) {
  const struct { const char* text; const char* expected; } cases[] = {
      {"a: 1.0\nb: {c: 2}\n", ""},
      {"a: 1.0\nz: 3\n", "test.yaml:2: 'z': unknown key"},
      {"a: one\n", "test.yaml:1: 'a': wrong type"},
      {"a: .nan\n", "test.yaml:1: 'a': must be finite"},
      {"a: 1\nb:\n  d: 1\n", "test.yaml:3: 'b.d': unknown key"},
      {"a: 1\nb:\n  c: x\n", "test.yaml:3: 'b.c': wrong type"},
  };
  for (const auto& c : cases) EXPECT_EQ(errorOf(c.text), c.expected) << c.text;
}

TEST(YamlReader, MissingFileAndSyntaxErrorsAreConfigErrors) {
  EXPECT_THROW(YamlReader::fromFile("/nonexistent/file.yaml"), ConfigError);
  EXPECT_THROW(YamlReader::fromString("a: [1, 2\n", "bad.yaml"), ConfigError);
}

}  // namespace
}  // namespace safe_locomotion
