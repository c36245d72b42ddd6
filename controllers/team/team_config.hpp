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
  /// beyond the start (Chevaleyre 2004); spacing: cyclic with headway control
  /// (controllers/team/headway.hpp). The other team strategies are not built yet.
  std::string strategy = "cyclic";
  double spacing_gain = 0.5;        ///< spacing: slowing per gap imbalance of one spacing
  double spacing_min_factor = 0.2;  ///< spacing: the slowest a robot is asked to go, of its cruise
};

}  // namespace protean::controllers
