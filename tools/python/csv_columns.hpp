#pragma once
// A CSV file of ours (trajectory.csv, laps.csv, ftos.csv, sweep.csv) read into columns:
// a column whose every non-empty cell is a number is numeric (empty cells NaN), any
// other column is text. Fields may be quoted ("a, b" with "" for a quote).

#include <filesystem>

#include "sim/run/trajectory_table.hpp"

namespace protean::python {

/// Throws std::runtime_error naming the file and line for a row of the wrong width.
sim::TrajectoryTable read_csv_columns(const std::filesystem::path& file);

}  // namespace protean::python
