// protean sweep and merge: shards, resume, refusals, SIGINT.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("a sweep, its shards merged, and a resumed sweep give the same sweep.csv", "[cli][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/tiny.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 6, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.1]\n  fto.t_s_range_s: [[0, 2], [2, 20]]\n";
  const auto whole = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --jobs 2");
  INFO(whole.output);
  REQUIRE(whole.exit_status == 0);
  const std::string table = read_file(dir.path() + "/whole/sweep.csv");
  // Header and 8 rows, every run completed its 6 s.
  CHECK(std::count(table.begin(), table.end(), '\n') == 9);
  CHECK(table.rfind("run,seed_index,ground.friction,fto.t_s_range_s,status,", 0) == 0);
  CHECK(table.find("duration_reached") != std::string::npos);
  CHECK(table.find("\"[0, 2]\"") != std::string::npos);  // list values quoted

  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string out = dir.path() + "/shard" + std::to_string(k);
    const auto shard = run_protean("sweep " + sweep + " --quiet --shard " + std::to_string(k) + "/3 --out " + out);
    CHECK(shard.exit_status == 0);
    shards += " " + out;
  }
  const auto merged = run_protean("merge" + shards + " --out " + dir.path() + "/merged");
  INFO(merged.output);
  REQUIRE(merged.exit_status == 0);
  CHECK(read_file(dir.path() + "/merged/sweep.csv") == table);
  // The means over the seeds: one row per setting (4), from the sweep and from the merge.
  const std::string means = read_file(dir.path() + "/whole/sweep_means.csv");
  CHECK(means.rfind("ground.friction,fto.t_s_range_s,runs,sim_time_s,sim_time_s_std,", 0) == 0);
  CHECK(std::count(means.begin(), means.end(), '\n') == 5);
  CHECK_THAT(means, Catch::Contains("\n0.8,\"[0, 2]\",2,6,0,"));  // 2 seeds, both ran 6 s: mean 6, spread 0
  CHECK(read_file(dir.path() + "/merged/sweep_means.csv") == means);
  const auto with_table =
      run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --table metrics.ftos,collisions");
  INFO(with_table.output);
  CHECK(with_table.exit_status == 0);
  CHECK_THAT(read_file(dir.path() + "/whole/sweep_means.md"),
             Catch::Contains("| ground.friction | fto.t_s_range_s | runs | metrics.ftos | collisions |"));
  CHECK(run_protean("sweep " + sweep + " --out " + dir.path() + "/whole --table metrics.nosuch").exit_status == 2);
  // Two shards of three: the merge says what is missing, with status 3.
  const auto partial =
      run_protean("merge " + dir.path() + "/shard1 " + dir.path() + "/shard2 --out " + dir.path() + "/partial");
  CHECK(partial.exit_status == 3);
  CHECK_THAT(partial.output, Catch::Contains("missing"));

  // Resume: finished runs are skipped; a run without a summary (interrupted) runs again.
  fs::remove(dir.path() + "/whole/runs/run-000005/summary.json");
  const auto resumed = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole");
  INFO(resumed.output);
  CHECK(resumed.exit_status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("(7 finished before)"));
  CHECK(read_file(dir.path() + "/whole/sweep.csv") == table);
  // Another sweep into the same folder is refused.
  std::ofstream(sweep, std::ios::app) << "  seed: [3]\n";
  const auto other = run_protean("sweep " + sweep + " --out " + dir.path() + "/whole");
  CHECK(other.exit_status == 2);
  CHECK_THAT(other.output, Catch::Contains("another sweep"));
}

TEST_CASE("a bad sweep value is refused before any run starts", "[cli][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/bad.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\n"
                       << "parameters:\n  ground.friction: [0.8, -0.5]\n";
  const auto result = run_protean("sweep " + sweep + " --out " + dir.path() + "/out");
  CHECK(result.exit_status == 2);
  CHECK_THAT(result.output, Catch::Contains("bad.yaml:4:") && Catch::Contains("ground.friction"));
  CHECK_FALSE(fs::exists(dir.path() + "/out"));
}

