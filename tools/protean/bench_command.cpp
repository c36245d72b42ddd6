// protean bench: what a run costs against the physics engine's own floor, where the time
// goes, and the other figures the README quotes. Benchmarks print figures; they never
// pass or fail.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/bench/bare_loop.hpp"
#include "sim/metrics/statistics.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::vector<std::string> worlds{(sim::scenario::worlds_dir() / "paper_empty.yaml").string(),
                                  (sim::scenario::worlds_dir() / "paper_obstacles.yaml").string()};
  double duration_s = 120.0;
  int repeat = 5;
  std::string out_dir;
  std::vector<std::string> overrides;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

struct PipelineFigures {
  std::vector<double> bare_rtf, pipeline_rtf, ratio;
  std::vector<sim::StepProfile> profiles;
};

void bench_world(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  std::vector<std::string> overrides = options.overrides;
  overrides.push_back("mission.laps=0");
  overrides.push_back("duration_s=" + std::to_string(options.duration_s));
  // The frame hook, called every step, collects the wheel torques for the bare loop.
  overrides.push_back("output.frame_rate_hz=" + std::to_string(
      sim::scenario::load_scenario_file(world, options.overrides).physics.physics_hz));
  const sim::Scenario scenario = sim::scenario::load_scenario_file(world, overrides);
  PipelineFigures f;
  bool retraced = true;
  for (int r = 0; r < options.repeat; ++r) {
    // (b) first, then (a) for as many steps: neighbours in time share the machine's state.
    sim::StepProfile profile;
    sim::Simulation simulation(scenario);
    sim::RunOptions run;
    run.out_dir = out_dir;
    run.profile = &profile;
    std::vector<sim::bench::WheelTorques> torques;
    torques.reserve(static_cast<std::size_t>(options.duration_s * static_cast<double>(scenario.physics.physics_hz)) + 1);
    run.on_frame = [&torques](const sim::Simulation& s, double) {
      const auto& robot = s.world().robot();
      torques.push_back({robot.wheel(sim::WheelSide::left).torque_nm, robot.wheel(sim::WheelSide::right).torque_nm});
    };
    const sim::RunResult result = simulation.run(run);
    const auto bare = sim::bench::run_bare_loop(scenario, torques);
    const controllers::Pose2 end = simulation.world().robot().pose();
    retraced = retraced && bare.final_x_m == end.x_m && bare.final_y_m == end.y_m;
    const double pipeline_rtf = result.sim_time_s / result.wall_time_s;
    f.bare_rtf.push_back(bare.real_time_factor());
    f.pipeline_rtf.push_back(pipeline_rtf);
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
  std::printf("  (b) full pipeline        %8.0f x real time\n", median(f.pipeline_rtf));
  std::printf("  ratio b/a                %8.3f\n", median(f.ratio));
  std::printf("  (a) retraced (b)'s path exactly: %s\n", retraced ? "yes" : "NO (the comparison is off)");
  std::printf("  where (b) goes, microseconds per physics step:\n");
  std::printf("    physics (PI + Bullet)  %8.2f\n", per_step_us(&sim::StepProfile::physics_s));
  std::printf("    sense (ray casts)      %8.2f\n", per_step_us(&sim::StepProfile::sense_s));
  std::printf("    decide (controllers)   %8.2f\n", per_step_us(&sim::StepProfile::decide_s));
  std::printf("    observe (slip, checks) %8.2f\n", per_step_us(&sim::StepProfile::observe_s));
  std::printf("    record (rows, samples) %8.2f\n", per_step_us(&sim::StepProfile::record_s));
}

int bench_command(const BenchOptions& options) {
  try {
    const fs::path out_dir = options.out_dir.empty() ? fs::temp_directory_path() / ("protean-bench-" + std::to_string(getpid()))
                                                     : fs::path(options.out_dir);
    fs::create_directories(out_dir);
    for (const auto& world : options.worlds) bench_world(options, world, out_dir);
    if (options.out_dir.empty()) fs::remove_all(out_dir);
    return kExitOk;
  } catch (const sim::scenario::ScenarioError& e) {
    std::fprintf(stderr, "protean: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Measure the pipeline against bare Bullet, and where its time goes");
  sub->add_option("--world", options->worlds, "scenarios to measure (default paper_empty and paper_obstacles)");
  sub->add_option("--duration", options->duration_s, "simulated seconds per measurement")->check(CLI::Range(1.0, 36000.0));
  sub->add_option("--repeat", options->repeat, "measurements per figure (the median is printed)")->check(CLI::Range(1, 1000));
  sub->add_option("--out", options->out_dir, "folder for the runs' files (default: a temporary one, removed)");
  sub->add_option("--set", options->overrides, "scenario override key.path=value (repeatable)");
  return {sub, [options]() { return bench_command(*options); }};
}

}  // namespace protean::tools
