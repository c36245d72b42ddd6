#include "tools/protean/bench_team.hpp"

#include <cstdio>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/protean/child_process.hpp"

namespace protean::tools {

namespace fs = std::filesystem;

namespace {

constexpr int kTeamSize = 6;
constexpr int kLaps = 10;
constexpr const char* kBenchedTeamStrategies[] = {"cyclic", "spacing"};

/// The simulated seconds of every robot of a run folder (one robot: summary.json; a
/// team: team.json's robots); 0 when the run wrote neither.
double robot_seconds(const fs::path& dir) {
  std::ifstream team(dir / "team.json");
  if (team) {
    const auto json = nlohmann::json::parse(team, nullptr, false);
    double sum_s = 0.0;
    if (!json.is_discarded() && json.contains("robots")) {
      for (const auto& robot : json["robots"]) sum_s += robot.value("sim_time_s", 0.0);
    }
    return sum_s;
  }
  std::ifstream one(dir / "summary.json");
  if (!one) return 0.0;
  const auto json = nlohmann::json::parse(one, nullptr, false);
  return json.is_discarded() ? 0.0 : json.value("sim_time_s", 0.0);
}

}  // namespace

void bench_team(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  const std::string name = fs::path(world).filename().string();
  for (const char* engine : {"bullet", "kinematic"}) {
    std::vector<std::string> common{"run",         world,
                                    "--laps",      std::to_string(kLaps),
                                    "--set",       "physics.engine=" + std::string(engine),
                                    "--set",       "metrics.compare_with_fto_free=false",
                                    "--no-render", "--quiet",
                                    "--overwrite"};
    for (const auto& o : options.overrides) common.insert(common.end(), {"--set", o});
    for (const char* strategy : kBenchedTeamStrategies) {
      std::vector<double> wall_ratio, seconds_ratio;
      int failed = 0;
      for (int r = 0; r < options.repeat; ++r) {
        const fs::path one_dir = out_dir / "team-bench-one", team_dir = out_dir / "team-bench-team";
        auto one = common;
        one.insert(one.end(), {"--out", one_dir.string()});
        auto team = common;
        team.insert(team.end(), {"--set", "team.size=" + std::to_string(kTeamSize), "--set",
                                 "team.strategy=" + std::string(strategy), "--out", team_dir.string()});
        const ChildRun a = run_child(one, out_dir / "team-bench-one.log");
        const ChildRun b = run_child(team, out_dir / "team-bench-team.log");
        const double one_s = robot_seconds(one_dir), team_s = robot_seconds(team_dir);
        if (a.status != 0 || b.status != 0 || one_s <= 0.0 || a.wall_s <= 0.0) {
          ++failed;
          continue;
        }
        wall_ratio.push_back(b.wall_s / a.wall_s);
        seconds_ratio.push_back(team_s / one_s);
      }
      if (wall_ratio.empty()) {
        std::printf("%s team of %d, %s, %s: every run failed (see %s)\n", name.c_str(), kTeamSize, strategy, engine,
                    (out_dir / "team-bench-team.log").string().c_str());
        continue;
      }
      const double wall = median(wall_ratio), seconds = median(seconds_ratio);
      std::printf(
          "%s team of %d, %-7s %-9s %6.2fx one robot's wall time (%d laps, whole processes, median of %zu "
          "pairs%s);\n"
          "  its robots simulated %.2fx one robot's seconds: %.3fx a robot-second\n",
          name.c_str(), kTeamSize, strategy, engine, wall, kLaps, wall_ratio.size(),
          failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "", seconds, wall / seconds);
    }
  }
}

}  // namespace protean::tools
