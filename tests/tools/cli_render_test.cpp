// protean render, run --frames and --video.

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <catch2/catch.hpp>

#include "render/image.hpp"
#include "render/trajectory_plot.hpp"
#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using protean::test::cli::pixels_near;
using protean::test::cli::read_file;
namespace fs = std::filesystem;

TEST_CASE("run draws trajectory.png and render redraws it from the files", "[cli][render]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 30 --out '" +
                                  out.string() + "' --set output.image_size_px=[400,300]");
  INFO(result.output);
  REQUIRE(result.exit_status == 0);
  REQUIRE(fs::exists(out / "trajectory.png"));
  const std::string png = read_file(out / "trajectory.png");
  REQUIRE(png.size() > 24);
  CHECK(png.substr(1, 3) == "PNG");
  auto big_endian = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  CHECK(big_endian(16) == 400u);  // IHDR width and height
  CHECK(big_endian(20) == 300u);

  const auto redraw =
      run_protean("render '" + out.string() + "' --size 640x480 --slip --out '" + (out / "slip.png").string() + "'");
  INFO(redraw.output);
  CHECK(redraw.exit_status == 0);
  // The slip image: a colour bar from the low-slip blue to red in the legend, and the
  // path drawn in the slip colours (mostly low slip on dry ground), not the lap colours.
  const auto image = protean::render::read_png(out / "slip.png");
  REQUIRE(image.width == 640);
  auto count = [&](protean::render::Rgba colour, int x0, int x1) { return pixels_near(image, colour, 30, x0, x1); };
  const int legend_x = static_cast<int>(640 - 0.07 * 480 - 0.12 * 640);  // trajectory_plot's legend column
  using protean::render::palette::slip;
  CHECK(count(slip(0.0), legend_x, 640) > 20);                       // the bar's bottom
  CHECK(count(slip(0.5), legend_x, 640) > 20);                       // its middle
  CHECK(count(slip(1.0), legend_x, 640) > 20);                       // its top
  CHECK(count(slip(0.0), 0, legend_x) > 100);                        // the path, at low slip
  CHECK(count(protean::render::palette::lap(1), 0, legend_x) == 0);  // no lap colours
  CHECK(run_protean("render /nonexistent").exit_status == 2);
  const auto bad = run_protean("render '" + dir.path() + "'");  // a folder that is no run
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("scenario.yaml"));

  const auto none = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 5 --no-render --out '" +
                                (fs::path(dir.path()) / "quiet").string() + "'");
  CHECK(none.exit_status == 0);
  CHECK_FALSE(fs::exists(fs::path(dir.path()) / "quiet" / "trajectory.png"));
}

TEST_CASE("drawing frames does not change the run", "[cli][render][3d]") {
  TempDir dir;
  std::string trajectories[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = fs::path(dir.path()) / ("run" + std::to_string(i));
    const auto result =
        run_protean("run '" + kWorlds + "/paper_obstacles.yaml' --quiet --no-render --duration 20 --out '" +
                    out.string() + "'" + (i == 1 ? " --frames --fps 2 --size 160x120" : ""));
    INFO(result.output);
    REQUIRE(result.exit_status == 0);
    trajectories[i] = read_file(out / "trajectory.csv");
    if (i == 1) {
      CHECK(fs::exists(out / "frames" / "000000.png"));
      CHECK(fs::exists(out / "frames" / "000039.png"));
      CHECK_FALSE(fs::exists(out / "frames" / "000040.png"));
    }
  }
  CHECK(trajectories[0] == trajectories[1]);
}

TEST_CASE("video through ffmpeg: video.mp4, or a clear message when ffmpeg is missing", "[cli][render][3d]") {
  TempDir dir;
  const fs::path out = fs::path(dir.path()) / "run";
  const auto result = run_protean("run '" + kWorlds +
                                  "/paper_empty.yaml' --no-render --duration 5 --video --fps 4 "
                                  "--size 160x120 --quiet --out '" +
                                  out.string() + "'");
  INFO(result.output);
  CHECK(result.exit_status == 0);
  const bool have_ffmpeg = protean::test::run_process("command -v ffmpeg").exit_status == 0;
  // CI installs ffmpeg (tools/install_deps.sh): there the video must be made for real.
  if (const char* ci = std::getenv("PROTEAN_CI"); ci != nullptr && *ci != 0) REQUIRE(have_ffmpeg);
  if (have_ffmpeg) {
    REQUIRE(fs::exists(out / "video.mp4"));
    // 5 simulated seconds at 4 frames a second: 20 frames of 160 x 120, a 5 s video.
    const auto probe = protean::test::run_process(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames "
        "-show_entries format=duration -of default=noprint_wrappers=1 '" +
        (out / "video.mp4").string() + "'");
    INFO(probe.output);
    REQUIRE(probe.exit_status == 0);
    CHECK_THAT(probe.output, Catch::Contains("width=160"));
    CHECK_THAT(probe.output, Catch::Contains("height=120"));
    CHECK_THAT(probe.output, Catch::Contains("nb_read_frames=20"));
    CHECK_THAT(probe.output, Catch::Contains("duration=5.0"));
  } else {
    CHECK_FALSE(fs::exists(out / "video.mp4"));
    CHECK_THAT(result.output, Catch::Contains("ffmpeg is not installed"));
  }
}

TEST_CASE("a team's frames draw every robot in its own colour, and the team's run is unchanged by them",
          "[cli][render][3d][team]") {
  // A team of three on paper_empty (kinematic), 10 s at 2 frames a second from above: 20
  // frames, each robot's trail in trajectory.png's colour for it. A frame rate that does
  // not divide the team's tick (20 Hz) is refused before anything is written.
  TempDir dir;
  std::string trajectories[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = fs::path(dir.path()) / ("team" + std::to_string(i));
    const auto result = run_protean(
        "run '" + kWorlds + "/paper_empty.yaml' --quiet --no-render --duration 10 --set physics.engine=kinematic " +
        "--set team.size=3 --out '" + out.string() + "'" +
        (i == 1 ? " --frames --fps 2 --size 480x360 --camera overview" : ""));
    INFO(result.output);
    REQUIRE(result.exit_status == 0);
    trajectories[i] = read_file(out / "robot1" / "trajectory.csv");
    if (i == 1) {
      CHECK(fs::exists(out / "frames" / "000019.png"));
      CHECK_FALSE(fs::exists(out / "frames" / "000020.png"));
      const auto image = protean::render::read_png(out / "frames" / "000019.png");
      for (int k = 1; k <= 3; ++k) {
        const int n = pixels_near(image, protean::render::palette::lap(k), 16);
        INFO("robot " << k - 1 << "'s colour: " << n << " pixels");
        CHECK(n > 20);  // measured 44 to 79; 0 in the single-robot colours
      }
    }
  }
  CHECK(trajectories[0] == trajectories[1]);
  const fs::path refused = fs::path(dir.path()) / "refused";
  const auto bad = run_protean("run '" + kWorlds + "/paper_empty.yaml' --quiet --duration 6 --set team.size=2 " +
                               "--set physics.engine=kinematic --frames --fps 3 --out '" + refused.string() + "'");
  CHECK(bad.exit_status == 2);
  CHECK_THAT(bad.output, Catch::Contains("frame_rate_hz 3 must divide controller.rate_hz 20"));
  CHECK_FALSE(fs::exists(refused));
}
