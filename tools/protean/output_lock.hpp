#pragma once
// The commands' output folders are written by one process at a time: each command takes
// its folder's lock before it writes anything there.

#include <filesystem>
#include <optional>

#include "sim/run/folder_lock.hpp"

namespace protean::tools {

/// Creates `dir` if needed and locks it; when that fails (another process writes it, or
/// the folder cannot be made), says why and returns empty: the command exits 2. With
/// `wait_s` > 0 it first waits that long for another writer to finish.
std::optional<sim::FolderLock> lock_output_folder(const std::filesystem::path& dir, double wait_s = 0.0);

/// Says why a command will not read `dir` (another process is writing it) and returns
/// false; true when no one is writing it.
bool not_being_written(const std::filesystem::path& dir);

}  // namespace protean::tools
