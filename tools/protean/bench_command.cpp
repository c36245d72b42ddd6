// protean bench: what a run costs against the physics engine's own floor, where the time
// goes, and the other figures the README quotes. Benchmarks print figures; they never
// pass or fail.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "sim/bench/bare_loop.hpp"
#include "sim/bench/rigid_body_robot.hpp"
#include "sim/engine/robot_world.hpp"
#include "sim/metrics/statistics.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/sensor/range_sensor.hpp"
#include "tools/protean/bench_options.hpp"
#include "tools/protean/bench_scaling_world.hpp"
#include "tools/protean/bench_team.hpp"
#include "tools/protean/child_process.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct PipelineFigures {
  std::vector<double> bare_rtf, pipeline_rtf, ratio;
  std::vector<double> bare_ms_per_sim_s, rigid_ms_per_sim_s, rigid_us_per_step, rigid_path_m, run_path_m;
  std::vector<sim::StepProfile> profiles;
};

/// The rate of the plain rigid-body robot the multibody model is measured against: the
/// rate such a robot needs (its light wheels on hinges converge slowly below it).
constexpr std::int64_t kRigidBodyRobotHz = 240;

/// One run of `scenario` into `out_dir`, as `protean run` makes it: no profile, no hook.
sim::RunResult plain_run(const sim::Scenario& scenario, const fs::path& out_dir, controllers::Pose2* end = nullptr) {
  sim::Simulation simulation(scenario);
  sim::RunOptions run;
  run.out_dir = out_dir;
  const sim::RunResult result = simulation.run(run);
  if (end != nullptr) *end = simulation.engine().pose();
  return result;
}

/// `world` on Bullet for `duration_s`, its frame hook called every physics step (where
/// the wheel torques are collected for the bare loop to replay).
sim::Scenario replay_scenario(const BenchOptions& options, const std::string& world, double duration_s) {
  std::vector<std::string> overrides = options.overrides;
  overrides.push_back("mission.laps=0");
  overrides.push_back("duration_s=" + std::to_string(duration_s));
  overrides.push_back("output.frame_rate_hz=" +
                      std::to_string(sim::scenario::load_scenario_file(world, options.overrides).physics.physics_hz));
  sim::Scenario scenario = sim::scenario::load_scenario_file(world, overrides);
  scenario.physics.engine = sim::EngineKind::bullet;  // the bare loop is Bullet's
  return scenario;
}

