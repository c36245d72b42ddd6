// protean export RUN_DIR --bag FILE: a run as a ROS 1 bag (tools/ros/bag_export.hpp), for
// RViz, Foxglove, PlotJuggler and the rosbag readers (docs/ros.md). What the run folder
// does not keep (the scans, the avoider's view, the commands) is made again by running
// the folder's own resolved scenario, and the re-run's trajectory is checked against
// the folder's trajectory.csv before anything is written.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "tools/protean/commands.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/ros_commands_api.hpp"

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

int export_command(const ExportOptions& options) {
  if (!not_being_written(fs::path(options.run_dir)) || !bag_path_usable(options)) return kExitBadInput;
  const RosCommands* ros = ros_commands_or_say("export --bag");
  if (ros == nullptr) return kExitBadInput;
  return ros->export_bag({options.run_dir, fs::absolute(options.bag).string()});
}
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
