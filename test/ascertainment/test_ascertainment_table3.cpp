// Paper Table III in simulation: the robot presses its right sole on metal frame, board and sponge
// with whole, half and edge contact (Fig. 8), with the paper's 5 s windows and the combined balance
// method. Measured k orders metal > board > sponge at every contact area and whole > half > edge for
// every material; whole contact is within 25 % of the paper's 2.72e4 / 1.41e4 / 9.79e3 N/m and within
// 3 % of the simulator's own series stiffness 1/k = 1/k_true + 1/k_robot. The robot never falls.
#include "ascertainment_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>

namespace safe_locomotion::walking_test {
namespace {

struct Measured {
  double k{0.0}, k_series{0.0}, dF{0.0}, dP{0.0};
};

Measured press(const std::string& material, ContactArea area) {
  double surface = 0.0, k_true = 0.0;
  AscertainmentRig rig(pressScene(material, area, &surface, &k_true));
  EXPECT_TRUE(rig.standUp()) << material;
  const AscertainmentRun run = rig.ascertain(Leg::kRight, pressTarget(surface), sc::BalanceMethod::kPositionAndForce);
  EXPECT_TRUE(run.start.isOk()) << run.start.message;
  EXPECT_TRUE(run.outcome.status.isOk()) << material << " " << toString(area) << ": " << run.outcome.status.message;
  EXPECT_FALSE(run.fallen) << material << " " << toString(area);
  EXPECT_LT(run.end_sole_error, 0.01) << "the foot is back where it started";
  if (const char* dump = std::getenv("ASCERTAINMENT_DUMP")) {
    const std::string path = std::string(dump) + material + "_" + toString(area) + ".csv";
    if (FILE* f = std::fopen(path.c_str(), "w")) {
      std::fprintf(f, "t,stage,force,position,reference_force,zmp_x,zmp_y\n");
      for (const sc::AscertainmentSample& s : run.samples)
        std::fprintf(f, "%.4f,%d,%.4f,%.6f,%.4f,%.5f,%.5f\n", s.time, static_cast<int>(s.stage), s.force, s.position,
                     s.reference_force, s.zmp_offset.x(), s.zmp_offset.y());
      std::fclose(f);
    }
  }
  Measured m;
  m.k = run.outcome.estimate.stiffness;
  m.k_series = 1.0 / (1.0 / k_true + 1.0 / rig.sim().robotStiffness());
  m.dF = run.outcome.estimate.delta_force;
  m.dP = run.outcome.estimate.delta_position;
  std::printf("%-12s %-6s dF %6.1f N  dP %6.2f mm  k %9.4g N/m  (series %9.4g, %+5.1f %%)  wall %.1f s, sim %.1f s\n",
              material.c_str(), toString(area), m.dF, m.dP * 1e3, m.k, m.k_series, 100.0 * (m.k / m.k_series - 1.0),
              run.wall_seconds, run.sim_seconds);
  return m;
}

TEST(TableIII, StiffnessOrdersByMaterialAndContactArea) {
  const char* materials[3] = {"metal_frame", "board", "sponge"};
  const double paper_whole[3] = {2.72e4, 1.41e4, 9.79e3};
  const ContactArea areas[3] = {ContactArea::kWhole, ContactArea::kHalf, ContactArea::kEdge};
  const char* only = std::getenv("TABLE3_ONLY");  // e.g. "sponge" while tuning
  Measured m[3][3];
  for (int i = 0; i < 3; ++i) {
    if (only && std::string(only) != materials[i]) continue;
    for (int j = 0; j < 3; ++j) m[i][j] = press(materials[i], areas[j]);
  }
  for (int i = 0; i < 3; ++i) {
    if (only && std::string(only) != materials[i]) continue;
    EXPECT_NEAR(m[i][0].k / paper_whole[i], 1.0, 0.25) << materials[i] << " whole: " << m[i][0].k << " N/m";
    EXPECT_NEAR(m[i][0].k / m[i][0].k_series, 1.0, 0.03) << materials[i] << " whole vs the simulator's series stiffness";
    EXPECT_GT(m[i][0].k, m[i][1].k) << materials[i] << ": whole > half";
    EXPECT_GT(m[i][1].k, m[i][2].k) << materials[i] << ": half > edge";
  }
  if (only) return;
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(m[0][j].k, m[1][j].k) << toString(areas[j]) << ": metal frame > board";
    EXPECT_GT(m[1][j].k, m[2][j].k) << toString(areas[j]) << ": board > sponge";
  }
}

}  // namespace
}  // namespace safe_locomotion::walking_test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