void bench_world(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  const sim::Scenario scenario = replay_scenario(options, world, options.duration_s);
  PipelineFigures f;
  bool retraced = true;
  for (int r = 0; r < options.repeat; ++r) {
    // A profiled run gives where the time goes and the wheel torques of every step; the
    // pipeline is timed in a plain run (the profile's clock reads and the hook cost a
    // run nothing), then the bare loop for as many steps: neighbours in time share the
    // machine's state.
    sim::StepProfile profile;
    sim::Simulation simulation(scenario);
    sim::RunOptions run;
    run.out_dir = out_dir;
    run.profile = &profile;
    std::vector<sim::bench::WheelTorques> torques;
    std::vector<sim::bench::WheelTargets> targets;
    const auto frames =
        static_cast<std::size_t>(options.duration_s * static_cast<double>(scenario.physics.physics_hz)) + 1;
    torques.reserve(frames);
    targets.reserve(frames);
    run.on_frame = [&torques, &targets](const sim::Simulation& s, double) {
      const auto left = s.engine().wheel(sim::WheelSide::left).value();
      const auto right = s.engine().wheel(sim::WheelSide::right).value();
      torques.push_back({left.torque_nm, right.torque_nm});
      targets.push_back({left.target_radps, right.target_radps});
    };
    const sim::RunResult profiled = simulation.run(run);
    controllers::Pose2 end;
    const sim::RunResult result = plain_run(scenario, out_dir, &end);
    const auto bare = sim::bench::run_bare_loop(scenario, torques);
    const auto rigid =
        sim::bench::run_rigid_body_robot(scenario, targets, scenario.physics.physics_hz, kRigidBodyRobotHz);
    f.bare_ms_per_sim_s.push_back(bare.wall_time_s / bare.sim_time_s * 1e3);
    f.rigid_ms_per_sim_s.push_back(rigid.ms_per_sim_s());
    f.rigid_us_per_step.push_back(rigid.us_per_step());
    f.rigid_path_m.push_back(rigid.path_m);
    f.run_path_m.push_back(result.path_length_m);
    const controllers::Pose2 profiled_end = simulation.engine().pose();
    retraced = retraced && bare.final_x_m == end.x_m && bare.final_y_m == end.y_m && profiled_end.x_m == end.x_m &&
               profiled_end.y_m == end.y_m && profiled.physics_steps == result.physics_steps;
    f.bare_rtf.push_back(bare.real_time_factor());
    f.pipeline_rtf.push_back(result.sim_time_s / result.wall_time_s);
    f.ratio.push_back(result.wall_time_s / bare.wall_time_s);
    f.profiles.push_back(profile);
  }
  const double steps = static_cast<double>(f.profiles.front().steps);
  auto per_step_us = [&](double sim::StepProfile::*slot) {
    std::vector<double> v;
    for (const auto& p : f.profiles) v.push_back(p.*slot / steps * 1e6);
    return median(v);
  };
  std::printf("%s (%.0f s simulated, %lld physics steps, median of %d)\n", fs::path(world).filename().c_str(),
              options.duration_s, static_cast<long long>(f.profiles.front().steps), options.repeat);
  std::printf("  (a) bare Bullet loop     %8.0f x real time\n", median(f.bare_rtf));
  std::printf("  (b) full pipeline        %8.0f x real time (every adversary on)\n", median(f.pipeline_rtf));
  // On a shared machine speed drifts within a measurement; the best of each is the
  // least disturbed, so the ratio of the best times is printed beside the median ratio.
  const double best_ratio = *std::max_element(f.bare_rtf.begin(), f.bare_rtf.end()) /
                            *std::max_element(f.pipeline_rtf.begin(), f.pipeline_rtf.end());
  std::printf("  ratio b/a                %8.3f median of pairs, %.3f of the best times\n", median(f.ratio),
              best_ratio);
  std::printf("  (a) retraced (b)'s path exactly: %s\n", retraced ? "yes" : "NO (the comparison is off)");
  // The model's own cost against the same robot in plain Bullet rigid bodies, per
  // simulated second (the two step at different rates), measured in the same runs.
  const double ours_ms = median(f.bare_ms_per_sim_s);
  const double rigid_ms = median(f.rigid_ms_per_sim_s);
  std::printf("  robot model, wall ms per simulated second (physics only, the same manoeuvres):\n");
  const std::string ours = "(a) our multibody at " + std::to_string(scenario.physics.physics_hz) + " Hz";
  const std::string theirs = "(r) plain rigid bodies at " + std::to_string(kRigidBodyRobotHz) + " Hz";
  const double ours_step_us = ours_ms * 1e3 / static_cast<double>(scenario.physics.physics_hz);
  std::printf("    %-32s %7.3f  (%.2f us a step)\n", ours.c_str(), ours_ms, ours_step_us);
  std::printf("    %-32s %7.3f  (%.2f us a step; drove %.1f m where (b) drove %.1f m)\n", theirs.c_str(), rigid_ms,
              median(f.rigid_us_per_step), median(f.rigid_path_m), median(f.run_path_m));
  // Like for like, per step; and per simulated second, each at the rate it needs.
  std::printf("    %-32s %7.3f  (below 1: ours costs less)\n", "ratio a/r per step",
              ours_step_us / median(f.rigid_us_per_step));
  std::printf("    %-32s %7.3f  (each at its own rate)\n", "ratio a/r per simulated second", ours_ms / rigid_ms);
  std::printf("  where (b) goes, microseconds per physics step (a profiled run):\n");
  std::printf("    physics (PI + Bullet)  %8.2f\n", per_step_us(&sim::StepProfile::physics_s));
  std::printf("    sense (ray casts)      %8.2f\n", per_step_us(&sim::StepProfile::sense_s));
  std::printf("    decide (controllers)   %8.2f\n", per_step_us(&sim::StepProfile::decide_s));
  std::printf("    observe (slip, checks) %8.2f\n", per_step_us(&sim::StepProfile::observe_s));
  std::printf("    hand rows and samples  %8.2f\n", per_step_us(&sim::StepProfile::record_s));
  std::printf(
      "    beside the loop        %8.2f  (rows and adversaries, on the recording thread; the loop\n"
      "                                     waited %.2f of the above for it)\n",
      per_step_us(&sim::StepProfile::beside_s), per_step_us(&sim::StepProfile::waiting_s));

  // The same runs on the kinematic engine (no frame hook: nothing to replay).
  sim::Scenario kinematic = scenario;
  kinematic.physics.engine = sim::EngineKind::kinematic;
  kinematic.output.frame_rate_hz = sim::OutputConfig{}.frame_rate_hz;
  std::vector<double> rtf, step_us, engine_us, beside_us, waiting_us;
  std::int64_t kinematic_hz = 0;
  for (int r = 0; r < options.repeat; ++r) {
    sim::StepProfile profile;
    {
      sim::Simulation simulation(kinematic);
      kinematic_hz = simulation.engine().step_hz();
      sim::RunOptions run;
      run.out_dir = out_dir;
      run.profile = &profile;
      simulation.run(run);
    }
    const sim::RunResult result = plain_run(kinematic, out_dir);
    rtf.push_back(result.real_time_factor());
    const double kinematic_steps = static_cast<double>(profile.steps);
    step_us.push_back(profile.total_s() / kinematic_steps * 1e6);
    engine_us.push_back((profile.physics_s + profile.sense_s) / kinematic_steps * 1e6);
    beside_us.push_back(profile.beside_s / kinematic_steps * 1e6);
    waiting_us.push_back(profile.waiting_s / kinematic_steps * 1e6);
  }
  std::printf(
      "  kinematic engine         %8.0f x real time (every adversary on), at %lld steps a second:\n"
      "                           the loop %.2f us a step (%.2f of it moving and sensing, %.2f waiting\n"
      "                           for the recording thread), beside it %.2f\n",
      median(rtf), static_cast<long long>(kinematic_hz), median(step_us), median(engine_us), median(waiting_us),
      median(beside_us));
}

