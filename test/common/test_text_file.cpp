// readWholeFile: special files and oversize files are refused without blocking; a file is read whole.
#include "safe_locomotion/common/text_check.hpp"
#include "safe_locomotion/common/text_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

namespace safe_locomotion {
namespace {

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/text_file_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string dir_;
};

TEST_F(TextFileTest, ReadsARegularFileWhole) {
  const std::string text("binary \0\xff\xfe and text\n", 22);
  const std::optional<std::string> read = readWholeFile(write("a.yaml", text));
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(*read, text);
}

TEST_F(TextFileTest, RefusesSpecialFilesWithoutBlocking) {
  const std::string fifo = dir_ + "/fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string file = write("b.yaml", "x: 1\n");
  const auto started = std::chrono::steady_clock::now();
  const struct { std::string path; const char* what; } refused[] = {
      {fifo, "a FIFO without writer (blocked forever)"}, {"/dev/zero", "an endless device"},
      {"/dev/null", "a device"}, {dir_, "a directory"}, {"", "an empty path"},
      {dir_ + "/missing.yaml", "a missing file"}, {file + std::string("\0.txt", 5), "a path with a NUL"},
  };
  for (const auto& r : refused) EXPECT_FALSE(readWholeFile(r.path).has_value()) << r.what;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1.0);
}

TEST_F(TextFileTest, RefusesFilesLargerThanTheLimit) {
  const std::string path = write("c.yaml", std::string(1000, 'x'));
  EXPECT_TRUE(readWholeFile(path, 1000).has_value());
  EXPECT_FALSE(readWholeFile(path, 999).has_value());
  // A sparse file beyond the default limit is refused by its size, before it is read.
  const std::string huge = dir_ + "/huge.yaml";
  ASSERT_EQ(::truncate(write("huge.yaml", "").c_str(), static_cast<off_t>(kMaxTextFileBytes) + 1), 0);
  const auto started = std::chrono::steady_clock::now();
  EXPECT_FALSE(readWholeFile(huge).has_value());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 0.1);
}

TEST(PrintableText, EscapesWhatIsNotValidUtf8) {
  // A reset with a binary file put raw bytes into a status message; escaped, they decode.
  std::string binary;
  for (int b = 0; b < 256; ++b) binary += static_cast<char>(b);
  const std::string printable = printableText(binary);
  EXPECT_EQ(textProblem(printable), "");
  EXPECT_EQ(printable.substr(0, 8), "\\x00\\x01");
  EXPECT_NE(printable.find("ABC"), std::string::npos);
  EXPECT_EQ(printableText("Schaumstoff \xc3\xa4"), "Schaumstoff \xc3\xa4");  // valid UTF-8 stays
}

}  // namespace
}  // namespace safe_locomotion
