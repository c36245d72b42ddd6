#pragma once
// Every metric of one run, from what the run recorded: the paper's two numbers (MTBFTO,
// RMSD at the cross-section), the mission's cost, and the adversary's view.

#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/fto/fto_filter.hpp"
#include "controllers/mission/patrol_mission.hpp"
#include "sim/metrics/adversary_observer.hpp"
#include "sim/metrics/ambusher.hpp"
#include "sim/metrics/filter_snipers.hpp"
#include "sim/metrics/fto_response.hpp"
#include "sim/metrics/method_aware.hpp"
#include "sim/metrics/observation.hpp"
#include "sim/metrics/slip_statistics.hpp"
#include "sim/metrics/visit_schedule.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim::metrics {

/// What a run records for its metrics.
struct RunRecord {
  /// The adversary watching the chassis at the sensing rate (constant memory).
  std::optional<AdversaryObserver> adversary;
  /// The tracking-filter snipers, on the same samples; the run starts their second part
  /// when half its laps are done (half its duration for a run without a lap target).
  std::optional<FilterSnipers> filter_snipers;
  /// The ambusher who learns where the laps pass (at the control rate).
  std::optional<Ambusher> ambusher;
  /// Dodges seen in the trajectory at the sensing rate, for the method-aware adversary.
  std::optional<DodgeDetector> dodges;
  /// Every waypoint reached, for idleness and the order's entropy.
  VisitSchedule visits;
  /// Distance driven so far (at the sensing rate), marked whenever a waypoint is reached:
  /// (time, distance) pairs, from which each lap's path length follows.
  std::vector<std::pair<double, double>> path_marks{{0.0, 0.0}};
  std::vector<controllers::LapRecord> laps;
  std::vector<std::optional<double>> crossings;  ///< per lap, at the cross-section
  std::vector<controllers::FtoRecord> ftos;
  std::vector<double> reach_errors_m;      ///< distance to each waypoint when reached
  std::optional<double> min_clearance_m;   ///< least real range seen by the sensor
  SlipStatistics slip;                     ///< |slip ratio| of wheels on the ground, every step
  std::vector<double> tracking_errors_m;   ///< commanded vs real path, per window
  std::vector<FtoResponse> fto_responses;  ///< how the robot answered each FTO
  double longest_no_progress_s = 0.0;      ///< longest time the mission did not come nearer its waypoint (s)
  controllers::FtoHolds fto_holds;         ///< FTOs held back, by why
};

/// Feeds the record's observers (those it holds) the run's samples, in order: each
/// observer takes the whole span before the next does.
void observe(RunRecord& record, std::span<const Observation> observations);

/// The FTO-free run of the same scenario, for the mission's overheads.
struct Baseline {
  double mean_lap_s = 0.0;
  double mean_lap_path_m = 0.0;
};

struct LeadErrors {
  double lead_s = 0.0;
  std::optional<double> cv_median_m, cv_p90_m, ctr_median_m, ctr_p90_m;
};

/// A tracking-filter sniper's figures.
struct FilterSniperMetrics {
  FilterModel model = FilterModel::kalman_cv;
  std::optional<double> firing_fraction;               ///< with the default noises, the whole run
  std::vector<std::optional<double>> median_m, p90_m;  ///< prediction errors per lead
  std::optional<double> tuned_multiplier;       ///< self-tuned: the process-noise multiplier chosen on the first part
  std::optional<double> tuned_firing_fraction;  ///< ...and its firing over the second part
};

struct RunMetrics {
  std::optional<double> mtbfto_eq6_s;  ///< from the source's ranges: empty without FTOs or for scripted ones
  std::optional<double> mtbfto_expected_s;
  std::optional<double> mtbfto_measured_s;
  std::optional<double> mtbfto_avoided_s;  ///< between FTOs that were in the robot's way
  std::int64_t ftos = 0;
  std::int64_t ftos_avoided = 0;
  std::optional<double> rmsd_m;
  std::int64_t crossings = 0;
  std::optional<double> mean_lap_s;
  std::optional<double> mean_lap_path_m;
  std::optional<double> lap_time_overhead_pct;
  std::optional<double> path_length_overhead_pct;
  std::optional<double> worst_lap_s;             ///< the longest single lap (s)
  std::optional<double> worst_lap_overhead_pct;  ///< it against the FTO-free run's mean lap (%)
  double longest_no_progress_s = 0.0;            ///< longest time without coming nearer the waypoint (s)
  controllers::FtoHolds fto_holds;               ///< FTOs held back, by why
  std::optional<double> max_reach_error_m;
  std::optional<double> min_clearance_m;
  std::vector<LeadErrors> lead_errors;
  std::optional<double> firing_fraction_cv;
  std::optional<double> firing_fraction_ctr;
  std::vector<FilterSniperMetrics> filter_snipers;
  AmbushReport ambush;
  std::optional<MethodAwareReport> method_aware;  ///< for a run whose FTOs come from a source
  std::vector<VisitSchedule::Idleness> idleness;  ///< per waypoint
  std::optional<double> idleness_mean_s;          ///< mean over the waypoints of their mean idleness
  std::optional<double> idleness_worst_s;         ///< the longest time any waypoint waited
  std::optional<double> visit_order_entropy_bits;
  std::int64_t straight_segments = 0;            ///< straight runs of 0.5 s or more
  std::optional<double> straight_time_fraction;  ///< share of the run in straight runs >= aim_s
  std::optional<double> straight_median_s, straight_p90_s, straight_mean_s;
  std::optional<double> slip_mean, slip_p95, slip_above_threshold_fraction;
  std::optional<double> tracking_error_mean_m, tracking_error_p95_m;
  /// Medians over the FTOs: mean forward speed while active as a share of the cruise
  /// speed, |sideways| dodge when it vanished, largest heading change.
  std::optional<double> fto_speed_ratio_median, fto_dodge_median_m, fto_heading_change_median_deg;
};

/// The observer settings the scenario's metrics ask for (sensing-rate samples).
AdversaryObserver::Settings adversary_settings(const Scenario& scenario);

RunMetrics compute_run_metrics(const Scenario& scenario, const RunRecord& record,
                               const std::optional<Baseline>& baseline);

/// Mean lap time and path length of a run (empty without a complete lap).
std::optional<Baseline> baseline_of(const RunRecord& record);

nlohmann::ordered_json to_json(const RunMetrics& metrics);

}  // namespace protean::sim::metrics
