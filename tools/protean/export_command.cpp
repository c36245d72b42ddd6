// protean export RUN_DIR --bag FILE: a run as a ROS 1 bag (tools/ros/bag_export.hpp), for
// RViz, Foxglove, PlotJuggler and the rosbag readers (docs/ros.md). What the run folder
// does not keep (the scans, the avoider's view, the commands) is made again by running
// the folder's own resolved scenario, and the re-run's trajectory is checked against
// the folder's trajectory.csv before anything is written.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "tools/protean/commands.hpp"
#include "tools/protean/output_lock.hpp"
#ifdef PROTEAN_HAVE_ROS
#include "tools/ros/bag_export.hpp"
#include "tools/ros/run_capture.hpp"
#endif

namespace protean::tools {

namespace fs = std::filesystem;

namespace {
struct ExportOptions {
  std::string run_dir;
  std::string bag;
  bool overwrite = false;
};

/// Refuses a bag path that cannot be written, before the run is made again.
bool bag_path_usable(const ExportOptions& options) {
  const fs::path bag = fs::absolute(options.bag);
  if (bag.filename().empty() || fs::is_directory(bag)) {
    std::fprintf(stderr, "protean: export: --bag %s names a folder; give a file, e.g. %s/run.bag\n",
                 options.bag.c_str(), options.bag.c_str());
    return false;
  }
  if (!fs::is_directory(bag.parent_path())) {
    std::fprintf(stderr, "protean: export: --bag %s: the folder %s does not exist\n", options.bag.c_str(),
                 bag.parent_path().string().c_str());
    return false;
  }
  if (fs::exists(bag) && !options.overwrite) {
    std::fprintf(stderr, "protean: export: %s exists; add --overwrite to replace it\n", options.bag.c_str());
    return false;
  }
  return true;
}

#ifdef PROTEAN_HAVE_ROS
/// A folder of its own for the re-run's files, removed when done.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string name = (fs::temp_directory_path() / "protean-export-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw std::runtime_error("cannot make a scratch folder in " + name);
    path = name;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

int export_command(const ExportOptions& options) {
  const fs::path dir(options.run_dir);
  if (!not_being_written(dir) || !bag_path_usable(options)) return kExitBadInput;
  try {
    ScratchFolder scratch;
    std::printf(
        "protean: making the run of %s again (its scans, the avoider's view and its commands are not kept "
        "in a run folder)\n",
        dir.string().c_str());
    std::fflush(stdout);
    const ros_bridge::CapturedRun run = ros_bridge::capture_run(dir, scratch.path);
    const ros_bridge::TrajectoryCheck& check = run.check;
    if (check.compared && !check.identical) {
      std::fprintf(stderr,
                   "protean: export: the run made again differs from %s/trajectory.csv from data row %lld on: the "
                   "folder was written by another build of protean, or edited. Nothing written; run the scenario "
                   "again with this build (protean run %s/scenario.yaml) and export that\n",
                   dir.string().c_str(), static_cast<long long>(check.first_difference_row.value_or(0)),
                   dir.string().c_str());
      return kExitRunFailed;
    }
    if (check.compared) {
      std::printf("protean: the run made again matches trajectory.csv (%lld rows, byte for byte)\n",
                  static_cast<long long>(check.rows));
    } else {
      std::printf("protean: %s holds no trajectory.csv (run with --no-trajectory): the run made again is not checked\n",
                  dir.string().c_str());
    }
    const ros_bridge::TopicCounts counts = ros_bridge::write_bag(run, fs::absolute(options.bag));
    std::printf("wrote %s:", options.bag.c_str());
    for (const auto& [topic, n] : counts) std::printf(" %s %lld", topic.c_str(), static_cast<long long>(n));
    std::printf("\n");
    return kExitOk;
  } catch (const ros_bridge::CaptureError& e) {
    std::fprintf(stderr, "protean: export: %s\n", e.what());
    return kExitBadInput;
  }
}
#else
int export_command(const ExportOptions& options) {
  if (!bag_path_usable(options)) return kExitBadInput;
  std::fprintf(stderr,
               "protean: export --bag: this protean was built without ROS 1. Install Debian's ROS packages and "
               "build again (bash tools/setup.sh does both; docs/ros.md)\n");
  return kExitBadInput;
}
#endif
}  // namespace

Command add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export", "Write a run folder's run as a ROS 1 bag (docs/ros.md)");
  sub->add_option("run_dir", options->run_dir, "run folder (from protean run)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--bag", options->bag, "bag file to write (its folder must exist)")->required();
  sub->add_flag("--overwrite", options->overwrite, "replace the bag file if it exists");
  return {sub, [options] { return export_command(*options); }};
}

}  // namespace protean::tools
