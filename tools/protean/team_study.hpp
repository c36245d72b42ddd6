#pragma once
// The team study's figures (`protean team`; docs/metrics.md, "The team study"): every
// team size and team strategy with and without FTOs, R seeds each; per point the means
// over its runs of what team.json reports (sim/run/team_metrics.hpp), the lap-time cost
// against the cyclic team of the same size without FTOs, and for each size and intruder
// the best point within a lap-time budget per adversary.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace protean::tools {

/// One finished run of the study: its point and its team.json.
struct TeamStudyRun {
  int size = 1;
  std::string strategy;
  bool fto = false;
  nlohmann::ordered_json team;
};

struct TeamPoint {
  int size = 1;
  std::string strategy;
  bool fto = false;
  int runs = 0;
  int completed = 0;                   ///< status completed
  std::int64_t collisions = 0;         ///< over its runs
  std::optional<double> lap_mean_s;    ///< mean of the runs' mean laps
  std::optional<double> lap_length_m;  ///< mean of the runs' lap lengths (a partition lap: a stretch there and back)
  /// The lap time per metre of lap against the cyclic FTO-free team's of the size (for a
  /// lap of the loop's length, as cyclic's: lap_mean_s against its lap time).
  std::optional<double> cost_pct;
  std::optional<double> idleness_worst_s;
  std::optional<double> idleness_mean_s;
  std::vector<double> intruder_s;                 ///< the intruders' times, as the runs report them
  std::vector<std::optional<double>> ppd_random;  ///< mean over the runs, per intruder
  std::vector<std::optional<double>> ppd_full;    ///< full knowledge, mean over the runs, per intruder
  std::optional<double> agmon_weakest_measured;   ///< agmon: mean of the runs' measured weakest PPD
  std::optional<double> agmon_min_model;          ///< agmon: the model's min PPD at p (the runs' mean)
  std::optional<double> agmon_p;                  ///< agmon: the p its runs went on with (the runs' mean)
  std::string label() const;                      ///< "agmon + FTOs", "cyclic"
};

/// The adversaries team.md ranks the points for (a success to the adversary: lower is
/// better for the patrol).
enum class TeamAdversary { random_intruder, full_knowledge_intruder };

/// Groups runs into points (size, then strategy in the order first seen, FTO-free first),
/// with their means and costs.
std::vector<TeamPoint> team_points(const std::vector<TeamStudyRun>& runs);

/// The detection of intruder `k` the point gives the adversary's way (higher is better
/// for the patrol); none when unmeasured.
std::optional<double> detection(const TeamPoint& point, TeamAdversary adversary, std::size_t k);

/// The point of `size` with the highest detection for the adversary at intruder `k`
/// within `budget_pct` of lap-time cost (of equals, the cheapest).
std::optional<TeamPoint> best_within(const std::vector<TeamPoint>& points, int size, TeamAdversary adversary,
                                     std::size_t k, double budget_pct);

std::string team_csv(const std::vector<TeamPoint>& points);
/// `heading`: what was run.
std::string team_markdown(const std::vector<TeamPoint>& points, const std::string& heading);

}  // namespace protean::tools