/// Rays per second: every ray cast (Bullet's per-ray rayTest) against the culling scan,
/// at poses recorded from a run of the world.
void bench_sensor(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  std::vector<std::string> overrides = options.overrides;
  overrides.insert(overrides.end(), {"mission.laps=0", "duration_s=" + std::to_string(options.duration_s)});
  const sim::Scenario scenario = sim::scenario::load_scenario_file(world, overrides);
  std::vector<Eigen::Isometry3d> poses;
  {
    sim::Simulation simulation(scenario);
    sim::RunOptions run;
    run.out_dir = out_dir;
    run.on_frame = [&poses](const sim::Simulation& s, double) { poses.push_back(s.engine().chassis_transform()); };
    simulation.run(run);
  }
  sim::RobotWorld bodies(scenario);
  auto rate = [&](bool culling, std::int64_t& cast) {
    std::vector<double> rays_per_s;
    sim::RangeSensor sensor(scenario.sensor, 1);
    sensor.set_culling(culling);
    controllers::RangeScan scan;
    for (int r = 0; r < options.repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      for (const auto& X : poses) sensor.scan(bodies.physics().bullet(), X, 0.0, scan);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rays_per_s.push_back(static_cast<double>(poses.size() * scan.range_m.size()) / wall);
    }
    cast = sensor.rays_cast() / options.repeat;
    return median(rays_per_s);
  };
  std::int64_t cast_naive = 0, cast_culled = 0;
  const double naive = rate(false, cast_naive);
  const double culled = rate(true, cast_culled);
  const double total = static_cast<double>(poses.size() * static_cast<std::size_t>(scenario.sensor.ray_count));
  std::printf("%s sensor, %zu recorded poses x %lld rays (median of %d)\n", fs::path(world).filename().c_str(),
              poses.size(), static_cast<long long>(scenario.sensor.ray_count), options.repeat);
  std::printf("  every ray cast (Bullet rayTest)  %12.0f rays/s  (%.2f us a ray)\n", naive, 1e6 / naive);
  std::printf("  culling scan                     %12.0f rays/s  (%.1f %% of the rays cast)\n", culled,
              100.0 * static_cast<double>(cast_culled) / total);
}

