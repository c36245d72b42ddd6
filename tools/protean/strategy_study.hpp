#pragma once
// The strategies study's figures: every strategy at every intensity, each adversary's
// success beside the lap-time overhead against the unperturbed patrol (strategy none),
// and each adversary's Pareto front (docs/metrics.md, "The strategies study").

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace protean::tools {

/// One finished run of the study: its strategy and its summary.json.
struct StudyRun {
  std::string strategy;
  double intensity = 1.0;
  nlohmann::ordered_json summary;
};

/// The adversaries the study scores, each a success to the adversary (lower is better
/// for the patrol).
enum class Adversary { ambusher, imm_sniper, method_aware, idleness };
inline constexpr std::array<Adversary, 4> kAdversaries{Adversary::ambusher, Adversary::imm_sniper,
                                                       Adversary::method_aware, Adversary::idleness};
std::string adversary_name(Adversary adversary);   ///< "ambusher", ... (csv columns)
std::string adversary_label(Adversary adversary);  ///< for tables and charts

/// One run's success for an adversary: the learning ambusher's out-of-sample hit
/// probability at its weakest section; the IMM sniper's firing share; the method-aware
/// adversary's skill 1 - error / blind predicting the next FTO from 5 dodges (clipped
/// at 0; none without FTOs); the worst idleness over any waypoint (s).
std::optional<double> run_success(const nlohmann::ordered_json& summary, Adversary adversary);

struct StudyPoint {
  std::string strategy;
  double intensity = 1.0;
  int runs = 0;
  int completed = 0;                    ///< status completed with every lap done
  std::optional<double> mean_lap_s;     ///< over the completed runs
  std::optional<double> overhead_pct;   ///< mean lap time against strategy none's
  std::map<Adversary, double> success;  ///< mean over the runs that have it
  std::map<Adversary, bool> on_front;
  std::string label() const;  ///< "fto 0.6", "none"
};

/// Groups runs into points (each strategy's together, in order of intensity), scores them and marks each adversary's
/// front: the points no other point beats on both overhead and success (ties kept).
/// Idleness is reported as a ratio to strategy none's mean worst idleness. Throws
/// std::invalid_argument when no run of strategy none finished (the reference).
std::vector<StudyPoint> study_points(const std::vector<StudyRun>& runs, std::int64_t laps_wanted);

/// The point with the least success for `adversary` at no more than `max_overhead_pct`
/// (of equal ones, the cheapest).
std::optional<StudyPoint> best_within(const std::vector<StudyPoint>& points, Adversary adversary,
                                      double max_overhead_pct);

std::string strategies_csv(const std::vector<StudyPoint>& points);
/// `heading`: what was run (world, engine, laps, repeats, machine, commit, wall time).
std::string strategies_markdown(const std::vector<StudyPoint>& points, const std::string& heading);

}  // namespace protean::tools
