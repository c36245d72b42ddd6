// The recording pipeline: rows and the adversaries' samples processed beside the loop in
// batches give the files and metrics the loop would have made itself, thread or not.
#include "sim/run/recording_pipeline.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <catch2/catch.hpp>

#include "sim/run/run_scenario.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Written {
  std::string trajectory, ftos, laps;
  nlohmann::json summary;
};

Written run_with(const sim::Scenario& scenario, bool thread) {
  test::TempDir dir;
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  options.recording_thread = thread;
  sim::run_scenario(scenario, simulation, options);
  const std::filesystem::path out = dir.path();
  Written w{read_file(out / "trajectory.csv"), read_file(out / "ftos.csv"), read_file(out / "laps.csv"),
            nlohmann::json::parse(read_file(out / "summary.json"))};
  // Wall times differ from run to run; everything else must not.
  w.summary.erase("wall_time_s");
  w.summary.erase("real_time_factor");
  return w;
}

}  // namespace

TEST_CASE("a run's files and metrics are the same with the recording thread and without it", "[pipeline]") {
  // Two laps of paper_obstacles with FTOs: more rows and samples than a batch holds, the
  // filter snipers' second part started half-way, an FTO-free baseline besides.
  for (const std::string engine : {"kinematic", "bullet"}) {
    INFO(engine);
    const sim::Scenario scenario = test::world_file(
        "paper_obstacles.yaml", {"physics.engine=" + engine,
                                 "mission.laps=" + std::string(engine == "bullet" ? "1" : "2"), "output.render=false"});
    const Written threaded = run_with(scenario, true);
    const Written inline_ = run_with(scenario, false);
    REQUIRE(threaded.trajectory.size() > 100000);
    CHECK(threaded.trajectory == inline_.trajectory);
    CHECK(threaded.ftos == inline_.ftos);
    CHECK(threaded.laps == inline_.laps);
    CHECK(threaded.summary == inline_.summary);
    CHECK(threaded.summary["metrics"]["firing_fraction_imm"].is_number());
  }
}

TEST_CASE("the pipeline hands every sample to the observers that take it, in order", "[pipeline]") {
  // 2,500 sensed samples (more than two batches), every third one for the ambusher too.
  test::TempDir dir;
  sim::metrics::AdversaryObserver::Settings settings;
  sim::metrics::RunRecord record;
  record.adversary.emplace(settings);
  record.ambusher.emplace(sim::metrics::AmbushSettings{{{0.0, 0.0}, {10.0, 0.0}}, 0.5, 1.0, 0.3});
  sim::metrics::AdversaryObserver alone(settings);
  {
    sim::RecordingPipeline pipeline(std::filesystem::path(dir.path()) / "trajectory.csv", nullptr, record, true);
    for (int k = 0; k < 2500; ++k) {
      sim::metrics::Observation o;
      o.t_s = 0.05 * k;
      o.position_m = {0.01 * k, 0.1 * std::sin(0.05 * k)};
      o.goal_index = 1;
      o.flags = sim::metrics::Observation::kSensed | (k % 3 == 0 ? sim::metrics::Observation::kControl : 0);
      pipeline.observe(o);
      alone.observe(o.position_m);
    }
    pipeline.finish(true);
  }
  CHECK(record.adversary->samples() == 2500);
  CHECK(record.adversary->firing_fraction(sim::metrics::Predictor::constant_turn_rate) ==
        alone.firing_fraction(sim::metrics::Predictor::constant_turn_rate));
  CHECK(record.adversary->error_quantile(0, sim::metrics::Predictor::constant_velocity, 0.5) ==
        alone.error_quantile(0, sim::metrics::Predictor::constant_velocity, 0.5));
  // The ambusher's sections from 1 m to 9 m, passed once going forward.
  REQUIRE_FALSE(record.ambusher->passes().empty());
  CHECK(record.ambusher->passes().front().size() == 1);
  CHECK(std::filesystem::exists(std::filesystem::path(dir.path()) / "trajectory.csv"));
}
