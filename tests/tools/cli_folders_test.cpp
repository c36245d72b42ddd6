// Output folders: one writer, nothing written over by accident, faults reported.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "sim/run/folder_lock.hpp"
#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
using protean::test::cli::start_protean;
using protean::test::cli::wait_for;
namespace fs = std::filesystem;

TEST_CASE("a folder that holds a run is not written over, unless --overwrite, which replaces it whole",
          "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/x";
  // fig2 with frames, then fig3 into the same folder.
  REQUIRE(run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --no-render --duration 5 --frames --fps 2 --out '" +
                      out + "'")
              .exit_status == 0);
  const std::string summary_before = read_file(out + "/summary.json");
  const auto refused = run_protean("run '" + kWorlds + "/fig3.yaml' --quiet --out '" + out + "'");
  CHECK(refused.exit_status == 2);
  CHECK_THAT(refused.output, Catch::Contains("already holds a run of 'fig2'"));
  CHECK_THAT(refused.output, Catch::Contains("--overwrite"));
  CHECK(read_file(out + "/summary.json") == summary_before);
  CHECK(fs::exists(out + "/frames"));

  const auto replaced =
      run_protean("run '" + kWorlds + "/fig3.yaml' --quiet --no-render --overwrite --out '" + out + "'");
  INFO(replaced.output);
  REQUIRE(replaced.exit_status == 0);
  CHECK(nlohmann::json::parse(read_file(out + "/summary.json"))["scenario"] == "fig3");
  CHECK_FALSE(fs::exists(out + "/frames"));  // nothing of the old run is left
  for (const auto& entry : fs::directory_iterator(dir.path())) CHECK(entry.path().filename() == "x");  // no leftovers

  // A folder of other things is not a run folder, --overwrite or not.
  const std::string notes = dir.path() + "/notes";
  fs::create_directories(notes);
  std::ofstream(notes + "/todo.txt") << "mine\n";
  const auto other = run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --overwrite --out '" + notes + "'");
  CHECK(other.exit_status == 2);
  CHECK_THAT(other.output, Catch::Contains("holds no run (files such as todo.txt)"));
  CHECK(read_file(notes + "/todo.txt") == "mine\n");
}

TEST_CASE("an overwrite killed mid-run leaves the old run whole", "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/x";
  REQUIRE(run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 20 --out '" + out + "'").exit_status ==
          0);
  const std::string summary = read_file(out + "/summary.json");
  const std::string trajectory = read_file(out + "/trajectory.csv");
  const auto killed =
      protean::test::run_process("timeout -s KILL 1.5 '" + std::string(PROTEAN_EXE) + "' run '" + kWorlds +
                                 "/paper_empty.yaml' --quiet --no-render --laps 50 --overwrite --out '" + out + "'");
  CHECK(killed.exit_status != 0);
  CHECK(read_file(out + "/summary.json") == summary);
  CHECK(read_file(out + "/trajectory.csv") == trajectory);
  CHECK(run_protean("render '" + out + "' --size 200x200 --out '" + dir.path() + "/x.png'").exit_status == 0);
  // The half-written run beside it is cleared by the next overwrite.
  REQUIRE(
      run_protean("run '" + kWorlds + "/fig2.yaml' --quiet --no-render --overwrite --out '" + out + "'").exit_status ==
      0);
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    CHECK(entry.path().filename().string().find("overwrite") == std::string::npos);
  }
}

