// Direction range image: the nearest return of a direction bin, every direction (all six cube
// faces, their edges and corners) in a bin of its own neighbourhood, clear() forgets, bad sizes refused.
#include "safe_locomotion/mapping/direction_range_image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::mapping {
namespace {

TEST(DirectionRangeImage, KeepsTheNearestReturnPerDirection) {
  DirectionRangeImage image(0.01);
  EXPECT_EQ(image.binsPerFaceSide(), 200);
  const Eigen::Vector3f down_ahead(0.5f, 0.1f, -0.8f);
  EXPECT_TRUE(std::isinf(image.nearest(down_ahead)));
  image.add(down_ahead, 3.0f);
  image.add(2.0f * down_ahead, 2.0f);  // same direction, any length
  image.add(down_ahead, 4.0f);
  EXPECT_FLOAT_EQ(image.nearest(down_ahead), 2.0f);
  EXPECT_FLOAT_EQ(image.nearest(down_ahead + Eigen::Vector3f(0.001f, 0.0f, 0.0f)), 2.0f) << "same bin";
  EXPECT_TRUE(std::isinf(image.nearest(down_ahead + Eigen::Vector3f(0.05f, 0.0f, 0.0f)))) << "5 bins away";
  EXPECT_TRUE(std::isinf(image.nearest(-down_ahead))) << "the opposite direction";
  image.clear();
  EXPECT_TRUE(std::isinf(image.nearest(down_ahead)));
}

TEST(DirectionRangeImage, EveryDirectionHasItsOwnBin) {
  DirectionRangeImage image(0.02);
  // Face centres, an edge and a corner of the cube: each is found again, and only there.
  const std::vector<Eigen::Vector3f> directions{{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0},  {0, 0, 1},
                                                {0, 0, -1}, {1, 1, 0},  {1, -1, -1}, {-1, 1, 1}, {0.3f, -0.2f, -1}};
  for (std::size_t i = 0; i < directions.size(); ++i) image.add(directions[i], static_cast<float>(i + 1));
  for (std::size_t i = 0; i < directions.size(); ++i) {
    EXPECT_FLOAT_EQ(image.nearest(directions[i]), static_cast<float>(i + 1)) << "direction " << i;
  }
  EXPECT_TRUE(std::isinf(image.nearest(Eigen::Vector3f::Zero()))) << "the zero vector has no bin";
  image.add(Eigen::Vector3f::Zero(), 0.5f);  // ignored
  image.add(Eigen::Vector3f(std::numeric_limits<float>::quiet_NaN(), 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(image.nearest(directions[0]), 1.0f);
}

TEST(DirectionRangeImage, BadBinSizeIsRefused) {
  EXPECT_THROW(DirectionRangeImage(0.0), std::invalid_argument);
  EXPECT_THROW(DirectionRangeImage(0.5), std::invalid_argument);
  EXPECT_THROW(DirectionRangeImage(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace safe_locomotion::mapping

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
