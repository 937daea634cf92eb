// Median and median-absolute-deviation spread: how the database combines the trials of a material.
#include "safe_locomotion/safety/robust_statistics.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

using namespace safe_locomotion::safety;

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST(RobustStatistics, MedianAndSpread) {
  struct Case {
    std::vector<double> values;
    double median;
    double spread;
  };
  const Case cases[] = {
      {{5.0}, 5.0, 0.0},
      {{3.0, 1.0, 2.0}, 2.0, kMadToSigma * 1.0},
      {{4.0, 1.0, 3.0, 2.0}, 2.5, kMadToSigma * 1.0},
      {{1e4, 1.1e4, 9e4}, 1.1e4, kMadToSigma * 1e3},  // the outlier moves neither
  };
  for (const auto& c : cases) {
    EXPECT_DOUBLE_EQ(median(c.values), c.median) << c.values.size() << " values";
    EXPECT_DOUBLE_EQ(robustSpread(c.values), c.spread) << c.values.size() << " values";
  }
  EXPECT_THROW(median({}), std::invalid_argument);
  EXPECT_THROW(median({1.0, kNan}), std::invalid_argument);
  EXPECT_THROW(robustSpread({kInf}), std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
