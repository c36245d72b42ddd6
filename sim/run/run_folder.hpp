#pragma once
// One folder per run, holding the files of DESIGN.md. This writes the ones every run
// has: the resolved scenario and the summary.

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "controllers/core/types.hpp"
#include "sim/run/run_result.hpp"
#include "sim/run/step_profile.hpp"
#include "sim/run/trajectory_table.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// Progress of a running simulation, for progress bars.
struct RunProgress {
  double sim_time_s = 0.0;
  double fraction = 0.0;  ///< of the expected run, in [0, 1]
  std::int64_t laps_completed = 0;
};

class Simulation;

struct RunOptions {
  std::filesystem::path out_dir;
  std::function<void(const RunProgress&)> on_progress;  ///< called now and then; may be empty
  /// Called every 1 / output.frame_rate_hz of simulated time, after the physics step, with
  /// read-only access (drawing frames must not change the run); may be empty.
  std::function<void(const Simulation&, double t_s)> on_frame;
  /// Called after each scan of the real world (the sensor's rate), before the controllers
  /// see it: Simulation::real_scan() is the scan taken at `t_s`, the engine's pose the one
  /// it was taken from. Read-only, like on_frame; may be empty.
  std::function<void(const Simulation&, double t_s)> on_scan;
  /// Called after each control tick's decision: Simulation::sensed_scan() is what the
  /// avoider saw at `t_s` (the real scan with the fence and the FTOs in it), `command`
  /// what the wheels were then asked for. Read-only; may be empty.
  std::function<void(const Simulation&, double t_s, const controllers::DriveCommand& command)> on_decision;
  /// When set, filled with the wall time of each phase of the tick order (for benchmarks).
  StepProfile* profile = nullptr;
  /// When set, trajectory.csv's columns are also kept here as the rows are written.
  TrajectoryTable* trajectory_table = nullptr;
  /// Process trajectory rows and the adversaries' samples on a thread beside the loop
  /// (sim/run/recording_pipeline.hpp); without it the loop does, a batch at a time. The
  /// files and metrics are the same either way.
  bool recording_thread = true;
  /// Write trajectory.csv (and fill trajectory_table). Without it every other file and
  /// metric is the same: a study that keeps only summaries spares the rows' cost.
  bool write_trajectory = true;
};

/// Creates `dir` (and parents) and checks it is writable; throws std::runtime_error if not.
void prepare_run_folder(const std::filesystem::path& dir);

/// What an output folder holds before anything is written into it.
struct FolderContents {
  enum class Kind {
    empty,  ///< missing, empty, or only a lock file a writer left
    run,    ///< a run's files (finished or not)
    other,  ///< files that are not a run's
  };
  Kind kind = Kind::empty;
  std::string description;  ///< for people: "a run of 'fig2' (completed)", "files such as notes.txt"
};
FolderContents inspect_output_folder(const std::filesystem::path& dir);

/// Puts `fresh` in the place of `old` (sibling folders): `old` is renamed aside, `fresh`
/// takes its name, then the old one is removed. Throws std::runtime_error on failure.
void replace_folder(const std::filesystem::path& old_dir, const std::filesystem::path& fresh_dir);

/// About how many bytes a run of `scenario` writes (trajectory.csv dominates; laps runs
/// are guessed at twice the contour's length at cruise speed; the FTO-free baseline
/// counts too).
std::uint64_t estimated_output_bytes(const Scenario& scenario);

/// Throws std::runtime_error, saying how much is needed and free, when the disk holding
/// `dir` has less than `bytes` available: a clear error before the run, not after it.
void check_free_space(const std::filesystem::path& dir, std::uint64_t bytes);

/// Writes scenario.yaml: the resolved scenario.
void write_resolved_scenario(const std::filesystem::path& dir, const Scenario& scenario);

/// Writes summary.json: status, times, seed, versions, the result's counts and, when
/// given, the run's metrics (a JSON object).
void write_summary(const std::filesystem::path& dir, const Scenario& scenario, const RunResult& result,
                   const nlohmann::ordered_json& metrics = nullptr);

}  // namespace protean::sim
