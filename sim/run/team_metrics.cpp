#include "sim/run/team_metrics.hpp"

#include <algorithm>
#include <limits>

#include "controllers/geometry/closed_loop.hpp"
#include "sim/metrics/agmon_watch.hpp"
#include "sim/text/number_format.hpp"

namespace protean::sim {

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

/// Everything but the lap length.
nlohmann::ordered_json patrol_metrics(const Scenario& scenario, std::span<const metrics::RobotTrack> tracks,
                                      std::span<const std::vector<controllers::LapRecord>> laps,
                                      const std::optional<AgmonPlan>& agmon,
                                      std::span<const controllers::team::AgmonDecision> decisions) {
  nlohmann::ordered_json out;
  std::int64_t lap_count = 0;
  double lap_sum_s = 0.0;
  for (const auto& robot : laps) {
    for (const auto& lap : robot) {
      lap_sum_s += lap.end_s - lap.start_s;
      ++lap_count;
    }
  }
  out["laps"] = lap_count;
  out["lap_mean_s"] = lap_count > 0 ? nlohmann::ordered_json(lap_sum_s / static_cast<double>(lap_count)) : nullptr;
  // The span every robot was on duty.
  double a_s = -std::numeric_limits<double>::infinity(), b_s = std::numeric_limits<double>::infinity();
  for (const auto& track : tracks) {
    if (track.size() < 2) return out;
    a_s = std::max(a_s, track.front().t_s);
    b_s = std::min(b_s, track.back().t_s);
  }
  out["span_s"] = {a_s, b_s};
  const auto& loop = scenario.mission.waypoints_m;
  if (!scenario.mission.loop || loop.size() < 2 || tracks.empty()) return out;
  nlohmann::ordered_json intruders = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < scenario.team.intruder_s.size(); ++i) {
    const double t = scenario.team.intruder_s[i];
    const auto watch = metrics::perimeter_watch(loop, kTeamSectionM, tracks, scenario.sensor.max_range_m, t, a_s, b_s);
    if (i == 0) {
      out["idleness_mean_s"] = optional_number(watch.idleness_mean_s);
      out["idleness_worst_s"] = optional_number(watch.idleness_worst_s);
      out["sections"] = watch.sections.size();
      out["unwatched_sections"] = watch.unwatched_sections;
    }
    nlohmann::ordered_json row{{"intruder_s", t},
                               {"ppd_random", optional_number(watch.ppd_random)},
                               {"ppd_full_knowledge", optional_number(watch.ppd_full_knowledge)}};
    if (watch.weakest_full) {
      const auto& s = watch.sections[*watch.weakest_full].section;
      row["weakest_s_m"] = s.s_m;
    }
    intruders.push_back(row);
  }
  out["intruders"] = intruders;
  if (agmon && !decisions.empty()) {
    std::vector<double> t_s;
    std::vector<int> after;
    for (const auto& d : decisions) {
      t_s.push_back(d.t_s);
      after.push_back(d.direction);
    }
    const metrics::AgmonGrid grid{agmon->segment_m, agmon->clock.step_s, agmon->model.d_segments, agmon->model.t_steps};
    try {
      const auto measured = metrics::agmon_measured_ppd(loop, tracks, metrics::moments_of(t_s, after), grid, a_s, b_s);
      out["agmon"] = {{"ppd_measured", measured.ppd},
                      {"weakest_measured", measured.weakest_ppd},
                      {"weakest_segment", measured.weakest_segment},
                      {"samples", measured.samples},
                      {"ppd_model", controllers::team::penetration_detection(agmon->model, agmon->clock.p)},
                      {"min_model", agmon->model_min_ppd}};
    } catch (const std::invalid_argument&) {
      out["agmon"] = nullptr;  // no decision moment in the span (a run shorter than t steps)
    }
  }
  return out;
}

}  // namespace

nlohmann::ordered_json team_metrics(const Scenario& scenario, std::span<const Scenario> robots,
                                    std::span<const metrics::RobotTrack> tracks,
                                    std::span<const std::vector<controllers::LapRecord>> laps,
                                    const std::optional<AgmonPlan>& agmon,
                                    std::span<const controllers::team::AgmonDecision> decisions) {
  nlohmann::ordered_json out = patrol_metrics(scenario, tracks, laps, agmon, decisions);
  double lap_length_sum_m = 0.0;
  for (const auto& robot : robots) {
    if (robot.mission.waypoints_m.size() >= 2)
      lap_length_sum_m += controllers::geometry::ClosedLoop(robot.mission.waypoints_m).length_m();
  }
  out["lap_length_m"] = lap_length_sum_m / static_cast<double>(robots.size());
  return out;
}

}  // namespace protean::sim
