// Real-time factor of the CHIDORI simulation standing still, with and without both cameras (wall
// clock and CPU), solver and contact variants against the first shipped setting, and the time of
// one camera frame; the default is the shipped one (whole-body contact and the sensor models on).
// Last line: key=value pairs. `sim_bench [root] [world] [seconds] [--shipped-only]`: the last runs the
// shipped setting without cameras alone (about a second), for benches that sample it repeatedly.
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

// CPU time of this process, all threads [s]: what the run costs on cores of its own, even when
// other jobs share the machine.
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

// Standing run of `seconds` with both cameras at their rates: real-time factors, wall and CPU.
struct CameraRun {
  double rtf{0.0};      ///< simulated / wall seconds
  double rtf_cpu{0.0};  ///< simulated / CPU seconds of all threads
  std::uint64_t frames{0};
  bool fallen{false};
};

CameraRun standCameras(const sim::RobotModel& model, sim::SimConfig config, const scenario::Scenario& scene,
                       double seconds) {
  config.cameras_enabled = true;
  sim::Simulator sim(model, config, scene);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpuSeconds();
  sim.run(seconds);
  CameraRun run;
  run.rtf = seconds / wallSeconds(start);
  run.rtf_cpu = seconds / (cpuSeconds() - cpu_start);
  for (std::size_t i = 0; i < sim.cameraCount(); ++i) run.frames += sim.cameraFrame(i).sequence;
  run.fallen = sim.fallen();
  return run;
}

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const std::string world = argc > 2 ? argv[2] : root + "/config/worlds/fig9.yaml";
  const double sim_seconds = argc > 3 ? std::stod(argv[3]) : 5.0;
  const bool shipped_only = argc > 4 && std::string(argv[4]) == "--shipped-only";
  const scenario::Scenario scene = benchScenario(world);
  const sim::RobotModel model = sim::RobotModel::fromFile(root + "/urdf/chidori.urdf");
  sim::SimConfig config;
  if (shipped_only) {
    const PhysicsRun run = standPhysics(model, config, scene, sim_seconds);
    std::printf("rtf_no_cameras=%.2f rtf_no_cameras_cpu=%.2f physics_us_per_step=%.1f fallen=%d\n", run.rtf, run.rtf_cpu,
                run.us_per_step, run.fallen);
    return 0;
  }

  // Solver and contact settings side by side: cost against F/T accuracy. "before" is the setting
  // this simulator shipped with first (quickstep 50 iterations, all 3 x 3 sole points, cameras
  // rendered inside the step); ratios are its CPU time per step over the variant's, same run.
  struct Variant {
    const char* name;
    const char* solver;
    int iterations;
    double w;
    int grid;
    bool reduction;
    bool universal_joints;
    bool ball_joints;
    bool body_contacts;  ///< whole-body contact (false: the soles alone touch, as before it)
  };
  const Variant variants[] = {
      {"before", "quickstep", 50, 1.3, 3, false, true, false, false},
      {"default", config.solver.c_str(), config.iterations, config.over_relaxation, config.robot.sole.grid_x,
       config.contact_reduction, config.universal_joints, config.ball_joints, config.body_contacts},
      {"default_soles_only", config.solver.c_str(), config.iterations, config.over_relaxation, config.robot.sole.grid_x,
       config.contact_reduction, config.universal_joints, config.ball_joints, false},
      {"20it_no_ball", "quickstep", 20, 1.3, 3, true, true, false, true},
      {"50it_reduced", "quickstep", 50, 1.3, 3, true, true, true, true},
      {"20it_no_reduction", "quickstep", 20, 1.3, 3, false, true, true, true},
      {"20it_grid2x2", "quickstep", 20, 1.3, 2, false, true, true, true},
      {"20it_w1.0", "quickstep", 20, 1.0, 3, true, true, true, true},
      {"20it_w1.6", "quickstep", 20, 1.6, 3, true, true, true, true},
      {"20it_hinges_only", "quickstep", 20, 1.3, 3, true, false, false, true},
      {"15it", "quickstep", 15, 1.3, 3, true, true, true, true},
      {"10it", "quickstep", 10, 1.3, 3, true, true, true, true},
      {"worldstep", "world", 20, 1.3, 3, true, true, true, true}};
  PhysicsRun before;
  PhysicsRun baseline;
  for (const Variant& v : variants) {
    sim::SimConfig c = config;
    c.solver = v.solver;
    c.iterations = v.iterations;
    c.over_relaxation = v.w;
    c.robot.sole.grid_x = c.robot.sole.grid_y = v.grid;
    c.contact_reduction = v.reduction;
    c.universal_joints = v.universal_joints;
    c.ball_joints = v.ball_joints;
    c.body_contacts = v.body_contacts;
    const PhysicsRun run = standPhysics(model, c, scene, sim_seconds);
    if (&v == &variants[0]) before = run;
    if (&v == &variants[1]) baseline = run;
    std::printf("# physics %-18s solver=%-9s it=%-3d w=%.1f grid=%dx%d reduction=%d universal=%d ball=%d "
                "body=%d cpu_us_per_step=%6.1f speedup_vs_before=%5.2f rtf_cpu=%6.2f rtf_wall=%6.2f weight_error=%.3f%% "
                "fallen=%d\n",
                v.name, v.solver, v.iterations, v.w, v.grid, v.grid, v.reduction, v.universal_joints,
                v.ball_joints, v.body_contacts, run.us_per_step, before.us_per_step / run.us_per_step, run.rtf_cpu, run.rtf,
                100 * run.weight_error, run.fallen);
  }

  // Cameras: the first setting (rendered inside the step), today's physics with the cameras in
  // the step, and today's default (rendered on a worker thread during camera_latency).
  sim::SimConfig before_config = config;
  before_config.iterations = 50;
  before_config.contact_reduction = false;
  before_config.ball_joints = false;
  before_config.camera_latency = 0.0;
  sim::SimConfig sync_config = config;
  sync_config.camera_latency = 0.0;
  const CameraRun cameras_before = standCameras(model, before_config, scene, sim_seconds);
  const CameraRun cameras_sync = standCameras(model, sync_config, scene, sim_seconds);
  const CameraRun cameras_async = standCameras(model, config, scene, sim_seconds);
  const struct {
    const char* name;
    const CameraRun& run;
    double latency;
  } camera_runs[] = {{"before", cameras_before, 0.0}, {"in_step", cameras_sync, 0.0},
                     {"default", cameras_async, config.camera_latency}};
  for (const auto& c : camera_runs) {
    std::printf("# cameras %-8s latency=%.3f s frames=%llu rtf_wall=%6.2f (x%.2f vs before) rtf_cpu=%6.2f "
                "(x%.2f vs before) fallen=%d\n",
                c.name, c.latency, static_cast<unsigned long long>(c.run.frames), c.run.rtf,
                c.run.rtf / cameras_before.rtf, c.run.rtf_cpu, c.run.rtf_cpu / cameras_before.rtf_cpu, c.run.fallen);
  }

  // Frame time on its own: CPU time of 40 renders, alternating the cameras.
  config.cameras_enabled = true;
  sim::Simulator cameras(model, config, scene);
  cameras.run(0.5);
  const double render_start = cpuSeconds();
  const int renders = cameras.cameraCount() ? 40 : 0;
  for (int i = 0; i < renders; ++i) cameras.renderCamera(static_cast<std::size_t>(i) % cameras.cameraCount());
  const double camera_frame_ms = renders ? 1e3 * (cpuSeconds() - render_start) / renders : 0.0;

  // Wall clock the worker thread allows on two free cores (this machine is shared, so the measured
  // wall figure mostly shows the other jobs): per camera period of P steps, a capture L steps
  // before publication overlaps L steps of physics with the render R of all cameras, then the
  // main thread waits for the render: period = max(L s, R) + (P - L) s, with s the physics CPU
  // time per step and R the CPU time of the frames, both measured above.
  const double rate = config.robot.cameras.empty() ? 10.0 : config.robot.cameras[0].rate;
  const double period_steps = 1.0 / (rate * config.time_step);
  const double lead = cameras.cameraCount() ? static_cast<double>(cameras.cameraLatencySteps(0)) : 0.0;
  const double step_s = 1e-6 * baseline.us_per_step;
  const double render_s = 1e-3 * camera_frame_ms * static_cast<double>(cameras.cameraCount());
  const double rtf_cameras_2core = 1.0 / (rate * (std::max(lead * step_s, render_s) + (period_steps - lead) * step_s));
  const double rtf_cameras_1core = 1.0 / (rate * (period_steps * step_s + render_s));

  const sim::CameraIntrinsics k = cameras.cameraCount() ? cameras.cameraFrame(0).intrinsics : sim::CameraIntrinsics{};
  std::printf("# scenario=%s sim_seconds=%.1f step=%.4f s solver=%s iterations=%d w=%.1f grid=%dx%d reduction=%d "
              "camera_latency=%.3f s\n",
              scene.name.c_str(), sim_seconds, config.time_step, config.solver.c_str(), config.iterations,
              config.over_relaxation, config.robot.sole.grid_x, config.robot.sole.grid_y, config.contact_reduction,
              config.camera_latency);
  std::printf("# cameras=%zu at %dx%d; goals (wall clock): rtf_cameras >= 10, rtf_no_cameras >= 20\n",
              cameras.cameraCount(), k.width, k.height);
  std::printf("# rtf_cameras / rtf_no_cameras are wall clock (the goal); *_cpu are simulated seconds per CPU\n"
              "# second of all this process's threads, what a run costs on cores of its own when others share\n"
              "# the machine. Before: rtf_cameras_wall=%.2f rtf_no_cameras_wall=%.2f rtf_cameras_cpu=%.2f "
              "rtf_no_cameras_cpu=%.2f physics_us_per_step=%.1f\n",
              cameras_before.rtf, before.rtf, cameras_before.rtf_cpu, before.rtf_cpu, before.us_per_step);
  std::printf("# from the CPU figures: rtf_cameras on two free cores (worker thread, latency %.0f steps) = %.2f, "
              "on one core = %.2f\n",
              lead, rtf_cameras_2core, rtf_cameras_1core);
  std::printf("rtf_cameras=%.2f rtf_no_cameras=%.2f camera_frame_ms=%.3f physics_us_per_step=%.1f "
              "weight_error_pct=%.4f rtf_cameras_cpu=%.2f rtf_no_cameras_cpu=%.2f speedup_cameras=%.2f "
              "speedup_no_cameras=%.2f rtf_cameras_2core_estimate=%.2f colliding_links=%zu force_noise_n=%.2f\n",
              cameras_async.rtf, baseline.rtf, camera_frame_ms, baseline.us_per_step, 100 * baseline.weight_error,
              cameras_async.rtf_cpu, baseline.rtf_cpu, cameras_async.rtf / cameras_before.rtf, baseline.rtf / before.rtf,
              rtf_cameras_2core, cameras.collidingLinks(), config.force_noise);
  return 0;
}
