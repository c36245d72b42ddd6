#pragma once
// protean bench --what team: what a team of robots costs against one robot's run, on each
// engine (the team issue's target: a team of 6 at most 6.5 times one robot).

#include <filesystem>
#include <string>

#include "tools/protean/bench_options.hpp"

namespace protean::tools {

/// For `world`, a team of 6 (`cyclic`, then `spacing`) against one robot, both for 10
/// laps, on Bullet and on the kinematic engine: whole child processes run in turn, the
/// median of the pairs' wall-time ratios, and the ratio of the robots' simulated seconds
/// (a strategy that slows its robots simulates more of them).
void bench_team(const BenchOptions& options, const std::string& world, const std::filesystem::path& out_dir);

}  // namespace protean::tools
