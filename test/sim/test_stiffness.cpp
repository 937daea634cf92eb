// A sole pressed quasi-statically into a foothold of true stiffness k_true measures, as force over
// the kinematic sole displacement, the series stiffness 1/k = 1/k_true + 1/k_robot
// (docs/simulation.md). The robot hangs in a test rig (base welded) and lowers its left leg.
#include "safe_locomotion/sim/contact_model.hpp"
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace safe_locomotion::sim {
namespace {

// True stiffness that makes a Table III whole-contact value k_table [N/m] with k_robot = 3.4e4 N/m:
// 1/k_true = 1/k_table - 1/k_robot.
constexpr double trueStiffnessFor(double k_table) { return 1.0 / (1.0 / k_table - 1.0 / 3.4e4); }

struct Foothold {
  const char* name;
  double k_true;   // [N/m]
  const char* solver;
  double k_paper;  // Table III whole-contact value it should reproduce [N/m]; 0 = none
};

std::ostream& operator<<(std::ostream& os, const Foothold& f) { return os << f.name; }

class SeriesStiffness : public ::testing::TestWithParam<Foothold> {};

TEST_P(SeriesStiffness, MatchesSeriesCombination) {
  const Foothold& f = GetParam();
  SimConfig config = test::quietConfig();
  config.solver = f.solver;
  config.start_clearance = 0.02;  // the rig holds the right sole 2 cm above the floor
  test::liftLeftLeg(config);  // the left sole ~5 cm higher
  scenario::Scenario scene = test::flatScenario();
  scene.materials["probe"] = test::material("probe", 7, f.k_true, 2.0e3, 0.8);
  // A slab under the left sole only, its top a few cm below the sole.
  const double top = 0.03;
  scene.objects.push_back(test::box("probe_slab", "probe", {0.40, 0.20, top}, {0.02, 0.12, 0.5 * top}));
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, scene);
  sim.setBaseFixed(true);
  sim.run(0.2);
  ASSERT_GT(sim.linkPose("l_sole").translation().z(), top + 0.02) << f.name;
  ASSERT_EQ(sim.soleContactCount()[0], 0) << f.name;

  const double gap = sim.linkPose("l_sole").translation().z() - top;
  const test::Sample a = test::pressTo(sim, gap + 0.004);
  const test::Sample b = test::pressTo(sim, gap + 0.010);
  ASSERT_EQ(sim.soleContactCount()[0], config.robot.sole.grid_x * config.robot.sole.grid_y) << f.name;
  ASSERT_GT(a.force, 10.0) << f.name << ": not in contact at the first depth";
  const double measured = (b.force - a.force) / (a.height - b.height);
  const double expected = series(f.k_true, sim.robotStiffness());
  EXPECT_NEAR(measured / expected, 1.0, 0.05)
      << f.name << ": measured " << measured << " N/m, series " << expected << " N/m (k_true " << f.k_true
      << ", k_robot " << sim.robotStiffness() << "), forces " << a.force << " / " << b.force << " N";
  if (f.k_paper > 0.0) {
    EXPECT_NEAR(measured / f.k_paper, 1.0, 0.05) << f.name << ": measured " << measured << " N/m vs Table III";
  }
  EXPECT_FALSE(sim.fallen());
}

INSTANTIATE_TEST_SUITE_P(TableIII, SeriesStiffness,
                         ::testing::Values(Foothold{"metal_frame", trueStiffnessFor(2.72e4), "quickstep", 2.72e4},
                                           Foothold{"board", trueStiffnessFor(1.41e4), "quickstep", 1.41e4},
                                           Foothold{"sponge", trueStiffnessFor(9.79e3), "quickstep", 9.79e3},
                                           Foothold{"hard_floor", 1.0e6, "quickstep", 0.0},
                                           Foothold{"sponge_worldstep", trueStiffnessFor(9.79e3), "world", 9.79e3}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RobotStiffness, IsTheDesignValue) {
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), test::quietConfig(), test::flatScenario());
  EXPECT_NEAR(sim.robotStiffness(), 3.4e4, 0.01 * 3.4e4);
}

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
