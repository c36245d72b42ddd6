#pragma once
// A team of identical robots on one patrol: how many, and how they share the perimeter
// (docs/controllers.md, "Teams"). One robot, the default, is the single-robot run.

#include <cstdint>
#include <string>

namespace protean::controllers {

struct TeamConfig {
  /// Robots in the team, spaced evenly along the mission's loop from robot.start.
  std::int64_t size = 1;
  /// cyclic: every robot patrols the whole loop in one direction, with no coordination
  /// beyond the start (Chevaleyre 2004). The other team strategies are not built yet.
  std::string strategy = "cyclic";
};

}  // namespace protean::controllers
