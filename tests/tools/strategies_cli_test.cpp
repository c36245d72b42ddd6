// protean strategies: the study's figures worked by hand, and the study resumed after a
// kill and run in shards writes the same strategies.csv as in one piece.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"
#include "tools/protean/strategy_study.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
using namespace protean::tools;
namespace fs = std::filesystem;

namespace {
StudyRun made_run(const std::string& strategy, double intensity, double lap_s, double ambush, double idle_s,
                  const std::string& status = "completed") {
  StudyRun run{strategy, intensity, {}};
  run.summary["status"] = status;
  run.summary["laps_completed"] = 4;
  run.summary["metrics"]["mean_lap_s"] = lap_s;
  run.summary["metrics"]["ambush_hit_weakest_out_of_sample"] = ambush;
  run.summary["metrics"]["firing_fraction_imm"] = 0.9;
  run.summary["metrics"]["idleness_worst_s"] = idle_s;
  return run;
}
}  // namespace

TEST_CASE("the study's overheads, fronts and budgets, worked by hand", "[cli][strategies]") {
  // none: lap 100 s, ambusher 1.0, worst idleness 110 s (the reference).
  // a 1: lap (105 + 115) / 2 = 110 s: +10 %, ambusher (0.6 + 0.8) / 2 = 0.7.
  // b 1: lap 108 s: +8 %, ambusher 0.9.   b 2: lap 130 s: +30 %, ambusher 0.2.
  // c 1: +20 %, ambusher 0.75: dominated by a 1 (cheaper and less successful).
  // d 1: +12 %, ambusher 0.7, as good as a 1 but dearer: off the front, and not the best.
  // A failed run of b 1 is counted, not scored.
  const std::vector<StudyRun> runs{
      made_run("none", 0.0, 100.0, 1.0, 110.0),       made_run("a", 1.0, 105.0, 0.6, 110.0),
      made_run("a", 1.0, 115.0, 0.8, 132.0),          made_run("b", 1.0, 108.0, 0.9, 121.0),
      made_run("b", 1.0, 500.0, 0.0, 900.0, "stuck"), made_run("b", 2.0, 130.0, 0.2, 143.0),
      made_run("c", 1.0, 120.0, 0.75, 110.0),         made_run("d", 1.0, 112.0, 0.7, 110.0)};
  const auto points = study_points(runs, 4);
  REQUIRE(points.size() == 6);
  CHECK(points[1].label() == "a 1");
  CHECK(*points[1].overhead_pct == Catch::Detail::Approx(10.0));
  CHECK(points[1].success.at(Adversary::ambusher) == Catch::Detail::Approx(0.7));
  CHECK(points[1].success.at(Adversary::idleness) == Catch::Detail::Approx(121.0 / 110.0));
  CHECK(points[2].runs == 2);
  CHECK(points[2].completed == 1);
  CHECK(*points[2].overhead_pct == Catch::Detail::Approx(8.0));
  CHECK(points[0].on_front.at(Adversary::ambusher));
  CHECK(points[1].on_front.at(Adversary::ambusher));
  CHECK(points[2].on_front.at(Adversary::ambusher));
  CHECK(points[3].on_front.at(Adversary::ambusher));
  CHECK_FALSE(points[4].on_front.at(Adversary::ambusher));
  CHECK_FALSE(points[5].on_front.at(Adversary::ambusher));
  CHECK(best_within(points, Adversary::ambusher, 10.0)->label() == "a 1");
  CHECK(best_within(points, Adversary::ambusher, 25.0)->label() == "a 1");
  CHECK(best_within(points, Adversary::ambusher, 30.0)->label() == "b 2");
  CHECK_FALSE(points[1].success.count(Adversary::method_aware));  // no FTOs: not scored
  CHECK_THROWS_AS(study_points({made_run("a", 1.0, 100.0, 0.5, 1.0)}, 4), std::invalid_argument);
}

TEST_CASE("a strategies study killed and resumed, or run in shards, writes the same strategies.csv",
          "[cli][strategies]") {
  TempDir dir;
  const std::string world = kWorlds + "/paper_empty.yaml";
  const std::string study = "--strategies none,fto,speed_modulation --intensities 1 --repeat 2 --laps 12 --jobs 2";
  const auto whole = run_protean("strategies '" + world + "' " + study + " --quiet --out '" + dir.path() + "/whole'");
  INFO(whole.output);
  REQUIRE(whole.exit_status == 0);
  const std::string csv = read_file(fs::path(dir.path()) / "whole" / "strategies.csv");
  CHECK_THAT(csv, Catch::StartsWith("strategy,intensity,runs,completed,mean_lap_s,lap_overhead_pct,ambusher"));
  CHECK_THAT(csv, Catch::Contains("\nnone,0,2,2,") && Catch::Contains("\nfto,1,2,2,") &&
                      Catch::Contains("\nspeed_modulation,1,2,2,"));
  CHECK(fs::exists(fs::path(dir.path()) / "whole" / "pareto.png"));
  CHECK_THAT(read_file(fs::path(dir.path()) / "whole" / "strategies.md"), Catch::Contains("at most 10 %"));

  // Killed once the first run has finished, then the same command again.
  const std::string out = dir.path() + "/killed";
  const std::string command =
      "{ '" + std::string(PROTEAN_EXE) + "' strategies '" + world + "' " + study + " --quiet --out '" + out +
      "' & pid=$!; i=0; until ls '" + out +
      "'/runs/*/summary.json >/dev/null 2>&1 || [ $i -ge 1200 ]; do i=$((i+1)); sleep 0.05; done;"
      " kill -KILL $pid; wait $pid; }";
  protean::test::run_process(command);
  CHECK_FALSE(fs::exists(fs::path(out) / "strategies.csv"));
  const auto resumed = run_protean("strategies '" + world + "' " + study + " --out '" + out + "'");
  INFO(resumed.output);
  REQUIRE(resumed.exit_status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("finished before"));
  CHECK(read_file(fs::path(out) / "strategies.csv") == csv);

  // In two shards, reported together.
  for (const std::string k : {"1", "2"}) {
    const auto shard = run_protean("strategies '" + world + "' " + study + " --quiet --shard " + k + "/2 --out '" +
                                   dir.path() + "/shard-" + k + "'");
    REQUIRE(shard.exit_status == 0);
  }
  const auto reported = run_protean("strategies --report '" + dir.path() + "/shard-1' '" + dir.path() +
                                    "/shard-2' --quiet --out '" + dir.path() + "/merged'");
  INFO(reported.output);
  REQUIRE(reported.exit_status == 0);
  CHECK(read_file(fs::path(dir.path()) / "merged" / "strategies.csv") == csv);

  const auto bad =
      run_protean("strategies '" + world + "' --strategies fto,nosuch --quiet --out '" + dir.path() + "/bad'");
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("unknown strategy 'nosuch'") && Catch::Contains("heading_jitter"));
}
