#include "sim/metrics/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/core/angles.hpp"
#include "sim/metrics/fto_intervals.hpp"
#include "sim/metrics/statistics.hpp"

namespace protean::sim::metrics {

namespace {

/// Distance driven up to time t, from the last mark at or before it.
double driven_by_m(const RunRecord& record, double t_s) {
  double driven = 0.0;
  for (const auto& [mark_s, mark_m] : record.path_marks) {
    if (mark_s <= t_s) driven = mark_m;
  }
  return driven;
}

/// Path length between times a and b (both waypoint-reaching times, so both marked).
double path_length_m(const RunRecord& record, double a_s, double b_s) {
  return driven_by_m(record, b_s) - driven_by_m(record, a_s);
}

nlohmann::ordered_json value(const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nullptr; }

}  // namespace

void observe(RunRecord& record, std::span<const Observation> observations) {
  if (record.adversary) {
    for (const Observation& o : observations) {
      if (o.flags & Observation::kSensed) record.adversary->observe(o.position_m);
    }
  }
  if (record.filter_snipers) {
    for (const Observation& o : observations) {
      if (o.flags & Observation::kSensed) record.filter_snipers->observe(o.position_m);
      if (o.flags & Observation::kSecondPartAfter) record.filter_snipers->start_second_part();
    }
  }
  if (record.dodges) {
    for (const Observation& o : observations) {
      if (o.flags & Observation::kSensed) record.dodges->observe(o.t_s, o.position_m, o.goal_index);
    }
  }
  if (record.ambusher) {
    for (const Observation& o : observations) {
      if (o.flags & Observation::kControl) record.ambusher->observe(o.position_m, o.t_s, o.goal_index, o.lap);
    }
  }
}

AdversaryObserver::Settings adversary_settings(const Scenario& scenario) {
  AdversaryObserver::Settings s;
  s.dt_s = 1.0 / static_cast<double>(scenario.sensor.rate_hz);
  s.lead_steps.clear();
  for (const double lead_s : scenario.metrics.lead_times_s) {
    s.lead_steps.push_back(std::max(1, static_cast<int>(std::lround(lead_s / s.dt_s))));
  }
  s.aim_steps = std::max(1, static_cast<int>(std::lround(scenario.metrics.aim_s / s.dt_s)));
  s.aim_s = scenario.metrics.aim_s;
  s.hit_radius_m = scenario.metrics.hit_radius_m;
  s.heading_threshold_rad = controllers::deg_to_rad(scenario.metrics.heading_change_threshold_deg);
  // Moving means at least 40 % of the cruise speed: an in-place turn moves the chassis
  // centre on a small circle round the axle, and that is no straight run to aim at.
  s.min_speed_mps = 0.4 * scenario.controller.cruise_speed_mps;
  return s;
}

std::optional<Baseline> baseline_of(const RunRecord& record) {
  if (record.laps.empty()) return std::nullopt;
  Baseline baseline;
  for (const auto& lap : record.laps) {
    baseline.mean_lap_s += lap.end_s - lap.start_s;
    baseline.mean_lap_path_m += path_length_m(record, lap.start_s, lap.end_s);
  }
  baseline.mean_lap_s /= static_cast<double>(record.laps.size());
  baseline.mean_lap_path_m /= static_cast<double>(record.laps.size());
  return baseline;
}

RunMetrics compute_run_metrics(const Scenario& scenario, const RunRecord& record,
                               const std::optional<Baseline>& baseline) {
  RunMetrics m;
  const auto& fto = scenario.fto;
  // The ranges mean something only to a source that draws from them.
  if (fto.enabled && fto.source != controllers::FtoSourceKind::scripted) {
    m.mtbfto_eq6_s = mtbfto_eq6_s(fto.t_s_range_s, fto.t_a_range_s);
    m.mtbfto_expected_s = mtbfto_expected_s(fto.t_s_range_s, fto.t_a_range_s);
  }
  std::vector<double> appeared;
  std::vector<double> avoided;
  for (const auto& f : record.ftos) {
    appeared.push_back(f.tau_s);
    if (f.avoided) avoided.push_back(f.tau_s);
  }
  m.ftos = static_cast<std::int64_t>(appeared.size());
  m.ftos_avoided = static_cast<std::int64_t>(avoided.size());
  m.mtbfto_measured_s = mean_interval_s(appeared);
  m.mtbfto_avoided_s = mean_interval_s(avoided);

  std::vector<double> crossings;
  for (const auto& c : record.crossings) {
    if (c) crossings.push_back(*c);
  }
  const int other = scenario.metrics.cross_section_axis == CrossSectionAxis::x ? 1 : 0;
  m.rmsd_m = rms_deviation(crossings, scenario.metrics.cross_section_point_m[other]);
  m.crossings = static_cast<std::int64_t>(crossings.size());

  if (const auto own = baseline_of(record)) {
    m.mean_lap_s = own->mean_lap_s;
    m.mean_lap_path_m = own->mean_lap_path_m;
    for (const auto& lap : record.laps) m.worst_lap_s = std::max(m.worst_lap_s.value_or(0.0), lap.end_s - lap.start_s);
    if (baseline && baseline->mean_lap_s > 0.0) {
      m.lap_time_overhead_pct = 100.0 * (own->mean_lap_s / baseline->mean_lap_s - 1.0);
      m.path_length_overhead_pct = 100.0 * (own->mean_lap_path_m / baseline->mean_lap_path_m - 1.0);
      m.worst_lap_overhead_pct = 100.0 * (*m.worst_lap_s / baseline->mean_lap_s - 1.0);
    }
  }
  m.longest_no_progress_s = record.longest_no_progress_s;
  m.fto_holds = record.fto_holds;
  if (!record.reach_errors_m.empty()) {
    m.max_reach_error_m = *std::max_element(record.reach_errors_m.begin(), record.reach_errors_m.end());
  }
  m.min_clearance_m = record.min_clearance_m;

  if (record.adversary) {
    const AdversaryObserver& a = *record.adversary;
    for (std::size_t l = 0; l < scenario.metrics.lead_times_s.size(); ++l) {
      m.lead_errors.push_back({scenario.metrics.lead_times_s[l], a.error_quantile(l, Predictor::constant_velocity, 0.5),
                               a.error_quantile(l, Predictor::constant_velocity, 0.9),
                               a.error_quantile(l, Predictor::constant_turn_rate, 0.5),
                               a.error_quantile(l, Predictor::constant_turn_rate, 0.9)});
    }
    m.firing_fraction_cv = a.firing_fraction(Predictor::constant_velocity);
    m.firing_fraction_ctr = a.firing_fraction(Predictor::constant_turn_rate);
    const double run_s = static_cast<double>(a.samples()) * a.settings().dt_s;
    if (run_s > 0.0) m.straight_time_fraction = a.aimable_time_s() / run_s;
    m.straight_segments = a.straight_segments();
    m.straight_median_s = a.straight_quantile_s(0.5);
    m.straight_p90_s = a.straight_quantile_s(0.9);
    m.straight_mean_s = a.straight_mean_s();
  }
  if (record.filter_snipers) {
    for (const auto model : kFilterModels) {
      const FilterSniper& s = record.filter_snipers->sniper(model);
      FilterSniperMetrics f;
      f.model = model;
      f.firing_fraction = s.firing_fraction();
      for (std::size_t l = 0; l < scenario.metrics.lead_times_s.size(); ++l) {
        f.median_m.push_back(s.error_quantile(l, 0.5));
        f.p90_m.push_back(s.error_quantile(l, 0.9));
      }
      if (const auto tuned = record.filter_snipers->tuned(model)) {
        f.tuned_multiplier = tuned->multiplier;
        f.tuned_firing_fraction = tuned->second_part_firing;
      }
      m.filter_snipers.push_back(std::move(f));
    }
  }
  if (record.dodges && scenario.fto.enabled && scenario.fto.source != controllers::FtoSourceKind::scripted) {
    MethodAwareSettings aware;
    aware.t_s_range_s = scenario.fto.t_s_range_s;
    aware.t_a_range_s = scenario.fto.t_a_range_s;
    aware.onset_lag_s = scenario.metrics.aware_onset_lag_s;
    aware.end_lag_s = scenario.metrics.aware_end_lag_s;
    aware.waypoints_m = scenario.mission.waypoints_m;
    aware.cruise_speed_mps = scenario.controller.cruise_speed_mps;
    aware.appear_distance_m = scenario.fto.appear_distance_m.value_or(scenario.sensor.max_range_m);
    m.method_aware = method_aware_report(aware, record.dodges->dodges(), record.ftos);
  }
  if (record.ambusher) {
    std::vector<double> lap_start_s;
    for (const auto& lap : record.laps) lap_start_s.push_back(lap.start_s);
    m.ambush = ambush_report(*record.ambusher, lap_start_s);
  }
  m.idleness = record.visits.idleness();
  if (!m.idleness.empty()) {
    double sum = 0.0;
    for (const auto& w : m.idleness) {
      sum += w.mean_s;
      m.idleness_worst_s = std::max(m.idleness_worst_s.value_or(0.0), w.worst_s);
    }
    m.idleness_mean_s = sum / static_cast<double>(m.idleness.size());
  }
  m.visit_order_entropy_bits = record.visits.order_entropy_bits();
  m.slip_mean = record.slip.mean();
  m.slip_p95 = record.slip.quantile(0.95);
  m.slip_above_threshold_fraction = record.slip.fraction_above();
  std::vector<double> speeds, dodges, turns;
  for (const auto& r : record.fto_responses) {
    speeds.push_back(r.mean_forward_mps / scenario.controller.cruise_speed_mps);
    dodges.push_back(std::abs(r.sideways_m));
    turns.push_back(controllers::rad_to_deg(r.max_heading_change_rad));
  }
  m.fto_speed_ratio_median = quantile(speeds, 0.5);
  m.fto_dodge_median_m = quantile(dodges, 0.5);
  m.fto_heading_change_median_deg = quantile(turns, 0.5);
  m.tracking_error_mean_m = mean(record.tracking_errors_m);
  m.tracking_error_p95_m = quantile(record.tracking_errors_m, 0.95);
  return m;
}

nlohmann::ordered_json to_json(const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["mtbfto_eq6_s"] = value(m.mtbfto_eq6_s);
  j["mtbfto_expected_s"] = value(m.mtbfto_expected_s);
  j["mtbfto_measured_s"] = value(m.mtbfto_measured_s);
  j["mtbfto_avoided_s"] = value(m.mtbfto_avoided_s);
  j["ftos"] = m.ftos;
  j["ftos_avoided"] = m.ftos_avoided;
  j["rmsd_m"] = value(m.rmsd_m);
  j["crossings"] = m.crossings;
  j["mean_lap_s"] = value(m.mean_lap_s);
  j["mean_lap_path_m"] = value(m.mean_lap_path_m);
  j["lap_time_overhead_pct"] = value(m.lap_time_overhead_pct);
  j["path_length_overhead_pct"] = value(m.path_length_overhead_pct);
  j["worst_lap_s"] = value(m.worst_lap_s);
  j["worst_lap_overhead_pct"] = value(m.worst_lap_overhead_pct);
  j["longest_no_progress_s"] = m.longest_no_progress_s;
  j["ftos_held_no_room"] = m.fto_holds.no_room;
  j["ftos_held_avoiding"] = m.fto_holds.avoiding;
  j["ftos_held_no_progress"] = m.fto_holds.no_progress;
  j["max_reach_error_m"] = value(m.max_reach_error_m);
  j["min_clearance_m"] = value(m.min_clearance_m);
  nlohmann::ordered_json leads = nlohmann::ordered_json::array();
  for (const auto& l : m.lead_errors) {
    leads.push_back({{"lead_s", l.lead_s},
                     {"cv_median_m", value(l.cv_median_m)},
                     {"cv_p90_m", value(l.cv_p90_m)},
                     {"ctr_median_m", value(l.ctr_median_m)},
                     {"ctr_p90_m", value(l.ctr_p90_m)}});
  }
  j["prediction_errors"] = leads;
  j["firing_fraction_cv"] = value(m.firing_fraction_cv);
  j["firing_fraction_ctr"] = value(m.firing_fraction_ctr);
  for (const auto& f : m.filter_snipers) {
    const std::string name(to_string(f.model));
    j["firing_fraction_" + name] = value(f.firing_fraction);
    j["firing_fraction_" + name + "_tuned"] = value(f.tuned_firing_fraction);
    j["process_noise_multiplier_" + name + "_tuned"] = value(f.tuned_multiplier);
  }
  if (!m.filter_snipers.empty()) {
    nlohmann::ordered_json filter_leads = nlohmann::ordered_json::array();
    for (std::size_t l = 0; l < m.lead_errors.size(); ++l) {
      nlohmann::ordered_json lead{{"lead_s", m.lead_errors[l].lead_s}};
      for (const auto& f : m.filter_snipers) {
        const std::string name(to_string(f.model));
        lead[name + "_median_m"] = value(f.median_m[l]);
        lead[name + "_p90_m"] = value(f.p90_m[l]);
      }
      filter_leads.push_back(lead);
    }
    j["filter_prediction_errors"] = filter_leads;
  }
  j["ambush_sections"] = m.ambush.sections;
  for (const auto& [name, score] :
       {std::pair{"in_sample", &m.ambush.in_sample}, std::pair{"out_of_sample", &m.ambush.out_of_sample}}) {
    const std::string suffix = name;
    j["ambush_hit_weakest_" + suffix] =
        *score ? nlohmann::ordered_json((*score)->weakest_hit) : nlohmann::ordered_json();
    j["ambush_hit_median_" + suffix] = *score ? nlohmann::ordered_json((*score)->median_hit) : nlohmann::ordered_json();
    if (*score) {
      const auto& w = (*score)->weakest;
      j["ambush_weakest_section_" + suffix] = {
          {"side", w.side}, {"along_m", w.along_m}, {"x_m", w.point_m.x()}, {"y_m", w.point_m.y()}};
    }
  }
  j["ambush_arrival_sd_median_s"] = value(m.ambush.arrival_sd_median_s);
  j["ambush_interval_sd_median_s"] = value(m.ambush.interval_sd_median_s);
  j["ambush_weakest_arrival_sd_s"] = value(m.ambush.weakest_arrival_sd_s);
  j["ambush_weakest_interval_sd_s"] = value(m.ambush.weakest_interval_sd_s);
  if (m.method_aware) {
    const MethodAwareReport& a = *m.method_aware;
    j["aware_ftos"] = a.ftos;
    j["aware_dodges"] = a.dodges;
    j["aware_recall"] = value(a.recall);
    j["aware_precision"] = value(a.precision);
    j["aware_appear_error_median_s"] = value(a.appear_error_median_s);
    j["aware_vanish_error_median_s"] = value(a.vanish_error_median_s);
    j["aware_onset_lag_median_s"] = value(a.onset_lag_median_s);
    j["aware_end_lag_median_s"] = value(a.end_lag_median_s);
    for (std::size_t k = 0; k < a.inferred_median_s.size(); ++k) {
      const std::string suffix = "_k" + std::to_string(k + 1);
      j["aware_next_error_median_s" + suffix] = value(a.inferred_median_s[k]);
      j["aware_next_error_p90_s" + suffix] = value(a.inferred_p90_s[k]);
      j["recorded_next_error_median_s" + suffix] = value(a.recorded_median_s[k]);
      j["recorded_next_error_p90_s" + suffix] = value(a.recorded_p90_s[k]);
      j["aware_next_side_right" + suffix] = value(a.inferred_side_right[k]);
      j["recorded_next_side_right" + suffix] = value(a.recorded_side_right[k]);
      j["aware_next_place_error_median_m" + suffix] = value(a.inferred_place_median_m[k]);
    }
    j["blind_next_error_median_s"] = value(a.blind_median_s);
    j["blind_next_error_p90_s"] = value(a.blind_p90_s);
  }
  j["idleness_mean_s"] = value(m.idleness_mean_s);
  j["idleness_worst_s"] = value(m.idleness_worst_s);
  nlohmann::ordered_json idleness = nlohmann::ordered_json::array();
  for (const auto& w : m.idleness) {
    idleness.push_back(
        {{"waypoint", w.waypoint}, {"intervals", w.intervals}, {"mean_s", w.mean_s}, {"worst_s", w.worst_s}});
  }
  j["idleness"] = idleness;
  j["visit_order_entropy_bits"] = value(m.visit_order_entropy_bits);
  j["straight_segments"] = m.straight_segments;
  j["straight_time_fraction"] = value(m.straight_time_fraction);
  j["straight_median_s"] = value(m.straight_median_s);
  j["straight_p90_s"] = value(m.straight_p90_s);
  j["straight_mean_s"] = value(m.straight_mean_s);
  j["slip_mean"] = value(m.slip_mean);
  j["slip_p95"] = value(m.slip_p95);
  j["slip_above_threshold_fraction"] = value(m.slip_above_threshold_fraction);
  j["tracking_error_mean_m"] = value(m.tracking_error_mean_m);
  j["tracking_error_p95_m"] = value(m.tracking_error_p95_m);
  j["fto_speed_ratio_median"] = value(m.fto_speed_ratio_median);
  j["fto_dodge_median_m"] = value(m.fto_dodge_median_m);
  j["fto_heading_change_median_deg"] = value(m.fto_heading_change_median_deg);
  return j;
}

}  // namespace protean::sim::metrics
