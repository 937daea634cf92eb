// Foothold ascertainment benchmark (run a Release build from the package root): one ascertainment
// of the board block (whole contact, config/worlds/table3_bench.yaml's material) in simulation, timed,
// with the shipped configuration (the paper's 5 s windows) and with a fast profile (1 s wait and check,
// 2.5 s step on and off, faster shifts). For each: the wall time of the whole seven-stage motion and of the four press phases
// (step on, wait, check, step off), the simulated time, and k against the simulator's own series
// stiffness 1/k = 1/k_true + 1/k_robot. Best of three runs. The last line is key=value pairs.
#include "ascertainment_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace sc = safe_locomotion::control;
namespace wt = safe_locomotion::walking_test;

namespace {

struct Figures {
  double wall{1e9}, press_wall{1e9}, sim{0.0}, k{0.0}, k_series{0.0};
  bool ok{false};
  double errorPct() const { return 100.0 * std::abs(k / k_series - 1.0); }
};

Figures measure(const sc::AscertainmentConfig& config, const char* material) {
  Figures best;
  for (int run = 0; run < 3; ++run) {
    double surface = 0.0, k_true = 0.0;
    wt::AscertainmentRig rig(wt::pressScene(material, wt::ContactArea::kWhole, &surface, &k_true), &config);
    if (!rig.standUp()) return best;
    const wt::AscertainmentRun r = rig.ascertain(safe_locomotion::Leg::kRight, wt::pressTarget(surface), config.method);
    if (!r.outcome.status.isOk() || r.fallen) {
      std::printf("  run %d: %s%s\n", run, r.outcome.status.message.c_str(), r.fallen ? " (fell)" : "");
      return best;
    }
    best.ok = true;
    best.sim = r.sim_seconds;
    best.k = r.outcome.estimate.stiffness;
    best.k_series = 1.0 / (1.0 / k_true + 1.0 / rig.sim().robotStiffness());
    best.wall = std::min(best.wall, r.wall_seconds);
    best.press_wall = std::min(best.press_wall, r.check_wall_seconds);
  }
  return best;
}

}  // namespace

// --repeat N: N trials per material (whole contact, shipped configuration), each with its own
// simulator noise seed; prints k per trial and the spread, 1.4826 MAD, per material. Exit 0 when
// every trial succeeded and every spread is <= 2 % of the median.
int repeat(int n) {
  sc::AscertainmentConfig config;
  sc::loadAscertainmentConfig(wt::kAscertainmentConfig, config);
  bool ok = true;
  const char* only = std::getenv("ASCERTAINMENT_REPEAT_ONLY");  // one material (while tuning)
  for (const char* material : {"metal_frame", "board", "sponge"}) {
    if (only && std::string(only) != material) continue;
    std::vector<double> k;
    for (int seed = 1; seed <= n; ++seed) {
      setenv("WALKING_TEST_SEED", std::to_string(seed).c_str(), 1);
      double surface = 0.0, k_true = 0.0;
      wt::AscertainmentRig rig(wt::pressScene(material, wt::ContactArea::kWhole, &surface, &k_true), &config);
      if (!rig.standUp()) {
        std::printf("%s seed %d: did not stand\n", material, seed);
        ok = false;
        continue;
      }
      const wt::AscertainmentRun r = rig.ascertain(safe_locomotion::Leg::kRight, wt::pressTarget(surface), config.method);
      if (!r.outcome.status.isOk() || r.fallen) {
        std::printf("%s seed %d: %s%s\n", material, seed, r.outcome.status.message.c_str(), r.fallen ? " (fell)" : "");
        ok = false;
        continue;
      }
      k.push_back(r.outcome.estimate.stiffness);
      std::printf("%s seed %d: k %.5g N/m\n", material, seed, k.back());
    }
    if (k.empty()) continue;
    std::vector<double> sorted = k;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    std::vector<double> deviation;
    for (double v : k) deviation.push_back(std::abs(v - median));
    std::sort(deviation.begin(), deviation.end());
    const double spread = 1.4826 * deviation[deviation.size() / 2];
    std::printf("repeat %s: %zu/%d ok, median k %.5g N/m, spread (1.4826 MAD) %.3g N/m = %.2f %%, range %.5g-%.5g\n", material,
                k.size(), n, median, spread, 100.0 * spread / median, sorted.front(), sorted.back());
    ok = ok && static_cast<int>(k.size()) == n && spread <= 0.02 * median;
  }
  return ok ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--repeat") return repeat(argc >= 3 ? std::atoi(argv[2]) : 20);
  sc::AscertainmentConfig paper;
  sc::loadAscertainmentConfig(wt::kAscertainmentConfig, paper);
  sc::AscertainmentConfig fast = paper;
  fast.motion.step_on_time = 2.5;
  fast.motion.wait_time = 1.0;
  fast.motion.check_time = 1.0;
  fast.motion.step_off_time = 2.5;
  fast.motion.cog_speed = 0.1;
  fast.motion.swing_speed = 0.15;
  fast.motion.settle_time = 0.3;
  const char* material = "board";
  const Figures a = measure(paper, material);
  const Figures b = measure(fast, material);
  std::printf("profile  windows  wall/motion  wall/press  sim/motion  k [N/m]  series [N/m]  error\n");
  std::printf("paper    5 s      %6.2f s    %6.2f s   %6.1f s   %8.4g %9.4g  %5.2f %%\n", a.wall, a.press_wall, a.sim, a.k, a.k_series,
              a.errorPct());
  std::printf("fast     1 s      %6.2f s    %6.2f s   %6.1f s   %8.4g %9.4g  %5.2f %%\n", b.wall, b.press_wall, b.sim, b.k, b.k_series,
              b.errorPct());
  std::printf("wall_s_per_check=%.3f sim_s_per_check=%.2f k_error_pct=%.2f fast_wall_s_per_check=%.3f fast_sim_s_per_check=%.2f "
              "fast_k_error_pct=%.2f press_wall_s=%.3f fast_press_wall_s=%.3f\n",
              a.wall, a.sim, a.errorPct(), b.wall, b.sim, b.errorPct(), a.press_wall, b.press_wall);
  return a.ok && b.ok ? 0 : 1;
}
