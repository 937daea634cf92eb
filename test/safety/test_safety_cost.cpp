// Eq. 6 against the paper's Table II parameters and Table IV results.
#include "safe_locomotion/safety/safety_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using safe_locomotion::safety::SafetyCostParameters;
using safe_locomotion::safety::safetyCost;

struct TableIvRow {
  const char* foothold;
  double stiffness;      // [N/m], Table IV
  double safety_cost;    // Table IV
};

TEST(SafetyCost, ReproducesTableIv) {
  const TableIvRow rows[] = {{"sponge", 8.08e3, 8.59}, {"metal_frame", 2.81e4, 2.35}};
  for (const auto& row : rows) {
    EXPECT_NEAR(safetyCost(row.stiffness), row.safety_cost, 0.01) << row.foothold;
  }
}

TEST(SafetyCost, ZeroAtAndAboveOffsetAndMonotonic) {
  const SafetyCostParameters table_ii;
  EXPECT_DOUBLE_EQ(safetyCost(table_ii.stiffness_offset), 0.0);
  EXPECT_DOUBLE_EQ(safetyCost(10.0 * table_ii.stiffness_offset), 0.0);
  double previous = std::numeric_limits<double>::infinity();
  for (double k = 1e2; k < table_ii.stiffness_offset; k *= 1.5) {
    const double cost = safetyCost(k);
    EXPECT_LT(cost, previous) << "k = " << k;
    EXPECT_GT(cost, 0.0) << "k = " << k;
    previous = cost;
  }
}

TEST(SafetyCost, WeightScalesLinearly) {
  SafetyCostParameters doubled;
  doubled.weight = 10.0;
  EXPECT_NEAR(safetyCost(8.08e3, doubled), 2.0 * safetyCost(8.08e3), 1e-12);
}

TEST(SafetyCost, RejectsBadStiffnessAndParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW(safetyCost(bad), std::invalid_argument) << bad;
  }
  SafetyCostParameters bad_weight;
  bad_weight.weight = 0.0;
  EXPECT_THROW(safetyCost(1e4, bad_weight), std::invalid_argument);
  SafetyCostParameters bad_offset;
  bad_offset.stiffness_offset = nan;
  EXPECT_THROW(safetyCost(1e4, bad_offset), std::invalid_argument);
  EXPECT_FALSE(validate(bad_offset).empty());
  EXPECT_TRUE(validate(SafetyCostParameters{}).empty());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
