#pragma once
// What the CLI tests share: the shipped worlds, reading a file a command wrote, waiting
// for a background command, and starting one.

#include <filesystem>
#include <string>

#include "tests/support/run_process.hpp"

namespace protean::test::cli {

inline const std::string kWorlds = std::string(PROTEAN_SOURCE_DIR) + "/worlds";

inline std::string read_file(const std::filesystem::path& path) { return read_text_file(path.string()); }

/// Waits (up to 20 s) until `predicate` holds; false if it never did.
template <class Predicate>
bool wait_for(Predicate&& predicate) {
  for (int i = 0; i < 400; ++i) {
    if (predicate()) return true;
    run_process("sleep 0.05");
  }
  return predicate();
}

/// Starts protean in the background (its output into `log`).
inline void start_protean(const std::string& arguments, const std::string& log) {
  run_process("('" + std::string(PROTEAN_EXE) + "' " + arguments + " > '" + log + "' 2>&1 &)");
}

}  // namespace protean::test::cli
