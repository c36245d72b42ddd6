// protean render RUN_DIR: redraw a run's trajectory image from its recorded files (a
// team's folder: every robot in one picture, or with --robot K robot K alone).
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/run_folder_plot.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/output_lock.hpp"

namespace protean::tools {

namespace {
struct RenderOptions {
  std::string run_dir;
  std::string out;
  std::vector<std::int64_t> laps_shown;
  std::vector<int> size_px;
  bool labels = false;
  bool slip = false;
  std::optional<std::int64_t> robot;  ///< a team's robot K alone (its folder drawn as a run's)
};

/// The folder to draw: the run folder named, or with --robot K a team's robot K's.
std::optional<std::filesystem::path> folder_to_draw(const RenderOptions& options) {
  const std::filesystem::path dir(options.run_dir);
  if (!options.robot) return dir;
  const auto team = dir / "team.json";
  if (!std::filesystem::exists(team)) {
    std::fprintf(stderr, "protean: render: --robot: %s is not a team's folder (no team.json)\n", dir.string().c_str());
    return std::nullopt;
  }
  const auto size = nlohmann::json::parse(std::ifstream(team)).value("size", 0);
  if (*options.robot < 0 || *options.robot >= size) {
    std::fprintf(stderr, "protean: render: --robot %lld: the team has %d robots (0 to %d)\n",
                 static_cast<long long>(*options.robot), size, size - 1);
    return std::nullopt;
  }
  return dir / ("robot" + std::to_string(*options.robot));
}

int render_command(const RenderOptions& options) {
  try {
    const auto folder = folder_to_draw(options);  // a team.json that does not parse throws
    if (!folder) return kExitBadInput;
    const std::filesystem::path& dir = *folder;
    // Only a complete run is drawn: none while its writer is at work, none without its summary.
    if (!not_being_written(dir)) return kExitBadInput;
    if (std::filesystem::exists(dir / "team.json")) {
      // A team: every robot in one picture, from robot 0's settings.
      sim::OutputConfig output = sim::scenario::load_scenario_file(dir / "robot0" / "scenario.yaml").output;
      if (options.size_px.size() == 2) output.image_size_px = {options.size_px[0], options.size_px[1]};
      const auto png = options.out.empty() ? dir / "trajectory.png" : std::filesystem::path(options.out);
      render::render_team_folder(dir, png, output);
      std::printf("wrote %s\n", png.string().c_str());
      return kExitOk;
    }
    sim::OutputConfig output = sim::scenario::load_scenario_file(dir / "scenario.yaml").output;
    if (!std::filesystem::exists(dir / "summary.json")) {
      std::fprintf(stderr, "protean: %s holds no finished run (no summary.json); run it to the end first\n",
                   dir.string().c_str());
      return kExitBadInput;
    }
    if (!options.laps_shown.empty()) output.laps_shown = options.laps_shown;
    if (options.size_px.size() == 2) output.image_size_px = {options.size_px[0], options.size_px[1]};
    output.fto_labels = output.fto_labels || options.labels;
    output.slip_overlay = output.slip_overlay || options.slip;
    const std::filesystem::path png = options.out.empty() ? dir / (output.slip_overlay ? "slip.png" : "trajectory.png")
                                                          : std::filesystem::path(options.out);
    render::render_run_folder(dir, png, output);
    std::printf("wrote %s\n", png.string().c_str());
    return kExitOk;
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "protean: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: %s\n", e.what());
    return kExitBadInput;
  }
}
}  // namespace

Command add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Redraw a run folder's trajectory image from its files");
  sub->add_option("run_dir", options->run_dir, "run folder (from protean run)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", options->out, "PNG to write (default RUN_DIR/trajectory.png, or slip.png with --slip)");
  sub->add_option("--laps-shown", options->laps_shown, "laps to draw, e.g. 1,2,3")->delimiter(',');
  sub->add_option("--size", options->size_px, "image size WxH in pixels")
      ->delimiter('x')
      ->expected(2)
      ->check(CLI::Range(64, 8192));
  sub->add_flag("--labels", options->labels, "print each FTO's index");
  sub->add_flag("--slip", options->slip, "colour the path by wheel slip ratio, with a colour bar");
  sub->add_option("--robot", options->robot,
                  "a team's folder: draw robot K alone (its folder, as render TEAM/robotK draws it)");
  return {sub, [options]() { return render_command(*options); }};
}

}  // namespace protean::tools
