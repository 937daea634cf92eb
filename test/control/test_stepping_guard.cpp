// The stepping-amount guard: quiet while the measured sole follows the reference, trips when it
// departs by more than the tolerance or sinks past the reference amount.
#include "safe_locomotion/control/stepping_guard.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace safe_locomotion::control {
namespace {

TEST(SteppingGuard, QuietWhileFollowingAndUntilContact) {
  SteppingGuard g({0.012, 0.002});
  for (int k = 0; k <= 100; ++k) {
    const double z = 0.01 - 0.0002 * k;  // from 10 mm above to 10 mm below the surface
    const bool contact = z < 0.0;
    EXPECT_FALSE(g.update(z, z + 0.0005, contact)) << k << ": " << g.reason();  // a constant 0.5 mm offset is fine
  }
  EXPECT_TRUE(g.touched());
  EXPECT_NEAR(g.actualAmount(), g.referenceAmount(), 1e-9);
}

TEST(SteppingGuard, TripsWhenTheActualAmountDeparts) {
  SteppingGuard g({0.012, 0.002});
  EXPECT_FALSE(g.update(0.0, 0.0, true));
  EXPECT_FALSE(g.update(-0.004, -0.003, true));  // 1 mm behind
  EXPECT_TRUE(g.update(-0.006, -0.0035, true));  // 2.5 mm behind
  EXPECT_NE(g.reason().find("departed"), std::string::npos) << g.reason();
  EXPECT_TRUE(g.update(-0.006, -0.006, true)) << "stays tripped";
  g.reset();
  EXPECT_FALSE(g.tripped());
}

TEST(SteppingGuard, TripsWhenTheSoleSinksPastTheReference) {
  SteppingGuard g({0.012, 0.002});
  g.update(0.0, 0.0, true);
  // A force-controlled sole keeps going down: the reference stops at 12 mm.
  bool tripped = false;
  double at = 0.0;
  for (int k = 1; k <= 300 && !tripped; ++k) {
    at = -0.0001 * k;
    tripped = g.update(at, at, true);
  }
  EXPECT_TRUE(tripped);
  EXPECT_NEAR(-at, 0.014, 0.0002);
  EXPECT_NE(g.reason().find("sank"), std::string::npos) << g.reason();
}

TEST(SteppingGuard, RejectsBadParameters) {
  EXPECT_THROW(SteppingGuard({0.0, 0.002}), std::invalid_argument);
  EXPECT_THROW(SteppingGuard({0.01, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace safe_locomotion::control

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