/// How fast bare Bullet steps `world`'s robot (real-time factor): the torques of a run of
/// `duration_s` replayed on the bare loop (the median of three).
double bare_bullet_rtf(const BenchOptions& options, const std::string& world, const fs::path& out_dir,
                       double duration_s) {
  const sim::Scenario scenario = replay_scenario(options, world, duration_s);
  std::vector<double> rtf;
  for (int r = 0; r < 3; ++r) {
    std::vector<sim::bench::WheelTorques> torques;
    sim::Simulation simulation(scenario);
    sim::RunOptions run;
    run.out_dir = out_dir;
    run.on_frame = [&torques](const sim::Simulation& s, double) {
      torques.push_back(
          {s.engine().wheel(sim::WheelSide::left)->torque_nm, s.engine().wheel(sim::WheelSide::right)->torque_nm});
    };
    simulation.run(run);
    rtf.push_back(sim::bench::run_bare_loop(scenario, torques).real_time_factor());
  }
  return median(rtf);
}

/// The studies users wait on, each timed as a whole process: Table 1 with five seeds a
/// case on Bullet, beside the time bare Bullet alone needs for the same simulated time,
/// and the default strategies study (kinematic).
void bench_studies(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  const std::string name = fs::path(world).filename().string();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const fs::path table1_dir = out_dir / "table1-repeat5";
  std::vector<std::string> table1{"table1",   "--world", world,     "--repeat", "5",
                                  "--engine", "bullet",  "--quiet", "--out",    table1_dir.string()};
  for (const auto& o : options.overrides) table1.insert(table1.end(), {"--set", o});
  const ChildRun table = run_child(table1, out_dir / "table1-repeat5.log");
  double simulated_s = 0.0;
  int runs = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(table1_dir, ec)) {
    std::ifstream in(entry.path() / "summary.json");
    if (!in) continue;
    const auto summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded() || !summary.contains("sim_time_s")) continue;
    simulated_s += summary["sim_time_s"].get<double>();
    ++runs;
  }
  const double bare_rtf = bare_bullet_rtf(options, world, out_dir, 120.0);
  const double floor_s = bare_rtf > 0.0 ? simulated_s / bare_rtf : 0.0;
  std::printf(
      "%s table1 --repeat 5 (Bullet): %d runs, %.0f s simulated, in %.1f s wall on %u parallel jobs (status %d);\n"
      "  bare Bullet alone steps the same simulated time in %.1f s of one core (%.0f x real time), %.1f s on %u\n",
      name.c_str(), runs, simulated_s, table.wall_s, cores, table.status, floor_s, bare_rtf,
      floor_s / static_cast<double>(cores), cores);
  std::vector<std::string> study{"strategies", world, "--quiet", "--out", (out_dir / "strategies").string()};
  for (const auto& o : options.overrides) study.insert(study.end(), {"--set", o});
  const ChildRun strategies = run_child(study, out_dir / "strategies.log");
  std::printf("%s strategies (the default study, kinematic): %.1f s wall on %u parallel jobs (status %d)\n",
              name.c_str(), strategies.wall_s, cores, strategies.status);
}

