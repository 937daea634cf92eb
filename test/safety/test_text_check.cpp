// Text the database accepts (well-formed UTF-8, no control characters) and how it escapes the rest.
#include "safe_locomotion/safety/text_check.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace safe_locomotion::safety;

TEST(TextCheck, AcceptsWellFormedUtf8WithoutControlCharacters) {
  const std::string good[] = {"", "sponge", "metal_frame 2", "Schaumstoff \xC3\xA4 \xE2\x82\xAC \xF0\x9F\xA6\xB6",
                              "\xEF\xBF\xBD", "\xF4\x8F\xBF\xBF"};
  for (const std::string& text : good) EXPECT_EQ(textProblem(text), "") << printableText(text);
}

TEST(TextCheck, RefusesNulControlCharactersAndMalformedUtf8) {
  const struct {
    const char* name;
    std::string text;
  } bad[] = {
      {"leading NUL", std::string("\0sponge", 7)},   {"embedded NUL", std::string("spo\0nge", 7)},
      {"newline", "a\nb"},                             {"escape", "a\x1B[2J"},
      {"DEL", "a\x7F"},                                {"stray continuation byte", "a\x80"},
      {"invalid lead byte", "a\xFF"},                  {"truncated sequence", "a\xE2\x82"},
      {"overlong NUL", "\xC0\x80"},                    {"overlong 3-byte", "\xE0\x80\xAF"},
      {"overlong 4-byte", "\xF0\x80\x80\xAF"},         {"surrogate", "\xED\xA0\x80"},
      {"beyond U+10FFFF", "\xF4\x90\x80\x80"},         {"bad continuation", "\xE2\x28\xA1"},
  };
  for (const auto& c : bad) EXPECT_NE(textProblem(c.text), "") << c.name;
}

TEST(TextCheck, PrintableTextEscapesExactlyTheBadBytes) {
  EXPECT_EQ(printableText("sponge"), "sponge");
  EXPECT_EQ(printableText("\xC3\xA4"), "\xC3\xA4");
  EXPECT_EQ(printableText(std::string("\0a", 2)), "\\x00a");
  EXPECT_EQ(printableText("a\nb"), "a\\x0Ab");
  EXPECT_EQ(printableText("a\xFF" "b"), "a\\xFFb");
  EXPECT_EQ(printableText("\xE2\x82"), "\\xE2\\x82");     // truncated: each byte escaped
  EXPECT_EQ(printableText("\xE2\x28\xA1"), "\\xE2(\\xA1");  // the valid byte in between is kept
  for (const char* text : {"\xFF\xFE", "\xC0\x80", "\xED\xA0\x80", "x\x7F"}) {
    EXPECT_EQ(textProblem(printableText(text)), "") << printableText(text);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
