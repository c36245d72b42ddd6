// protean sensitivity: twin runs whose cat-map seeds differ by epsilon.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST_CASE("sensitivity: the epsilon = 0 twin is identical, and smaller seed errors part later", "[cli][sensitivity]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "sens";
  const auto result = run_protean("sensitivity '" + kWorlds +
                                  "/paper_empty.yaml' --seed-errors 1e-3,1e-9 --laps 4 "
                                  "--set physics.engine=kinematic --quiet --out '" +
                                  out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  // seed_error, identical, first_fto_differs, first_fto_diverged, ftos_predicted, ...
  const auto rows = csv_rows(out / "sensitivity.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0][0] == "0");
  CHECK(rows[0][1] == "1");
  CHECK(rows[0][2].empty());  // no FTO differs at all
  CHECK(rows[1][1] == "0");
  CHECK(rows[1][2] == "1");  // the seed is the first state: the first FTO already differs
  REQUIRE_FALSE(rows[1][3].empty());
  REQUIRE_FALSE(rows[2][3].empty());
  // 1e-3 parts within a couple of FTOs, 1e-9 some 14 FTOs later (2.39 per decade).
  const int early = std::stoi(rows[1][3]);
  const int late = std::stoi(rows[2][3]);
  CHECK(early <= 3);
  CHECK(late - early >= 10);
  CHECK(late - early <= 18);
  CHECK(fs::exists(out / "sensitivity.png"));
  CHECK(fs::exists(out / "sensitivity.md"));
  // A source it cannot perturb, and a claimed key, are refused.
  const auto keyed =
      run_protean("sensitivity '" + kWorlds + "/paper_empty.yaml' --set fto.source=keyed --quiet --out '" +
                  (fs::path(dir.path()) / "k").string() + "'");
  CHECK(keyed.exit_status == 2);
  CHECK_THAT(keyed.output, Catch::Contains("cat_map or cat_map_lattice"));
  const auto claimed =
      run_protean("sensitivity '" + kWorlds + "/paper_empty.yaml' --set fto.seed_xy=[0.2,0.3] --quiet --out '" +
                  (fs::path(dir.path()) / "c").string() + "'");
  CHECK(claimed.exit_status == 2);
}