TEST_CASE("two writers of one folder: the second is refused at once, the first writes what a lone run writes",
          "[cli][folders]") {
  TempDir dir;
  const std::string out = dir.path() + "/shared";
  const std::string args = "run '" + kWorlds + "/paper_empty.yaml' --quiet --no-render --duration 600 ";
  start_protean(args + "--out '" + out + "'", dir.path() + "/first.log");
  REQUIRE(wait_for([&] { return protean::sim::folder_writer(out).has_value(); }));
  const auto second = run_protean(args + "--out '" + out + "'");
  CHECK(second.exit_status == 2);
  CHECK_THAT(second.output, Catch::Contains("is being written by process"));
  const auto overwrite = run_protean(args + "--overwrite --out '" + out + "'");
  CHECK(overwrite.exit_status == 2);
  // A reader waits its turn too.
  const auto render = run_protean("render '" + out + "'");
  CHECK(render.exit_status == 2);
  CHECK_THAT(render.output, Catch::Contains("is being written by process"));
  REQUIRE(wait_for([&] { return !protean::sim::folder_writer(out).has_value() && fs::exists(out + "/summary.json"); }));
  REQUIRE(run_protean(args + "--out '" + dir.path() + "/alone'").exit_status == 0);
  CHECK(read_file(out + "/trajectory.csv") == read_file(dir.path() + "/alone/trajectory.csv"));
  CHECK(read_file(out + "/ftos.csv") == read_file(dir.path() + "/alone/ftos.csv"));
}

TEST_CASE("two sweeps into one folder: the second is refused, the first completes", "[cli][folders][sweep]") {
  TempDir dir;
  const std::string sweep = dir.path() + "/tiny.yaml";
  std::ofstream(sweep) << "version: 1\nscenario: " << kWorlds << "/paper_empty.yaml\nseeds: 2\n"
                       << "set: {duration_s: 200, mission.laps: 0, metrics.compare_with_fto_free: false}\n"
                       << "parameters:\n  ground.friction: [0.8, 0.1]\n";
  const std::string out = dir.path() + "/sweep";
  start_protean("sweep '" + sweep + "' --quiet --out '" + out + "'", dir.path() + "/first.log");
  REQUIRE(wait_for([&] { return protean::sim::folder_writer(out).has_value(); }));
  const auto second = run_protean("sweep '" + sweep + "' --quiet --out '" + out + "'");
  CHECK(second.exit_status == 2);
  CHECK_THAT(second.output, Catch::Contains("is being written by process"));
  const auto merge = run_protean("merge '" + out + "' --out '" + dir.path() + "/merged'");
  CHECK(merge.exit_status == 2);  // a shard still running is no result yet
  REQUIRE(wait_for([&] { return !protean::sim::folder_writer(out).has_value(); }));
  const std::string table = read_file(out + "/sweep.csv");
  CHECK(std::count(table.begin(), table.end(), '\n') == 5);  // header and 4 runs
  CHECK(table.find("duration_reached") != std::string::npos);
}

TEST_CASE("a full disk or an unwritable folder: a clear error, never a silent partial result", "[cli][faults]") {
  TempDir dir;
  // Not enough room for what the run would write: refused before it starts, nothing left.
  const fs::path big = fs::path(dir.path()) / "big";
  const auto refused =
      run_protean("run " + kWorlds + "/paper_empty.yaml --laps 1000000 --quiet --out '" + big.string() + "'");
  CHECK(refused.exit_status == 2);
  CHECK_THAT(refused.output, Catch::Contains("needs about") && Catch::Contains("MB free"));
  CHECK_FALSE(fs::exists(big));
  // A folder that cannot be made.
  const auto unwritable = run_protean("run " + kWorlds + "/paper_empty.yaml --quiet --out /proc/protean-test");
  CHECK(unwritable.exit_status == 2);
  CHECK_THAT(unwritable.output, Catch::Contains("/proc/protean-test"));
  // The disk fills during the run (a file size limit stands in for it): the run stops,
  // says so, and trajectory.csv never appears complete.
  const fs::path full = fs::path(dir.path()) / "full";
  const auto filled = protean::test::run_process("ulimit -f 1000; '" + std::string(PROTEAN_EXE) + "' run " + kWorlds +
                                                 "/paper_empty.yaml --no-render --quiet --out '" + full.string() + "'");
  INFO(filled.output);
  CHECK(filled.exit_status == 3);
  CHECK_THAT(filled.output, Catch::Contains("writing trajectory.csv failed") && Catch::Contains("nothing in"));
  CHECK_FALSE(fs::exists(full / "trajectory.csv"));
  CHECK(fs::exists(full / "trajectory.csv.part"));
  const auto summary = nlohmann::json::parse(read_file(full / "summary.json"));
  CHECK(summary["status"] == "output_error");
}
