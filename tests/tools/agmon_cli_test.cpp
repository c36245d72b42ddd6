// protean agmon: Agmon's abstract model from the command line.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"

using Catch::Matchers::WithinAbs;
using protean::test::run_process;
using protean::test::run_protean;
using protean::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("agmon prints the hand-worked d = 3, t = 2, tau = 1 case, as tables and as JSON", "[cli][agmon]") {
  // PPD = [p, p, 1 - p] (docs/controllers.md, "The abstract Agmon model").
  const auto json = run_process("'" PROTEAN_EXE "' agmon --d 3 --t 2 --tau 1 --p 0.1 --json 2>/dev/null");
  INFO(json.output);
  REQUIRE(json.exit_status == 0);
  const auto j = nlohmann::json::parse(json.output);
  REQUIRE(j["ppd"].size() == 3);
  CHECK_THAT(j["ppd"][0].get<double>(), WithinAbs(0.1, 1e-12));
  CHECK_THAT(j["ppd"][1].get<double>(), WithinAbs(0.1, 1e-12));
  CHECK_THAT(j["ppd"][2].get<double>(), WithinAbs(0.9, 1e-12));
  CHECK_THAT(j["min_ppd"].get<double>(), WithinAbs(0.1, 1e-12));
  CHECK_THAT(j["p_optimal"].get<double>(), WithinAbs(0.5, 1e-5));
  CHECK_THAT(j["min_ppd_optimal"].get<double>(), WithinAbs(0.5, 1e-5));
  const auto text = run_protean("agmon --d 3 --t 2 --tau 1");
  REQUIRE(text.exit_status == 0);
  CHECK_THAT(text.output, Catch::Contains("optimal (p*)         0.5000  0.500000"));
  CHECK_THAT(text.output, Catch::Contains("PPD of each segment at p = 0.5000 (p*)"));
}

TEST_CASE("agmon refuses sizes out of range and an unwritable plot, and draws a plot", "[cli][agmon]") {
  const auto no_t = run_protean("agmon --d 3 --t 0 --tau 1");
  CHECK(no_t.exit_status == 2);
  CHECK_THAT(no_t.output, Catch::Contains("t (the intruder's steps) must be in 1..500, got 0"));
  const auto bad_p = run_protean("agmon --d 3 --t 2 --tau 1 --p 1.5");
  CHECK(bad_p.exit_status == 2);
  CHECK_THAT(bad_p.output, Catch::Contains("--p must be in [0, 1]"));
  CHECK(run_protean("agmon --d 3 --t 2").exit_status == 2);  // --tau is required
  TempDir dir;
  const fs::path missing = fs::path(dir.path()) / "no" / "agmon.png";
  const auto unwritable = run_protean("agmon --d 3 --t 2 --tau 1 --plot '" + missing.string() + "'");
  CHECK(unwritable.exit_status == 2);
  CHECK_THAT(unwritable.output, Catch::Contains("does not exist"));
  const fs::path plot = fs::path(dir.path()) / "agmon.png";
  REQUIRE(run_protean("agmon --d 10 --t 8 --tau 2 --plot '" + plot.string() + "'").exit_status == 0);
  CHECK(fs::file_size(plot) > 1000);
}
