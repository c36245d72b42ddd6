// protean run SCENARIO: simulate headless and write a run folder.
#include "tools/protean/run_command.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/frame_writer.hpp"
#include "render/run_folder_plot.hpp"
#include "sim/run/folder_lock.hpp"
#include "sim/run/run_folder.hpp"
#include "sim/run/run_scenario.hpp"
#include "sim/run/team_run.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/number_format.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/plugin_options.hpp"
#include "tools/protean/progress_bar.hpp"

namespace protean::tools {

namespace {

/// The simulation a SIGINT/SIGTERM should stop (one run per process at a time).
std::atomic<sim::Simulation*> g_running{nullptr};

std::atomic<sim::TeamRun*> g_running_team{nullptr};

extern "C" void stop_running_simulation(int) {
  if (sim::Simulation* simulation = g_running.load()) simulation->request_stop();
  if (sim::TeamRun* team = g_running_team.load()) team->request_stop();
}

/// runs/NAME-DATE-TIME, numbered if that is taken (two runs in the same second).
std::string default_out_dir(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string base = "runs/" + name + "-" + stamp;
  std::string dir = base;
  for (int n = 2; std::filesystem::exists(dir); ++n) dir = base + "-" + std::to_string(n);
  return dir;
}

/// The folder a run writes: `out` itself, or (to replace a run there) a hidden sibling
/// that is swapped in when the run has finished. Locked for the run's life.
struct OutputFolder {
  std::filesystem::path out;
  std::filesystem::path write_dir;
  bool created = false;  ///< `out` did not exist before
  std::optional<sim::FolderLock> out_lock;
  std::optional<sim::FolderLock> write_lock;
  bool replacing() const { return write_dir != out; }
};

/// Takes `out` for a run, or says why not (exit 2, nothing written).
std::optional<OutputFolder> take_output_folder(std::filesystem::path out, bool overwrite) {
  namespace fs = std::filesystem;
  if (out.filename().empty()) out = out.parent_path();  // "DIR/"
  OutputFolder folder;
  folder.out = out;
  folder.write_dir = out;
  folder.created = !fs::exists(out);
  folder.out_lock = lock_output_folder(out);
  if (!folder.out_lock) return std::nullopt;
  std::error_code ec;
  long holder = 0;
  const auto contents = sim::inspect_output_folder(out);
  if (contents.kind == sim::FolderContents::Kind::other) {
    std::fprintf(stderr, "protean: %s is not empty and holds no run (%s); choose another --out\n", out.string().c_str(),
                 contents.description.c_str());
    return std::nullopt;
  }
  if (contents.kind == sim::FolderContents::Kind::run) {
    if (!overwrite) {
      std::fprintf(stderr, "protean: %s already holds %s; add --overwrite to replace it, or choose another --out\n",
                   out.string().c_str(), contents.description.c_str());
      return std::nullopt;
    }
    // Overwrites that were killed left their half-written runs beside the folder: gone now.
    const std::string prefix = "." + out.filename().string() + ".overwrite-";
    for (const auto& entry : fs::directory_iterator(out.parent_path().empty() ? "." : out.parent_path(), ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(prefix, 0) == 0 && !sim::folder_writer(entry.path())) fs::remove_all(entry.path(), ec);
    }
    folder.write_dir = out.parent_path() / (prefix + std::to_string(::getpid()));
    fs::remove_all(folder.write_dir, ec);
    fs::create_directories(folder.write_dir, ec);
    if (ec) {
      std::fprintf(stderr, "protean: cannot create %s: %s\n", folder.write_dir.string().c_str(), ec.message().c_str());
      return std::nullopt;
    }
    folder.write_lock = sim::FolderLock::try_lock(folder.write_dir, &holder);
  }
  return folder;
}

/// Undoes what taking the folder did, when the run does not happen.
void give_back(OutputFolder& folder) {
  std::error_code ec;
  if (folder.replacing()) std::filesystem::remove_all(folder.write_dir, ec);
  if (folder.created) std::filesystem::remove_all(folder.out, ec);
}

/// Takes the run's folder (locked, checked) before anything is written into it, with room
/// for `robots` runs of `scenario`, and points `run_options` at it; says why not (nothing
/// written) and returns none when it cannot.
std::optional<OutputFolder> open_run_folder(const RunCommandOptions& options, const sim::Scenario& scenario,
                                            std::size_t robots, sim::RunOptions& run_options) {
  auto folder =
      take_output_folder(options.out_dir.empty() ? default_out_dir(scenario.name) : options.out_dir, options.overwrite);
  if (!folder) return std::nullopt;
  run_options.out_dir = folder->write_dir;
  run_options.write_trajectory = !options.no_trajectory;
  try {
    sim::prepare_run_folder(run_options.out_dir);
    sim::check_free_space(run_options.out_dir,
                          sim::estimated_output_bytes(scenario) * static_cast<std::uint64_t>(robots));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: %s\n", e.what());
    give_back(*folder);
    return std::nullopt;
  }
  return folder;
}

/// A run written beside the old one it replaces takes its place whole, and only if it ran
/// to an end; false when the swap failed (the new run is then where it was written).
bool put_in_place(OutputFolder& folder, sim::RunStatus status) {
  if (!folder.replacing()) return true;
  std::error_code ec;
  if (status == sim::RunStatus::interrupted || status == sim::RunStatus::output_error) {
    std::filesystem::remove_all(folder.write_dir, ec);
    std::fprintf(stderr, "protean: the run did not finish (%s); the old run in %s is kept\n",
                 std::string(sim::to_string(status)).c_str(), folder.out.string().c_str());
    return true;
  }
  folder.write_lock->release();
  try {
    sim::replace_folder(folder.out, folder.write_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: %s; the new run is in %s\n", e.what(), folder.write_dir.string().c_str());
    return false;
  }
  return true;
}

/// The run's frame writer into `out_dir`, when its scenario asks for frames or a video
/// (else `frames` stays empty); false, said, when it cannot draw them.
bool open_frames(const sim::Scenario& scenario, const std::filesystem::path& out_dir,
                 std::unique_ptr<render::FrameWriter>& frames) {
  if (!scenario.output.frames && !scenario.output.video) return true;
  try {
    frames = std::make_unique<render::FrameWriter>(
        scenario, out_dir,
        scenario.output.frame_camera == "overview" ? render::CameraMode::overview : render::CameraMode::chase,
        scenario.output.frames, scenario.output.video);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot draw frames: %s (run without --frames)\n", e.what());
    return false;
  }
  return true;
}

/// Closes the frames' video, saying what went wrong if anything did.
void close_frames(std::unique_ptr<render::FrameWriter>& frames) {
  if (!frames) return;
  const std::string note = frames->finish();
  if (!note.empty()) std::fprintf(stderr, "protean: %s\n", note.c_str());
  frames.reset();
}

/// A team's run (team.size > 1): a folder per robot and team.json (sim/run/team_run.hpp).
int run_team(const RunCommandOptions& options, const sim::Scenario& scenario) {
  if ((scenario.output.frames || scenario.output.video) && !sim::TeamRun::frame_rate_fits(scenario)) {
    std::fprintf(stderr,
                 "protean: a team's frames are drawn at its ticks: output.frame_rate_hz %lld must divide "
                 "controller.rate_hz %lld (--fps)\n",
                 static_cast<long long>(scenario.output.frame_rate_hz),
                 static_cast<long long>(scenario.controller.rate_hz));
    return kExitBadInput;
  }
  auto team = std::make_unique<sim::TeamRun>(scenario);
  sim::RunOptions run_options;
  auto folder = open_run_folder(options, scenario, team->size(), run_options);
  if (!folder) return kExitBadInput;
  std::unique_ptr<render::FrameWriter> frames;
  if (!open_frames(scenario, run_options.out_dir, frames)) return kExitBadInput;
  sim::TeamRun::FrameHook on_frame;
  if (frames) on_frame = [&frames](std::span<const sim::Simulation* const> robots, double) { frames->capture(robots); };
  ProgressBar bar("team " + scenario.name, !options.quiet);
  run_options.on_progress = [&bar](const sim::RunProgress& p) {
    bar.update(p.fraction, "t=" + std::to_string(static_cast<long>(p.sim_time_s)) + " s, robot 0's laps " +
                               std::to_string(p.laps_completed));
  };
  g_running_team.store(team.get());
  std::signal(SIGINT, stop_running_simulation);
  std::signal(SIGTERM, stop_running_simulation);
  sim::TeamResult result;
  try {
    result = team->run(run_options, {}, on_frame);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: the team's results could not be written: %s; nothing in %s is complete\n", e.what(),
                 run_options.out_dir.string().c_str());
    return kExitRunFailed;
  }
  g_running_team.store(nullptr);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  bar.finish();
  close_frames(frames);
  std::vector<sim::Scenario> robots;
  for (std::size_t k = 0; k < team->size(); ++k) robots.push_back(team->robot_scenario(k));
  team.reset();
  if (scenario.output.render && !options.no_trajectory) {
    try {
      for (std::size_t k = 0; k < robots.size(); ++k)
        render::render_run_images(run_options.out_dir / sim::TeamRun::robot_folder(k), robots[k]);
      render::render_team_folder(run_options.out_dir, run_options.out_dir / "trajectory.png", scenario.output);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "protean: the team's files are written, but not its images: %s\n", e.what());
    }
  }
  if (!put_in_place(*folder, result.status)) return kExitInternalError;
  if (!options.quiet) {
    std::printf("%s: a team of %zu, %s, %.1f s simulated in %.2f s, %lld collisions -> %s\n", scenario.name.c_str(),
                robots.size(), std::string(sim::to_string(result.status)).c_str(), result.sim_time_s,
                result.wall_time_s, static_cast<long long>(result.collisions), folder->out.string().c_str());
    for (std::size_t k = 0; k < result.robots.size(); ++k) {
      const auto& r = result.robots[k];
      std::printf("  robot %zu: %s, %lld %s%s%s\n", k, std::string(sim::to_string(r.status)).c_str(),
                  static_cast<long long>(r.laps_completed), r.laps_completed == 1 ? "lap" : "laps",
                  r.message.empty() ? "" : ": ", r.message.c_str());
    }
  }
  return sim::is_success(result.status) ? kExitOk : kExitRunFailed;
}

}  // namespace

