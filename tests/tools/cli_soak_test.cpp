// The soak: 200 laps twice (run by its own ctest entry, label soak).
#include <sys/resource.h>

#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("soak: 200 laps with FTOs complete without a collision, twice identically", "[.soak]") {
  TempDir dir;
  const std::string run = std::string("'") + PROTEAN_EXE + "' run " + kWorlds +
                          "/paper_empty.yaml --no-render --quiet --set metrics.compare_with_fto_free=false";
  // One lap first: the peak memory every longer run is measured against.
  REQUIRE(protean::test::run_process(run + " --laps 1 --out '" + dir.path() + "/one'").exit_status == 0);
  struct rusage usage {};
  getrusage(RUSAGE_CHILDREN, &usage);
  const long one_lap_kib = usage.ru_maxrss;
  // The two long runs side by side (two cores).
  const auto both = protean::test::run_process("(" + run + " --laps 200 --out '" + dir.path() + "/a') & (" + run +
                                               " --laps 200 --out '" + dir.path() + "/b') & wait");
  getrusage(RUSAGE_CHILDREN, &usage);
  const long long_kib = usage.ru_maxrss;
  for (const char* name : {"a", "b"}) {
    const auto summary = nlohmann::json::parse(read_file(fs::path(dir.path()) / name / "summary.json"));
    INFO(name << ": " << summary.dump());
    CHECK(summary["status"] == "completed");
    CHECK(summary["laps_completed"] == 200);
    CHECK(summary["collisions"] == 0);
    CHECK(summary["ftos"].get<int>() > 2500);
  }
  CHECK(read_file(fs::path(dir.path()) / "a" / "trajectory.csv") ==
        read_file(fs::path(dir.path()) / "b" / "trajectory.csv"));
  CHECK(read_file(fs::path(dir.path()) / "a" / "ftos.csv") == read_file(fs::path(dir.path()) / "b" / "ftos.csv"));
  // Memory is flat after the first lap: the metrics are streamed (the adversary in
  // constant memory); what grows is a few records per lap and FTO.
  const double per_lap_kib = static_cast<double>(long_kib - one_lap_kib) / 199.0;
  std::printf("soak: peak resident %.1f MB for 1 lap, %.1f MB for 200 laps (%.0f KB a lap)\n",
              static_cast<double>(one_lap_kib) / 1024.0, static_cast<double>(long_kib) / 1024.0, per_lap_kib);
  CHECK(per_lap_kib < 50.0);
}
