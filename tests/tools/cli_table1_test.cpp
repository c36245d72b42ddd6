// protean table1 end to end.

#include <cmath>
#include <filesystem>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("table1 runs end to end and every number it writes is finite", "[cli][table1]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "t1";
  const auto result = run_protean("table1 --laps 2 --cases 1,5 --quiet --jobs 2 --out '" + out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  REQUIRE(fs::exists(out / "table1.md"));
  const std::string md = read_file(out / "table1.md");
  CHECK_THAT(md, Catch::Contains("| FTO-free |"));
  CHECK_THAT(md, Catch::Contains("| 5 | 2-20 | 0.3-5.0 | 11.35 | 13.65 |"));
  std::istringstream csv(read_file(out / "table1.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');  // the case label
    int filled = 0;
    for (int column = 1; std::getline(cells, cell, ','); ++column) {
      if (cell.empty()) continue;
      INFO("row " << rows << " column " << column << ": '" << cell << "'");
      const double value = std::stod(cell);
      CHECK(std::isfinite(value));
      ++filled;
    }
    CHECK(filled > 10);
  }
  CHECK(rows == 3);  // the FTO-free baseline and cases 1 and 5
}

TEST_CASE("table1 repeats cases over seeds and takes another source and avoider", "[cli][table1]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "t1";
  const auto result = run_protean(
      "table1 --laps 1 --cases 1 --repeat 2 --source mt19937 --avoider bug0 --quiet "
      "--out '" +
      out.string() + "'");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  CHECK(fs::exists(out / "case1-r1" / "summary.json"));
  CHECK(fs::exists(out / "case1-r2" / "summary.json"));
  const std::string md = read_file(out / "table1.md");
  CHECK_THAT(md, Catch::Contains("source mt19937, avoider bug0, 2 seed(s) per case"));
  CHECK_THAT(md, Catch::Contains(" ± "));  // mean and spread over the two seeds
  CHECK_THAT(read_file(out / "case1-r1" / "scenario.yaml"), Catch::Contains("avoider: \"bug0\""));
  CHECK(read_file(out / "case1-r1" / "ftos.csv") != read_file(out / "case1-r2" / "ftos.csv"));  // different seeds
  CHECK_THAT(read_file(out / "table1.csv"), Catch::Contains("rmsd_m_std"));
  CHECK(run_protean("table1 --cases 9 --quiet --out '" + (fs::path(dir.path()) / "bad").string() + "'").exit_status ==
        2);
}
