// The core status codes are msg/Status.msg's: same names, same numbers, none missing either way.
#include "safe_locomotion/common/status.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>

namespace safe_locomotion {
namespace {

std::map<std::string, int> statusMsgConstants() {
  std::ifstream file("msg/Status.msg");
  std::map<std::string, int> constants;
  const std::regex line(R"(^\s*uint8\s+([A-Z_]+)\s*=\s*(\d+))");
  std::string text;
  while (std::getline(file, text)) {
    std::smatch m;
    if (std::regex_search(text, m, line)) constants[m[1]] = std::stoi(m[2]);
  }
  return constants;
}

TEST(StatusCode, EveryConstantOfStatusMsgHasTheSameNumberInTheCore) {
  const std::map<std::string, int> constants = statusMsgConstants();
  ASSERT_GE(constants.size(), 20u) << "msg/Status.msg not found or not parsed";
  for (const auto& [name, value] : constants) {
    EXPECT_EQ(statusName(static_cast<StatusCode>(value)), name) << "Status.msg " << name << " = " << value;
  }
  int named = 0;
  for (int value = 0; value < 256; ++value) named += *statusName(static_cast<StatusCode>(value)) != '\0';
  EXPECT_EQ(named, static_cast<int>(constants.size())) << "the core has codes Status.msg lacks";
}

TEST(StatusCode, OkIsOkAndOthersAreNot) {
  EXPECT_TRUE(Outcome::ok().isOk());
  EXPECT_FALSE((Outcome{StatusCode::kFallDetected, "fell"}).isOk());
}

}  // namespace
}  // namespace safe_locomotion

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
