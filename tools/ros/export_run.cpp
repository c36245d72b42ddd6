// protean export's work, in the ROS module (tools/protean/ros_commands_api.hpp): make the
// run again, check it against the folder's trajectory.csv, write the bag.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/run/team_run.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/ros_commands_api.hpp"
#include "tools/ros/bag_export.hpp"
#include "tools/ros/run_capture.hpp"

namespace protean::ros_bridge {

namespace fs = std::filesystem;

namespace {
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
}  // namespace

int export_run(const tools::ExportRequest& request) {
  const fs::path dir(request.run_dir);
  try {
    ScratchFolder scratch;
    std::printf(
        "protean: making the run of %s again (its scans, the avoider's view and its commands are not kept in a "
        "run folder)\n",
        dir.string().c_str());
    std::fflush(stdout);
    // One run, or a team's runs (each robot checked against its own folder).
    std::vector<CapturedRun> runs;
    const bool team = fs::exists(dir / "team.json");
    if (team) {
      runs = capture_team(dir, scratch.path);
    } else {
      runs.push_back(capture_run(dir, scratch.path));
    }
    std::vector<const CapturedRun*> robots;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const TrajectoryCheck& check = runs[k].check;
      const std::string file =
          dir.string() + (team ? "/" + sim::TeamRun::robot_folder(k) : std::string()) + "/trajectory.csv";
      if (check.compared && !check.identical) {
        std::fprintf(stderr,
                     "protean: export: the run made again differs from %s from data row %lld on: the folder was "
                     "written by another build of protean, or edited. Nothing written; run the scenario again with "
                     "this build and export that\n",
                     file.c_str(), static_cast<long long>(check.first_difference_row.value_or(0)));
        return tools::kExitRunFailed;
      }
      if (check.compared) {
        std::printf("protean: the run made again matches %s (%lld rows, byte for byte)\n", file.c_str(),
                    static_cast<long long>(check.rows));
      } else {
        std::printf("protean: %s is not there (a run with --no-trajectory): the run made again is not checked\n",
                    file.c_str());
      }
      robots.push_back(&runs[k]);
    }
    const TopicCounts counts = write_bag(robots, request.bag);
    std::printf("wrote %s:", request.bag.c_str());
    for (const auto& [topic, n] : counts) std::printf(" %s %lld", topic.c_str(), static_cast<long long>(n));
    std::printf("\n");
    return tools::kExitOk;
  } catch (const CaptureError& e) {
    std::fprintf(stderr, "protean: export: %s\n", e.what());
    return tools::kExitBadInput;
  }
}

}  // namespace protean::ros_bridge