/// A 40-lap run without images (peak memory), its 1600 x 1600 image, 3D frames, and
/// protean table1, each in a child process.
void bench_processes(const BenchOptions& options, const fs::path& out_dir) {
  const std::string world = options.worlds.front();
  const std::string name = fs::path(world).filename().string();
  std::vector<std::string> sets;
  for (const auto& o : options.overrides) sets.insert(sets.end(), {"--set", o});
  auto with_sets = [&](std::vector<std::string> arguments) {
    arguments.insert(arguments.end(), sets.begin(), sets.end());
    return arguments;
  };
  const fs::path laps40 = out_dir / "laps40";
  if (options.wants("memory") || options.wants("render")) {
    const ChildRun one =
        run_child(with_sets({"run", world, "--laps", "1", "--no-render", "--quiet", "--overwrite", "--out",
                             (out_dir / "laps1").string(), "--set", "metrics.compare_with_fto_free=false"}),
                  out_dir / "laps1.log");
    const ChildRun forty =
        run_child(with_sets({"run", world, "--laps", "40", "--no-render", "--quiet", "--overwrite", "--out",
                             laps40.string(), "--set", "metrics.compare_with_fto_free=false"}),
                  out_dir / "laps40.log");
    std::printf("%s memory: peak resident %.1f MB for 1 lap, %.1f MB for 40 laps (%.1f s wall), no images\n",
                name.c_str(), static_cast<double>(one.peak_kib) / 1024.0, static_cast<double>(forty.peak_kib) / 1024.0,
                forty.wall_s);
  }
  if (options.wants("render")) {
    std::vector<double> walls;
    long peak = 0;
    for (int r = 0; r < options.repeat; ++r) {
      const ChildRun drawn =
          run_child({"render", laps40.string(), "--size", "1600x1600", "--out", (out_dir / "laps40.png").string()},
                    out_dir / "render.log");
      walls.push_back(drawn.wall_s);
      peak = std::max(peak, drawn.peak_kib);
    }
    std::printf("%s image: 1600 x 1600 of the 40-lap run in %.3f s (whole process, median of %d), peak %.1f MB\n",
                name.c_str(), median(walls), options.repeat, static_cast<double>(peak) / 1024.0);
    const std::vector<std::string> frames_run{"run",
                                              world,
                                              "--duration",
                                              "20",
                                              "--no-render",
                                              "--quiet",
                                              "--overwrite",
                                              "--set",
                                              "metrics.compare_with_fto_free=false",
                                              "--set",
                                              "output.frame_rate_hz=20"};
    auto with_frames = frames_run;
    with_frames.insert(with_frames.end(), {"--frames", "--out", (out_dir / "frames").string()});
    auto without = frames_run;
    without.insert(without.end(), {"--out", (out_dir / "noframes").string()});
    std::vector<double> per_frame;
    std::size_t frames = 0;
    render::Image first;
    for (int r = 0; r < options.repeat; ++r) {
      const ChildRun a = run_child(with_sets(with_frames), out_dir / "frames.log");
      const ChildRun b = run_child(with_sets(without), out_dir / "noframes.log");
      // What the run wrote: its frames, and their size.
      frames = 0;
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(out_dir / "frames" / "frames", ec))
        frames += entry.path().extension() == ".png";
      if (frames == 0) {
        std::printf("%s 3D frames: the run wrote no frames (see %s)\n", name.c_str(),
                    (out_dir / "frames.log").string().c_str());
        break;
      }
      first = render::read_png(out_dir / "frames" / "frames" / "000000.png");
      per_frame.push_back((a.wall_s - b.wall_s) / static_cast<double>(frames));
    }
    if (!per_frame.empty()) {
      std::printf("%s 3D frames: %d x %d drawn and written as PNG at %.0f frames/s (%zu frames, median of %d)\n",
                  name.c_str(), first.width, first.height, 1.0 / median(per_frame), frames, options.repeat);
    }
  }
  if (options.wants("table1")) {
    const ChildRun table =
        run_child(with_sets({"table1", "--world", world, "--quiet", "--out", (out_dir / "table1").string()}),
                  out_dir / "table1.log");
    std::printf("%s table1: 8 cases + FTO-free x 40 laps in %.1f s wall on all cores (status %d)\n", name.c_str(),
                table.wall_s, table.status);
  }
  if (options.wants("study")) bench_studies(options, world, out_dir);
  if (options.wants("scaling")) {
    // The same sweep (12 one-lap runs) on one and on two parallel jobs.
    const fs::path sweep = out_dir / "scaling.yaml";
    {
      std::ofstream file(sweep);
      file << "version: 1\nscenario: " << fs::absolute(world).string() << "\nseeds: 3\n"
           << "set: {mission.laps: 1, metrics.compare_with_fto_free: false}\n"
           << "parameters:\n  ground.friction: [0.8, 0.5, 0.3, 0.1]\n";
      for (const auto& o : options.overrides) {
        const auto eq = o.find('=');
        if (eq != std::string::npos) file << "  " << o.substr(0, eq) << ": [" << o.substr(eq + 1) << "]\n";
      }
    }
    std::vector<double> ratios;
    for (int r = 0; r < std::min(options.repeat, 3); ++r) {
      fs::remove_all(out_dir / "jobs1");
      fs::remove_all(out_dir / "jobs2");
      const ChildRun one =
          run_child({"sweep", sweep.string(), "--jobs", "1", "--quiet", "--out", (out_dir / "jobs1").string()},
                    out_dir / "jobs1.log");
      const ChildRun two =
          run_child({"sweep", sweep.string(), "--jobs", "2", "--quiet", "--out", (out_dir / "jobs2").string()},
                    out_dir / "jobs2.log");
      ratios.push_back(one.wall_s / two.wall_s);
    }
    std::printf(
        "%s scaling: a sweep on --jobs 2 has %.2fx the throughput of --jobs 1 (12 one-lap runs, median of %zu)\n",
        name.c_str(), median(ratios), ratios.size());
  }
}

