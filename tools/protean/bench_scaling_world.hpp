#pragma once
// protean bench --what scaling-world: how a run's cost grows with the world (boxes off
// the robot's way, a large triangle-mesh obstacle, the number of rays).

#include <filesystem>
#include <string>

#include "tools/protean/bench_options.hpp"

namespace protean::tools {

/// Prints the world-scaling tables for `world` (its contour is the patrol route).
void bench_scaling_world(const BenchOptions& options, const std::string& world, const std::filesystem::path& out_dir);

}  // namespace protean::tools
