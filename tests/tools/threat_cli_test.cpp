// protean threat: one report of every adversary beside the mission's cost.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("threat reports a table1 folder's cases against its FTO-free run, and a single run", "[cli][threat]") {
  TempDir dir;
  const fs::path table = fs::path(dir.path()) / "t1";
  const auto made =
      run_protean("table1 --cases 8 --repeat 2 --laps 4 --engine kinematic --quiet --out '" + table.string() + "'");
  INFO(made.output);
  REQUIRE(made.exit_status == 0);
  const auto result = run_protean("threat '" + table.string() + "' --quiet");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  const std::string md = read_file(table / "threat.md");
  // The two repeats of case 8 are one row of 2 runs; its lap time is against the baseline.
  CHECK_THAT(md, Catch::Contains("| baseline | 1 | 0.0 | "));
  CHECK_THAT(md, Catch::Contains("| case8 | 2 | "));
  CHECK_THAT(md, !Catch::Contains("case8-r"));
  CHECK(fs::exists(table / "threat.png"));
  // One run folder on its own.
  const auto one = run_protean("threat '" + (table / "case8-r1").string() + "' --quiet");
  CHECK(one.exit_status == 0);
  CHECK_THAT(read_file(table / "case8-r1" / "threat.md"), Catch::Contains("| case8-r1 | 1 | "));
  // Not a folder of runs.
  CHECK(run_protean("threat '" + (fs::path(dir.path()) / "nosuch").string() + "'").exit_status == 2);
  const fs::path empty = fs::path(dir.path()) / "empty";
  fs::create_directories(empty);
  const auto none = run_protean("threat '" + empty.string() + "'");
  CHECK(none.exit_status == 2);
  CHECK_THAT(none.output, Catch::Contains("no run summaries"));
}