int run_scenario_command(const RunCommandOptions& options, const std::function<void(sim::RunOptions&)>& adjust) {
  // The options that set a scenario key, as overrides like any --set (so they are
  // validated the same way), each the option's name and "key=value" when given.
  std::vector<std::pair<const char*, std::string>> set_by_option;
  const auto option_sets = [&](bool given, const char* option, const char* key, const std::string& value) {
    if (given) set_by_option.emplace_back(option, std::string(key) + "=" + value);
  };
  const auto list_of = [](const auto& values) {
    std::string list;
    for (const auto v : values) list += (list.empty() ? "" : ", ") + std::to_string(v);
    return "[" + list + "]";
  };
  option_sets(options.duration_s >= 0.0, "--duration", "duration_s", sim::format_number(options.duration_s));
  option_sets(options.laps >= 0, "--laps", "mission.laps", std::to_string(options.laps));
  option_sets(options.no_render, "--no-render", "output.render", "false");
  // The image is drawn from trajectory.csv: without it there is none.
  option_sets(options.no_trajectory && !options.no_render, "--no-trajectory", "output.render", "false");
  option_sets(options.frames, "--frames", "output.frames", "true");
  option_sets(options.video, "--video", "output.video", "true");
  option_sets(options.fps > 0, "--fps", "output.frame_rate_hz", std::to_string(options.fps));
  option_sets(options.frame_size_px.size() == 2, "--size", "output.frame_size_px", list_of(options.frame_size_px));
  option_sets(!options.camera.empty(), "--camera", "output.frame_camera", options.camera);
  option_sets(!options.laps_shown.empty(), "--laps-shown", "output.laps_shown", list_of(options.laps_shown));
  // An option and a --set of the key it sets, both given: the option would win unseen.
  std::vector<ClaimedKey> claimed;
  std::vector<std::string> overrides = options.overrides;
  for (const auto& [option, set] : set_by_option) {
    claimed.push_back(
        {sim::scenario::override_key_path(set), std::string("give either ") + option + " or the --set, not both"});
    overrides.push_back(set);
  }
  if (!overrides_free_of("run's option", options.overrides, claimed)) return kExitBadInput;

  if (!load_plugins(options.plugins)) return kExitBadInput;
  const sim::Scenario scenario = sim::scenario::load_scenario_file(options.file, overrides);
  if (sim::TeamRun::needed(scenario) || options.as_team) return run_team(options, scenario);

  // Build the world first: a bad URDF or mesh is bad input, and leaves no run folder.
  auto simulation = std::make_unique<sim::Simulation>(scenario);

  sim::RunOptions run_options;
  auto folder = open_run_folder(options, scenario, 1, run_options);
  if (!folder) return kExitBadInput;

  ProgressBar bar("run " + scenario.name, !options.quiet);
  run_options.on_progress = [&bar, &options](const sim::RunProgress& p) {
    bar.update(p.fraction,
               "t=" + std::to_string(static_cast<long>(p.sim_time_s)) + " s, laps " + std::to_string(p.laps_completed));
    if (!options.progress_file.empty()) {
      std::FILE* file = std::fopen(options.progress_file.c_str(), "w");  // a parent polls it
      if (file) {
        std::fprintf(file, "%.4f\n", p.fraction);
        std::fclose(file);
      }
    }
  };
  std::unique_ptr<render::FrameWriter> frames;
  if (!open_frames(scenario, run_options.out_dir, frames)) return kExitBadInput;
  if (frames) run_options.on_frame = [&frames](const sim::Simulation& s, double) { frames->capture(s); };
  if (adjust) adjust(run_options);
  g_running.store(simulation.get());
  std::signal(SIGINT, stop_running_simulation);
  std::signal(SIGTERM, stop_running_simulation);
  sim::RunResult result;
  try {
    result = sim::run_scenario(scenario, *simulation, run_options);
  } catch (const std::exception& e) {
    // summary.json (or the baseline's files) could not be written.
    std::fprintf(stderr, "protean: the run's results could not be written: %s; nothing in %s is complete\n", e.what(),
                 run_options.out_dir.string().c_str());
    if (folder->replacing()) {
      std::error_code ec;
      std::filesystem::remove_all(folder->write_dir, ec);
      std::fprintf(stderr, "protean: the old run in %s is kept\n", folder->out.string().c_str());
    }
    return kExitRunFailed;
  }
  g_running.store(nullptr);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  bar.finish();
  close_frames(frames);
  // Everything the images need is in the files: the world and its record go first.
  simulation.reset();

  if (scenario.output.render) {
    // The image is drawn from the files just written, as `protean render` would.
    try {
      render::render_run_images(run_options.out_dir, scenario);
    } catch (const std::exception& e) {
      std::fprintf(stderr,
                   "protean: the run's files are written, but its image is not: %s (use --no-render "
                   "to skip images)\n",
                   e.what());
    }
  }
  if (!put_in_place(*folder, result.status)) return kExitInternalError;
  if (!options.quiet) {
    std::printf("%s: %s, %.1f s simulated in %.2f s (%.0fx real time), %lld %s -> %s\n", scenario.name.c_str(),
                std::string(sim::to_string(result.status)).c_str(), result.sim_time_s, result.wall_time_s,
                result.real_time_factor(), static_cast<long long>(result.laps_completed),
                result.laps_completed == 1 ? "lap" : "laps", folder->out.string().c_str());
    if (!result.message.empty()) std::printf("  %s\n", result.message.c_str());
  }
  if (result.status == sim::RunStatus::output_error && !folder->replacing()) {
    std::fprintf(stderr, "protean: %s; the run stopped and nothing in %s is complete\n", result.message.c_str(),
                 run_options.out_dir.string().c_str());
  }
  return sim::is_success(result.status) ? kExitOk : kExitRunFailed;
}

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand("run", "Simulate a scenario headless and write a run folder");
  sub->add_option("scenario", options->file, "scenario YAML file")->required();
  sub->add_option("--out", options->out_dir, "run folder (default: runs/NAME-DATE-TIME)");
  sub->add_option("--duration", options->duration_s, "simulated-time cap (s); sets duration_s")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--laps", options->laps, "laps to complete; sets mission.laps")->check(CLI::NonNegativeNumber);
  sub->add_option("--set", options->overrides, "override a key: key.path=value (repeatable)");
  sub->add_option("--plugin", options->plugins, "load avoiders or sensor filters from a shared library (repeatable)");
  sub->add_flag("--quiet,-q", options->quiet, "no progress bar, no summary line");
  sub->add_flag("--no-render", options->no_render, "do not render images (sets output.render=false)");
  sub->add_flag("--team", options->as_team,
                "write a team's folders (robot0/, team.json with its figures) even for one robot, as a team of one");
  sub->add_flag("--no-trajectory", options->no_trajectory,
                "do not write trajectory.csv, nor so the image (a sweep's runs without --keep-runs); every other "
                "file and figure is the same");
  sub->add_flag("--overwrite", options->overwrite,
                "replace a run already in --out: the new one is written beside it and takes its place when it ends");
  sub->add_flag("--frames", options->frames, "write 3D frames/000000.png ... (sets output.frames)");
  sub->add_flag("--video", options->video, "assemble video.mp4 with ffmpeg (sets output.video)");
  sub->add_option("--fps", options->fps, "frames per simulated second (sets output.frame_rate_hz)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--size", options->frame_size_px, "frame size WxH in pixels (sets output.frame_size_px)")
      ->delimiter('x')
      ->expected(2)
      ->check(CLI::Range(16, 8192));
  sub->add_option("--camera", options->camera, "chase or overview (sets output.frame_camera)");
  sub->add_option("--laps-shown", options->laps_shown,
                  "laps drawn in trajectory.png, e.g. 1,2,3 (sets output.laps_shown)")
      ->delimiter(',');
  sub->add_option("--progress-file", options->progress_file, "write the fraction done to this file now and then")
      ->group("");  // for parents such as table1 and sweep
  return {sub, [options]() { return run_scenario_command(*options); }};
}

}  // namespace protean::tools
