#pragma once
// Named numeric columns of a run's trajectory.csv, read back for the analyses that work
// from the recorded file alone (the perimeter's penetration detection).

#include <filesystem>
#include <string>
#include <vector>

namespace protean::sim {

/// The columns `names` of the CSV `file`, in that order, each one value per row (NaN for
/// an empty or unreadable cell; rows shorter than the last column named are skipped).
/// Throws std::runtime_error naming the file when it cannot be read or lacks a column.
std::vector<std::vector<double>> read_csv_columns(const std::filesystem::path& file,
                                                  const std::vector<std::string>& names);

}  // namespace protean::sim
