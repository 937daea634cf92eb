// The shipped worlds (config/worlds/*.yaml) load into the simulator: the robot stands in each,
// the cameras see only the world's materials, and on the Table III bench the sole measures the
// paper's whole-contact stiffness, less at half and edge contact.
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/contact_model.hpp"
#include "safe_locomotion/sim/simulator.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace safe_locomotion::sim {
namespace {

class ShippedWorld : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedWorld, RobotStandsAndCamerasSeeItsMaterials) {
  const std::string path = std::string("config/worlds/") + GetParam() + ".yaml";
  const scenario::Scenario scene = scenario::loadScenario(path);
  SimConfig config;  // shipped defaults, noise on
  config.cameras_enabled = true;
  Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, scene);
  sim.run(2.0);
  EXPECT_FALSE(sim.fallen()) << path;
  const double weight = sim.robotMass() * config.gravity;
  const double fz = sim.state().wrenches[0].force.z() + sim.state().wrenches[1].force.z();
  EXPECT_NEAR(fz / weight, 1.0, 0.01) << path;
  std::set<int> labels;
  for (const auto& [name, material] : scene.materials) labels.insert(material.label_id);
  labels.insert(kNoLabel);
  for (std::size_t c = 0; c < sim.cameraCount(); ++c) {
    const CameraFrame& frame = sim.cameraFrame(c);
    EXPECT_EQ(frame.sequence, 20u) << path << ": 10 Hz for 2 s";
    std::size_t valid = 0;
    for (std::size_t i = 0; i < frame.label.size(); ++i) {
      ASSERT_EQ(labels.count(frame.label[i]), 1u) << path << " camera " << c << " pixel " << i;
      valid += std::isfinite(frame.depth[i]) ? 1 : 0;
    }
    EXPECT_GT(valid, frame.depth.size() / 2) << path << " camera " << c;
  }
  // The robot starts where the scenario says.
  const Eigen::Vector3d mid = 0.5 * (sim.linkPose("l_sole").translation() + sim.linkPose("r_sole").translation());
  EXPECT_NEAR(mid.x(), scene.robot_start.x, 2e-3) << path;
  EXPECT_NEAR(mid.y(), scene.robot_start.y, 2e-3) << path;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld, ::testing::Values("flat", "fig6", "fig9", "table3_bench"));

struct BenchRow {
  const char* block;   // object in table3_bench.yaml
  double whole_paper;  // Table III whole contact [N/m]
};

std::ostream& operator<<(std::ostream& os, const BenchRow& r) { return os << r.block; }

class TableIIIBench : public ::testing::TestWithParam<BenchRow> {};

// Sole over the block whole (all 9 points), half (6) and at the edge (front row, 3).
TEST_P(TableIIIBench, WholeMatchesThePaperHalfAndEdgeLess) {
  const BenchRow& row = GetParam();
  scenario::Scenario scene = scenario::loadScenario("config/worlds/table3_bench.yaml");
  const scenario::Object* block = nullptr;
  for (const auto& o : scene.objects) block = o.name == row.block ? &o : block;
  ASSERT_NE(block, nullptr) << row.block;
  const Eigen::Vector3d c = block->pose.translation();
  const double top = c.z() + 0.5 * block->size.z();
  const double rear = c.x() - 0.5 * block->size.x();
  SimConfig config = test::quietConfig();
  config.start_clearance = 0.03;
  test::liftLeftLeg(config);
  double k[3] = {0, 0, 0};
  const double sole_x[3] = {c.x(), rear + 0.03, rear - 0.06};  // whole, half, edge
  for (int contact = 0; contact < 3; ++contact) {
    scene.robot_start = {sole_x[contact], c.y() - 0.10, 0.0};  // the left sole is 0.1 m left of the mid-point
    Simulator sim(RobotModel::fromFile(test::kUrdfPath), config, scene);
    sim.setBaseFixed(true);
    sim.run(0.1);
    const double gap = sim.linkPose("l_sole").translation().z() - top;
    ASSERT_GT(gap, 0.005) << row.block;
    const test::Sample a = test::pressTo(sim, gap + 0.004);
    const test::Sample b = test::pressTo(sim, gap + 0.010);
    const int expected_points[3] = {9, 6, 3};
    EXPECT_EQ(sim.soleContactCount()[0], expected_points[contact]) << row.block << " contact " << contact;
    k[contact] = (b.force - a.force) / (a.height - b.height);
    // Centre of pressure from the F/T wrench, which is about the sensor h = 6 cm above the sole:
    // tau_y = -h Fx - x Fz, so x_cop = (-tau_y - h Fx) / Fz ahead of the sensor. The sole centre is
    // 2 cm ahead of it; the contact points on the block are centred at the sole centre (whole),
    // 5.3 cm (half: middle and front rows) and 10.6 cm (edge: front row) ahead of it.
    // The sole's stiction holds its points where they touched the block while the welded rig's leg
    // pushes sideways (|Fx| up to half of Fz), and that friction's moment moves the pressure by up
    // to 1 cm; the three contacts stay 5 cm apart.
    const double h = 0.06;
    const double expected_cop[3] = {0.02, 0.02 + 0.053, 0.02 + 0.106};
    EXPECT_NEAR((-b.torque_y - h * b.force_x) / b.force, expected_cop[contact], 0.012)
        << row.block << " contact " << contact << " Fx " << b.force_x << " Fz " << b.force;
  }
  std::printf("# %s: whole %.3g, half %.3g, edge %.3g N/m\n", row.block, k[0], k[1], k[2]);
  EXPECT_NEAR(k[0] / row.whole_paper, 1.0, 0.05) << row.block << ": whole " << k[0] << " N/m";
  EXPECT_LT(k[1], 0.95 * k[0]) << row.block << ": half " << k[1] << " vs whole " << k[0];
  EXPECT_LT(k[2], 0.95 * k[1]) << row.block << ": edge " << k[2] << " vs half " << k[1];
}

INSTANTIATE_TEST_SUITE_P(Paper, TableIIIBench,
                         ::testing::Values(BenchRow{"metal_frame_block", 2.72e4}, BenchRow{"board_block", 1.41e4},
                                           BenchRow{"sponge_block", 9.79e3}),
                         [](const auto& info) { return std::string(info.param.block); });

}  // namespace
}  // namespace safe_locomotion::sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
