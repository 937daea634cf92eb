// ERP/CFM from stiffness and damping and the series combination of sole
// rubber and foothold.
#include "safe_locomotion/sim/contact_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_locomotion::sim {
namespace {

TEST(SoftConstraint, MatchesTheFormula) {
  const struct {
    double kp, kd, h;
  } cases[] = {{1e6, 2e3, 1e-3}, {3.4e4, 1.5e3, 1e-3}, {1e4, 0.0, 5e-4}, {2.5e5, 10.0, 2e-3}};
  for (const auto& c : cases) {
    const SoftConstraint s = softConstraint(c.kp, c.kd, c.h);
    EXPECT_DOUBLE_EQ(s.erp, c.h * c.kp / (c.h * c.kp + c.kd)) << c.kp << " " << c.kd << " " << c.h;
    EXPECT_DOUBLE_EQ(s.cfm, 1.0 / (c.h * c.kp + c.kd)) << c.kp << " " << c.kd << " " << c.h;
    // Inverse: kp = ERP / (h CFM), kd = (1 - ERP) / CFM.
    EXPECT_NEAR(s.erp / (c.h * s.cfm), c.kp, 1e-6 * c.kp);
    EXPECT_NEAR((1.0 - s.erp) / s.cfm, c.kd, 1e-6 * c.kp * c.h);
    EXPECT_GT(s.erp, 0.0);
    EXPECT_LE(s.erp, 1.0);
  }
}

TEST(SoftConstraint, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(softConstraint(0.0, 1.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(softConstraint(1e4, -1.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(softConstraint(1e4, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(softConstraint(nan, 1.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(softConstraint(1e4, 1.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Series, CombinesCompliances) {
  EXPECT_DOUBLE_EQ(series(2.0, 2.0), 1.0);
  EXPECT_NEAR(series(1.36e5, 3.4e4), 2.72e4, 10.0);  // Table III metal frame through k_robot
  EXPECT_LT(series(1e9, 3.4e4), 3.4e4);
  EXPECT_THROW(series(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(series(1.0, std::nan("")), std::invalid_argument);
}

TEST(SolePointContact, SharesTheSeriesValueAmongPoints) {
  const PointContact c = solePointContact(1e5, 2e3, 3e5, 4e3, 9);
  EXPECT_NEAR(9 * c.stiffness, series(1e5, 3e5), 1e-6);
  EXPECT_NEAR(9 * c.damping, series(2e3, 4e3), 1e-9);
  EXPECT_EQ(solePointContact(1e5, 0.0, 3e5, 4e3, 4).damping, 0.0);
  EXPECT_THROW(solePointContact(1e5, 2e3, 3e5, 4e3, 0), std::invalid_argument);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
