// protean compare.

#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("compare runs every scenario with every avoider into one table", "[cli][compare]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "cmp";
  const auto result =
      run_protean("compare '" + kWorlds + "/traps/u_facing.yaml' '" + kWorlds +
                  "/traps/closed_ring.yaml' --avoiders tangent_bug,bug0 --set mission.stuck_timeout_s=60 "
                  "--quiet --out '" +
                  out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);  // runs that end early are results, not failures
  const std::string csv = read_file(out / "compare.csv");
  CHECK_THAT(csv, Catch::Contains("trap_u_facing,tangent_bug,completed,"));
  CHECK_THAT(csv, Catch::Contains("trap_u_facing,bug0,stuck,"));
  CHECK_THAT(csv, Catch::Contains("trap_closed_ring,tangent_bug,unreachable,"));
  CHECK_THAT(read_file(out / "compare.md"), Catch::Contains("| trap_u_facing | completed · "));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);  // header and 2 x 2 runs
  CHECK(fs::exists(out / "u_facing" / "bug0" / "trajectory.png"));
  const auto bad = run_protean("compare '" + kWorlds + "/traps/u_facing.yaml' --avoiders nosuch --quiet --out '" +
                               (fs::path(dir.path()) / "bad").string() + "'");
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("--avoiders: expected avoider names among"));
}
