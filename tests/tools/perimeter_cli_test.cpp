// protean perimeter: penetration detection from run folders' files alone.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/support/run_process.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
namespace fs = std::filesystem;

namespace {

/// A run folder by hand: the square (2,2)-(6,6) as a closed loop, and a centre going
/// round it counter-clockwise at 1 m/s from (2,2), every 0.05 s for three laps (48 s).
void write_square_run(const fs::path& dir, bool loop) {
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << "version: 1\nmission: {waypoints_m: [[2, 2], [6, 2], [6, 6], [2, 6]], loop: "
                                       << (loop ? "true" : "false") << "}\n";
  std::ofstream csv(dir / "trajectory.csv");
  csv << "t_s,x_m,y_m,yaw_rad\n";
  for (int i = 0; i <= 960; ++i) {
    const double t = i * 0.05, s = std::fmod(t, 16.0);
    const int side = static_cast<int>(s / 4.0);
    const double u = s - 4.0 * side;
    const double x[] = {2 + u, 6, 6 - u, 2}, y[] = {2, 2 + u, 6, 6 - u};
    csv << t << ',' << x[side] << ',' << y[side] << ",0\n";
  }
}

}  // namespace

TEST_CASE("perimeter measures a run folder made by hand, and refuses what has no perimeter", "[cli][perimeter]") {
  TempDir dir;
  const fs::path runs = fs::path(dir.path()) / "runs";
  write_square_run(runs / "r1", true);
  const auto result = run_protean("perimeter '" + runs.string() + "' --intruder-s 4,16 --range-m 0.32 --quiet");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  const std::string md = protean::test::read_text_file((runs / "perimeter.md").string());
  // 32 sections, each passed once a lap: idleness 16 s; a full-knowledge intruder who needs
  // 4 s is never caught (15.4 s unwatched after each pass), one who needs 16 s always is.
  // The random start's weakest is the first section, 0.25 m past the corner (2,2): the
  // centre comes within 0.32 m of it 0.4 s before its pass (0.15 m before the corner), so
  // its watches are [0, 0.55], [15.85, 16.55], [31.85, 32.55] and [47.85, 48]; starts on
  // [0, 44] caught: 0.55 + 4.7 + 4.7 + 0.15 = 10.1 s, PPD 0.2295.
  CHECK_THAT(md, Catch::Contains("| r1 | 4 | 0.230 | 0.000 | 0.25 m along, at (2.25, 2.00) | 16.0 | 16.0 | 0 of 32 |"));
  CHECK_THAT(md, Catch::Contains("| r1 | 16 | 1.000 | 1.000 | "));
  CHECK(fs::file_size(runs / "perimeter.png") > 1000);
  // An open mission has no perimeter: skipped with its reason; with nothing left, status 2.
  const fs::path open = fs::path(dir.path()) / "open";
  write_square_run(open / "r1", false);
  const auto refused = run_protean("perimeter '" + open.string() + "' --quiet");
  CHECK(refused.exit_status == 2);
  CHECK_THAT(refused.output, Catch::Contains("skipped r1: its mission is not a closed loop"));
  CHECK_FALSE(fs::exists(open / "perimeter.md"));
  CHECK(run_protean("perimeter '" + (fs::path(dir.path()) / "none").string() + "'").exit_status == 2);
  CHECK(run_protean("perimeter '" + runs.string() + "' --intruder-s -1").exit_status == 2);
}
