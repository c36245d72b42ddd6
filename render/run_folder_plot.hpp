#pragma once
// Redraws a run from its recorded files (scenario.yaml, trajectory.csv, laps.csv,
// ftos.csv), so `protean render` and `protean run` make the same image.

#include <filesystem>
#include <vector>

#include "render/trajectory_plot.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::render {

/// Reads the run folder into plot data; only `laps_shown` (1-based) when not empty.
/// Throws ScenarioError / std::runtime_error when a file is missing or malformed.
TrajectoryPlotData load_run_plot(const std::filesystem::path& run_dir, const std::vector<std::int64_t>& laps_shown);

/// Renders `run_dir` into `png` with the scenario's output settings and `laps_shown`.
void render_run_folder(const std::filesystem::path& run_dir, const std::filesystem::path& png,
                       const sim::OutputConfig& output);

/// A team's folder (team.json, robot0/ ..) as one picture: each robot's whole path in a
/// colour of its own, every robot's FTOs, the world of robot 0's scenario.
TrajectoryPlotData load_team_plot(const std::filesystem::path& team_dir);

/// Renders a team's folder into `png` with `output`'s size.
void render_team_folder(const std::filesystem::path& team_dir, const std::filesystem::path& png,
                        const sim::OutputConfig& output);

/// The images `protean run` draws when a run has ended (output.render): trajectory.png,
/// and baseline/trajectory.png when the run has its FTO-free baseline.
void render_run_images(const std::filesystem::path& run_dir, const sim::Scenario& scenario);

}  // namespace protean::render
