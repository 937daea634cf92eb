// Real-time factor of the CHIDORI simulation standing still, with and without both cameras, and
// the time of one camera frame. Last line: key=value pairs.
#include "safe_locomotion/scenario/scenario.hpp"
#include "safe_locomotion/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

using namespace safe_locomotion;

namespace {

double wallSeconds(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU time of this (single-threaded) process [s]: what the run costs on a core of its own, even
// when other jobs share the machine.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

scenario::Scenario benchScenario(const std::string& path) {
  if (std::filesystem::exists(path)) return scenario::loadScenario(path);
  std::printf("# %s not found, using a built-in floor with two blocks\n", path.c_str());
  scenario::Scenario s;
  s.name = "builtin";
  scenario::Material floor;
  floor.name = "floor";
  floor.stiffness = 1e6;
  s.materials["floor"] = floor;
  scenario::Material sponge;
  sponge.name = "sponge";
  sponge.label_id = 3;
  sponge.stiffness = 1.4e4;
  sponge.appearance.color = {0.9, 0.8, 0.1};
  sponge.appearance.texture = "noise";
  s.materials["sponge"] = sponge;
  for (int i = 0; i < 2; ++i) {
    scenario::Object o;
    o.name = "block" + std::to_string(i);
    o.size = {0.4, 0.4, 0.1};
    o.pose.translation() = Eigen::Vector3d(0.6 + 0.5 * i, 0.25 - 0.5 * i, 0.05);
    o.material = "sponge";
    s.objects.push_back(o);
  }
  return s;
}

}  // namespace

// Standing run of `seconds` without cameras: wall time per step [us] and the worst relative error
// of Fz_l + Fz_r against M g after the first second.
struct PhysicsRun {
  double us_per_step{0.0};  ///< CPU time per step
  double rtf{0.0};          ///< simulated / wall seconds
  double rtf_cpu{0.0};      ///< simulated / CPU seconds
  double weight_error{0.0};
  bool fallen{false};
};

PhysicsRun standPhysics(const sim::RobotModel& model, sim::SimConfig config, const scenario::Scenario& scene,
                        double seconds) {
  config.cameras_enabled = false;
  sim::Simulator sim(model, config, scene);
  PhysicsRun run;
  const double weight = sim.robotMass() * config.gravity;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpuSeconds();
  while (sim.time() < seconds) {
    sim.step();
    if (sim.time() > 1.0) {
      const double fz = sim.state().wrenches[0].force.z() + sim.state().wrenches[1].force.z();
      run.weight_error = std::max(run.weight_error, std::abs(fz - weight) / weight);
    }
  }
  const double wall = wallSeconds(start);
  const double cpu = cpuSeconds() - cpu_start;
  run.us_per_step = 1e6 * cpu / static_cast<double>(sim.stepCount());
  run.rtf = sim.time() / wall;
  run.rtf_cpu = sim.time() / cpu;
  run.fallen = sim.fallen();
  return run;
}

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const std::string world = argc > 2 ? argv[2] : root + "/config/worlds/fig9.yaml";
  const double sim_seconds = argc > 3 ? std::stod(argv[3]) : 5.0;
  const scenario::Scenario scene = benchScenario(world);
  const sim::RobotModel model = sim::RobotModel::fromFile(root + "/urdf/chidori.urdf");
  sim::SimConfig config;

  // Solver settings side by side: cost against F/T accuracy (the default first).
  struct Variant {
    const char* name;
    const char* solver;
    int iterations;
    int grid;
    bool universal_joints;
  };
  const Variant variants[] = {
      {"default", config.solver.c_str(), config.iterations, config.robot.sole.grid_x, config.universal_joints},
      {"quickstep_50_hinges_only", "quickstep", 50, 3, false},
      {"quickstep_50_grid2x2", "quickstep", 50, 2, true},
      {"quickstep_100", "quickstep", 100, 3, true},
      {"quickstep_20", "quickstep", 20, 3, true},
      {"worldstep", "world", config.iterations, 3, true}};
  PhysicsRun baseline;
  for (const Variant& v : variants) {
    sim::SimConfig c = config;
    c.solver = v.solver;
    c.iterations = v.iterations;
    c.robot.sole.grid_x = c.robot.sole.grid_y = v.grid;
    c.universal_joints = v.universal_joints;
    const PhysicsRun run = standPhysics(model, c, scene, sim_seconds);
    if (&v == &variants[0]) baseline = run;
    std::printf("# physics %-24s solver=%-9s iterations=%-3d grid=%dx%d universal=%d cpu_us_per_step=%7.1f "
                "rtf_cpu=%6.2f rtf_wall=%6.2f weight_error=%.4f%% fallen=%d\n",
                v.name, v.solver, v.iterations, v.grid, v.grid, v.universal_joints, run.us_per_step, run.rtf_cpu,
                run.rtf, 100 * run.weight_error, run.fallen);
  }
  const double rtf_no_cameras = baseline.rtf_cpu;
  const double rtf_no_cameras_wall = baseline.rtf;
  const double us_per_step = baseline.us_per_step;

  config.cameras_enabled = true;
  sim::Simulator cameras(model, config, scene);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpuSeconds();
  cameras.run(sim_seconds);
  const double rtf_cameras_wall = sim_seconds / wallSeconds(start);
  const double rtf_cameras = sim_seconds / (cpuSeconds() - cpu_start);
  std::uint64_t frames = 0;
  for (std::size_t i = 0; i < cameras.cameraCount(); ++i) frames += cameras.cameraFrame(i).sequence;
  // Frame time on its own: CPU time of 40 renders, alternating the cameras.
  const double render_start = cpuSeconds();
  const int renders = cameras.cameraCount() ? 40 : 0;
  for (int i = 0; i < renders; ++i) cameras.renderCamera(static_cast<std::size_t>(i) % cameras.cameraCount());
  const double camera_frame_ms = renders ? 1e3 * (cpuSeconds() - render_start) / renders : 0.0;

  const sim::CameraIntrinsics k = cameras.cameraCount() ? cameras.cameraFrame(0).intrinsics : sim::CameraIntrinsics{};
  std::printf("# scenario=%s sim_seconds=%.1f step=%.4f s solver=%s iterations=%d grid=%dx%d fallen=%d\n",
              scene.name.c_str(), sim_seconds, config.time_step, config.solver.c_str(), config.iterations,
              config.robot.sole.grid_x, config.robot.sole.grid_y, cameras.fallen());
  std::printf("# cameras=%zu at %dx%d, %llu frames; goals: rtf_cameras >= 10, rtf_no_cameras >= 20\n",
              cameras.cameraCount(), k.width, k.height, static_cast<unsigned long long>(frames));
  std::printf("# rtf_* are simulated seconds per CPU second of this single-threaded process (a core of its own);\n"
              "# wall-clock values on this machine, shared with other jobs: rtf_cameras_wall=%.2f "
              "rtf_no_cameras_wall=%.2f\n",
              rtf_cameras_wall, rtf_no_cameras_wall);
  std::printf("rtf_cameras=%.2f rtf_no_cameras=%.2f camera_frame_ms=%.3f physics_us_per_step=%.1f "
              "weight_error_pct=%.4f rtf_cameras_wall=%.2f rtf_no_cameras_wall=%.2f\n",
              rtf_cameras, rtf_no_cameras, camera_frame_ms, us_per_step, 100 * baseline.weight_error,
              rtf_cameras_wall, rtf_no_cameras_wall);
  return 0;
}