int bench_command(const BenchOptions& options) {
  const std::vector<ClaimedKey> claimed{
      {"mission.laps", "the benchmarks run for a fixed time or lap count of their own"},
      {"duration_s", "use --duration"},
      {"output.frame_rate_hz", "the pipeline benchmark draws a frame every physics step"},
      {"metrics.compare_with_fto_free", "the benchmarks time one run at a time"},
      {"output.render", "the benchmarks choose when to draw"}};
  if (!overrides_free_of("bench", options.overrides, claimed)) return kExitBadInput;
  start_child_launcher();  // before this process grows: the children's peak memory is their own
  const fs::path out_dir = options.out_dir.empty()
                               ? fs::temp_directory_path() / ("protean-bench-" + std::to_string(getpid()))
                               : fs::path(options.out_dir);
  fs::create_directories(out_dir);
  std::printf("protean bench on %u cores\n", std::thread::hardware_concurrency());
  if (options.wants("pipeline")) {
    for (const auto& world : options.worlds) bench_world(options, world, out_dir);
  }
  if (options.wants("sensor")) {
    for (const auto& world : options.worlds) bench_sensor(options, world, out_dir);
  }
  if (options.wants("scaling-world")) bench_scaling_world(options, options.worlds.front(), out_dir);
  if (options.wants("team")) bench_team(options, options.worlds.front(), out_dir);
  bench_processes(options, out_dir);
  if (options.out_dir.empty()) fs::remove_all(out_dir);
  return kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Measure the pipeline against bare Bullet, and where its time goes");
  sub->add_option("--what", options->what,
                  "figures to measure: pipeline, sensor, memory, render, table1, study, scaling, scaling-world, "
                  "team (table1, scaling-world and team take minutes, study (table1 --repeat 5 and the strategies "
                  "study) about ten)")
      ->delimiter(',')
      ->check(CLI::IsMember(
          {"pipeline", "sensor", "memory", "render", "table1", "study", "scaling", "scaling-world", "team"}));
  sub->add_option("--world", options->worlds, "scenarios to measure (default paper_empty and paper_obstacles)");
  sub->add_option("--duration", options->duration_s, "simulated seconds per measurement")
      ->check(CLI::Range(1.0, 36000.0));
  sub->add_option("--repeat", options->repeat, "measurements per figure (the median is printed)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--out", options->out_dir, "folder for the runs' files (default: a temporary one, removed)");
  sub->add_option("--set", options->overrides, "scenario override key.path=value (repeatable)");
  return {sub, [options]() { return bench_command(*options); }};
}

}  // namespace protean::tools