TEST_CASE("SIGINT stops a sweep with its finished runs kept, and the sweep resumes to the same table",
          "[cli][signal][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/long.yaml";
  // Runs of about 2 s each (1200 simulated s at paper_empty's 120 Hz), so that a signal
  // sent just after the first two have finished finds the next two in mid-run.
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 1200, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.5, 0.3, 0.1]\n";
  const std::string out = dir.path() + "/out";
  // The signal is timed by what the sweep has done, not by the clock: a fixed delay
  // either caught every run already finished or caught a run still starting up (before
  // its handler exists, where it dies with no summary) on a slower or busier machine.
  // The sweep alone gets SIGINT; it stops its running children with SIGTERM.
  const std::string command = "{ '" + std::string(PROTEAN_EXE) + "' sweep '" + sweep + "' --jobs 2 --out '" + out +
                              "' & pid=$!; i=0; until grep -qs duration_reached '" + out +
                              "'/runs/*/summary.json || [ $i -ge 1200 ]; do i=$((i+1)); sleep 0.05; done;"
                              " sleep 0.5; kill -INT $pid; wait $pid; }";
  const auto stopped = protean::test::run_process(command);
  INFO(stopped.output);
  CHECK(stopped.exit_status == 3);
  CHECK_THAT(stopped.output, Catch::Contains("interrupted") && Catch::Contains("run the same command again"));
  // What finished is kept and what stopped says so; nothing half-written.
  std::size_t interrupted = 0;
  std::size_t finished = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    CHECK(entry.path().extension() != ".part");
    if (entry.path().filename() != "summary.json") continue;
    const auto status = nlohmann::json::parse(read_file(entry.path()))["status"];
    if (status == "interrupted") ++interrupted;
    if (status == "duration_reached") ++finished;
  }
  CHECK(interrupted >= 1);
  CHECK(finished >= 1);
  CHECK(finished < 8);
  const auto resumed = run_protean("sweep '" + sweep + "' --jobs 2 --out '" + out + "'");
  INFO(resumed.output);
  CHECK(resumed.exit_status == 0);
  const auto fresh = run_protean("sweep '" + sweep + "' --jobs 2 --quiet --out '" + dir.path() + "/fresh'");
  CHECK(fresh.exit_status == 0);
  CHECK(read_file(out + "/sweep.csv") == read_file(dir.path() + "/fresh/sweep.csv"));
}

TEST_CASE("runs one worker process makes one after another equal the same runs made alone", "[cli][sweep]") {
  // --jobs 1: one worker makes all six runs in turn (both engines, three seeds), sharing
  // what the process reads once; each run folder's own scenario.yaml, run by a lone
  // `protean run`, must write the same trajectory and FTOs byte for byte.
  TempDir dir;
  const std::string sweep = dir.path() + "/engines.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_obstacles.yaml\nseeds: 3\n"
                       << "set: {duration_s: 25, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  physics.engine: [kinematic, bullet]\n";
  const auto swept = run_protean("sweep " + sweep + " --quiet --keep-runs --jobs 1 --out " + dir.path() + "/swept");
  INFO(swept.output);
  REQUIRE(swept.exit_status == 0);
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() + "/swept")) {
    if (entry.path().filename() != "trajectory.csv") continue;
    const fs::path run = entry.path().parent_path();
    const std::string alone = dir.path() + "/alone" + std::to_string(compared);
    const auto single = run_protean("run " + (run / "scenario.yaml").string() + " --quiet --no-render --out " + alone);
    INFO(single.output);
    REQUIRE(single.exit_status == 0);
    CHECK(read_file(alone + "/trajectory.csv") == read_file(run / "trajectory.csv"));
    CHECK(read_file(alone + "/ftos.csv") == read_file(run / "ftos.csv"));
    ++compared;
  }
  CHECK(compared == 6);
}
