#include "sim/scenario/sweep_spec.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>

#include "sim/scenario/scenario_loader.hpp"

using namespace protean::sim;
using namespace protean::sim::scenario;
using protean::sim::ScenarioError;
namespace fs = std::filesystem;

namespace {

/// A sweep file next to the shipped worlds (so "scenario:" resolves), removed afterwards.
struct SweepFile {
  fs::path path;
  explicit SweepFile(const std::string& text) {
    path = fs::temp_directory_path() / ("protean-sweep-test-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path) << "version: 1\nscenario: " << (worlds_dir() / "paper_empty.yaml").string() << "\n" << text;
  }
  ~SweepFile() { fs::remove(path); }
};

}  // namespace

TEST_CASE("a sweep expands in file order, the last parameter fastest, seeds innermost", "[unit][sweep]") {
  SweepFile file(
      "seeds: 2\nset: {duration_s: 5, mission.laps: 0}\n"
      "parameters:\n  ground.friction: [0.8, 0.1]\n  fto.t_a_range_s: [[0.3, 2.5], [0.3, 5]]\n");
  const SweepSpec spec = load_sweep_file(file.path);
  const auto runs = expand_sweep(spec);
  REQUIRE(runs.size() == 8);
  const std::vector<std::vector<std::string>> expected{
      {"0.8", "[0.3, 2.5]"}, {"0.8", "[0.3, 2.5]"}, {"0.8", "[0.3, 5]"}, {"0.8", "[0.3, 5]"},
      {"0.1", "[0.3, 2.5]"}, {"0.1", "[0.3, 2.5]"}, {"0.1", "[0.3, 5]"}, {"0.1", "[0.3, 5]"}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(runs[i].index == static_cast<std::int64_t>(i));
    CHECK(runs[i].values == expected[i]);
    CHECK(runs[i].seed_index == static_cast<std::int64_t>(i % 2));
  }
  CHECK(runs[5].name() == "run-000005");
  // The values reach the scenario; repeat 1 is another draw (master seed and cat-map seed).
  SweepRun first = runs[4], second = runs[5];
  const Scenario a = resolve_sweep_run(spec, first);
  const Scenario b = resolve_sweep_run(spec, second);
  CHECK(a.ground.friction == 0.1);
  CHECK(a.duration_s == 5.0);
  CHECK(a.fto.t_a_range_s[1] == 2.5);
  CHECK(b.seed == a.seed + 1);
  CHECK(b.fto.seed_xy != a.fto.seed_xy);
}

TEST_CASE("shards partition a sweep: every run in exactly one", "[unit][sweep]") {
  SweepFile file("seeds: 3\nparameters:\n  ground.friction: [0.8, 0.3, 0.1, 0.05]\n  fto.enabled: [true, false]\n");
  const auto runs = expand_sweep(load_sweep_file(file.path));
  REQUIRE(runs.size() == 24);
  for (const std::int64_t n : {1, 2, 5, 7, 24, 30}) {
    std::multiset<std::int64_t> seen;
    for (std::int64_t k = 1; k <= n; ++k) {
      for (const auto& run : runs) {
        if (in_shard(run, k, n)) seen.insert(run.index);
      }
    }
    CHECK(seen.size() == runs.size());
    for (const auto& run : runs) CHECK(seen.count(run.index) == 1);
  }
}

TEST_CASE("bad sweep files name the file, line and key", "[unit][sweep]") {
  auto message = [](const std::string& text) {
    SweepFile file(text);
    try {
      SweepSpec spec = load_sweep_file(file.path);
      for (auto& run : expand_sweep(spec)) resolve_sweep_run(spec, run);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("parameters: {ground.friction: []}\n"),
             Catch::Contains("parameters.ground.friction") && Catch::Contains("a list of one or more values"));
  CHECK_THAT(message("paramters: {ground.friction: [1]}\n"),
             Catch::Contains(":3:1") && Catch::Contains("did you mean 'parameters'"));
  CHECK_THAT(message("seeds: 0\nparameters: {ground.friction: [1]}\n"), Catch::Contains("seeds"));
  // A value the scenario refuses points at its place in the sweep file.
  CHECK_THAT(message("parameters:\n  ground.friction: [0.8, -1]\n"),
             Catch::Contains(":4:26") && Catch::Contains("ground.friction") && Catch::Contains("run-000001"));
  CHECK_THAT(message("parameters:\n  ground.fiction: [0.8]\n"), Catch::Contains("fiction"));
  CHECK_THAT(message("parameters: {ground.friction: 0.8}\n"), Catch::Contains("a list"));
}
