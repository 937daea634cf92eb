// Cost image: known materials get their table cost, unknown ones the explicit unknown value (never
// 0), non-terrain classes NaN; bad input is refused.
#include "safe_locomotion/perception/cost_image.hpp"
#include "safe_locomotion/perception/perception_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::perception {
namespace {

const std::vector<std::string> kClasses{"floor", "metal_frame", "board", "sponge", "debris", "robot", "unknown"};

TEST(CostImage, KnownUnknownAndNotTerrain) {
  terrain::SafetyCostTable table;
  ASSERT_TRUE(table.set("floor", 0.0));  // a known cost of 0: perfectly safe
  ASSERT_TRUE(table.set("sponge", 0.72));
  cv::Mat labels(2, 4, CV_8UC1);
  labels.at<std::uint8_t>(0, 0) = 0;  // floor
  labels.at<std::uint8_t>(0, 1) = 3;  // sponge
  labels.at<std::uint8_t>(0, 2) = 1;  // metal_frame: never ascertained
  labels.at<std::uint8_t>(0, 3) = 5;  // robot
  labels.at<std::uint8_t>(1, 0) = 6;  // unknown
  labels.at<std::uint8_t>(1, 1) = 4;  // debris: unknown
  labels.at<std::uint8_t>(1, 2) = 200;  // no such class
  labels.at<std::uint8_t>(1, 3) = 2;  // board: unknown
  const cv::Mat cost = costImage(labels, kClasses, table);
  ASSERT_EQ(cost.type(), CV_32FC1);
  EXPECT_EQ(cost.at<float>(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(cost.at<float>(0, 1), 0.72f);
  EXPECT_EQ(cost.at<float>(0, 2), -1.0f) << "unknown is explicit, not 0";
  EXPECT_TRUE(std::isnan(cost.at<float>(0, 3))) << "the robot is not terrain";
  EXPECT_TRUE(std::isnan(cost.at<float>(1, 0)));
  EXPECT_EQ(cost.at<float>(1, 1), -1.0f);
  EXPECT_TRUE(std::isnan(cost.at<float>(1, 2)));
  EXPECT_EQ(cost.at<float>(1, 3), -1.0f);
  // After the table learns a material its pixels take the cost.
  ASSERT_TRUE(table.set("metal_frame", 0.1));
  EXPECT_FLOAT_EQ(costImage(labels, kClasses, table).at<float>(0, 2), 0.1f);
  CostImageOptions nan_unknown;
  nan_unknown.unknown_cost = std::nanf("");
  EXPECT_TRUE(std::isnan(costImage(labels, kClasses, table, nan_unknown).at<float>(1, 1)));
}

TEST(CostImage, BadInputIsRefused) {
  terrain::SafetyCostTable table;
  EXPECT_THROW(costImage(cv::Mat(), kClasses, table), PerceptionError);
  EXPECT_THROW(costImage(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0)), kClasses, table), PerceptionError);
  CostImageOptions zero;
  zero.unknown_cost = 0.0f;  // would read as "known and safe"
  EXPECT_THROW(costImage(cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)), kClasses, table, zero), PerceptionError);
}

}  // namespace
}  // namespace safe_locomotion::perception

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
