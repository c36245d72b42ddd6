#pragma once
// What the CLI tests share: the shipped worlds, reading a file a command wrote, waiting
// for a background command, starting one, and counting an image's pixels of a colour.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.hpp"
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

/// The pixels of `image` in columns [x0, x1) whose colour is within `tolerance` of
/// `colour` (the sum of the red, green and blue differences).
inline int pixels_near(const render::Image& image, const render::Rgba& colour, int tolerance, int x0 = 0, int x1 = -1) {
  const int end = x1 < 0 ? image.width : std::min(x1, image.width);
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = x0; x < end; ++x) {
      const auto c = image.at(x, y);
      n += std::abs(c.r - colour.r) + std::abs(c.g - colour.g) + std::abs(c.b - colour.b) < tolerance;
    }
  }
  return n;
}

}  // namespace protean::test::cli
