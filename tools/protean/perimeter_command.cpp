// protean perimeter DIR: what a run's patrol leaves an intruder who must cross the
// contour (sim/metrics/perimeter_watch.hpp): penetration detection for a random-start
// and a full-knowledge intruder, the weakest section and the sections' idleness, from
// each run folder's scenario.yaml and trajectory.csv alone; a team's robots (a folder
// with team.json) as one patrol. Writes perimeter.md and
// perimeter.png (each run's detection along the contour) into DIR.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/team/agmon_model.hpp"
#include "render/xy_chart.hpp"
#include "sim/metrics/agmon_watch.hpp"
#include "sim/metrics/perimeter_watch.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/trajectory_columns.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/scenario_error.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/progress_bar.hpp"
#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;
using sim::metrics::PerimeterWatch;

struct PerimeterOptions {
  std::string dir;
  std::vector<double> intruder_s{30.0};
  double section_m = 0.5;
  std::optional<double> range_m;
  bool quiet = false;
};

/// What one row measures: a run folder, or a team's robots' folders (team.json).
struct Patrol {
  fs::path dir;
  std::vector<fs::path> robots;  ///< the run folders whose tracks it joins
};

bool is_run(const fs::path& p) { return fs::exists(p / "scenario.yaml") && fs::exists(p / "trajectory.csv"); }

/// A team folder's robots (robot0, robot1, ... as team.json lists them).
std::optional<Patrol> team_at(const fs::path& dir) {
  if (!fs::exists(dir / "team.json")) return std::nullopt;
  Patrol team{dir, {}};
  for (int k = 0; is_run(dir / ("robot" + std::to_string(k))); ++k)
    team.robots.push_back(dir / ("robot" + std::to_string(k)));
  return team;
}

/// The patrols at or under `dir` (not a run's own baseline/), in name order.
std::vector<Patrol> patrols_under(const fs::path& dir) {
  if (auto team = team_at(dir)) return {*team};
  if (is_run(dir)) return {{dir, {dir}}};
  std::vector<Patrol> patrols;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (!it->is_directory()) continue;
    if (auto team = team_at(it->path())) {
      patrols.push_back(*team);
      it.disable_recursion_pending();
    } else if (is_run(it->path())) {
      patrols.push_back({it->path(), {it->path()}});
      it.disable_recursion_pending();
    }
  }
  std::sort(patrols.begin(), patrols.end(), [](const Patrol& a, const Patrol& b) { return a.dir < b.dir; });
  return patrols;
}

std::string place_of(const PerimeterWatch& w, const std::optional<std::size_t>& k) {
  if (!k) return "";
  const auto& s = w.sections[*k].section;
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.2f m along, at (%.2f, %.2f)", s.s_m, s.place_m.x(), s.place_m.y());
  return buffer;
}

/// An agmon team's detection in the model's terms beside the model's own (team.json's
/// "agmon" block and decisions.csv).
struct AgmonComparison {
  sim::metrics::AgmonGrid grid;
  int tau_steps = 1;
  double p = 1.0;
  sim::metrics::AgmonMeasured measured;
  std::vector<double> model_ppd;
};

struct RunWatch {
  std::string label;
  std::vector<PerimeterWatch> by_intruder;  ///< one per --intruder-s
  double range_m = 0.0;
  std::optional<AgmonComparison> agmon;
};

/// The comparison for a team folder whose team.json has an "agmon" block, else none.
std::optional<AgmonComparison> agmon_comparison(const fs::path& dir, std::span<const Eigen::Vector2d> loop_m,
                                                std::span<const sim::metrics::RobotTrack> tracks, double a_s,
                                                double b_s) {
  std::ifstream in(dir / "team.json");
  if (!in) return std::nullopt;
  const auto team = nlohmann::json::parse(in);
  if (!team.contains("agmon")) return std::nullopt;
  const auto& block = team.at("agmon");
  AgmonComparison out;
  out.grid.segment_m = block.at("segment_m").get<double>();
  out.grid.step_s = block.at("step_s").get<double>();
  out.grid.d_segments = block.at("segments").get<int>();
  out.grid.t_steps = block.at("intruder_steps").get<int>();
  out.tau_steps = block.at("turn_steps").get<int>();
  out.p = block.at("p").get<double>();
  const auto columns = sim::read_csv_columns(dir / "decisions.csv", {"t_s", "direction"});
  std::vector<int> directions;
  for (const double d : columns[1]) directions.push_back(d < 0.0 ? -1 : 1);
  const auto moments = sim::metrics::moments_of(columns[0], directions);
  out.measured = sim::metrics::agmon_measured_ppd(loop_m, tracks, moments, out.grid, a_s, b_s);
  out.model_ppd =
      controllers::team::penetration_detection({out.grid.d_segments, out.grid.t_steps, out.tau_steps}, out.p);
  return out;
}

/// The figures of one patrol (its robots' tracks together), or a note saying why it has none.
std::optional<RunWatch> watch_patrol(const Patrol& patrol, const std::string& label, const PerimeterOptions& o,
                                     std::string& note) {
  if (patrol.robots.empty()) {
    note = label + ": its team.json has no robot folders beside it";
    return std::nullopt;
  }
  // The contour is the first robot's loop (the others' begin at other waypoints of it).
  const auto scenario = sim::scenario::load_scenario_file(patrol.robots.front() / "scenario.yaml");
  if (!scenario.mission.loop || scenario.mission.waypoints_m.size() < 2) {
    note = label + ": its mission is not a closed loop of two or more waypoints, so it has no perimeter";
    return std::nullopt;
  }
  std::vector<sim::metrics::RobotTrack> tracks;
  double a_s = -std::numeric_limits<double>::infinity(), b_s = -a_s;
  for (const auto& robot : patrol.robots) {
    const auto columns = sim::read_csv_columns(robot / "trajectory.csv", {"t_s", "x_m", "y_m"});
    sim::metrics::RobotTrack& track = tracks.emplace_back();
    for (std::size_t i = 0; i < columns[0].size(); ++i) {
      if (std::isfinite(columns[0][i]) && std::isfinite(columns[1][i]) && std::isfinite(columns[2][i]))
        track.push_back({columns[0][i], {columns[1][i], columns[2][i]}});
    }
    if (track.size() < 2) {
      note = label + ": " + robot.filename().string() + "/trajectory.csv holds fewer than two rows";
      return std::nullopt;
    }
    // The span every robot was on duty (each leaves the world when its laps are done).
    a_s = std::max(a_s, track.front().t_s);
    b_s = std::min(b_s, track.back().t_s);
  }
  RunWatch out{label, {}, o.range_m.value_or(scenario.sensor.max_range_m), std::nullopt};
  if (patrol.robots.size() > 1 || patrol.dir != patrol.robots.front())
    out.agmon = agmon_comparison(patrol.dir, scenario.mission.waypoints_m, tracks, a_s, b_s);
  for (const double t : o.intruder_s) {
    out.by_intruder.push_back(
        sim::metrics::perimeter_watch(scenario.mission.waypoints_m, o.section_m, tracks, out.range_m, t, a_s, b_s));
  }
  return out;
}

std::string table_of(const std::vector<RunWatch>& runs, const PerimeterOptions& o) {
  std::ostringstream md;
  md << "| run | intruder T (s) | PPD, random start | PPD, full knowledge | weakest section (full knowledge) | "
        "idleness mean (s) | idleness worst (s) | sections never timed |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    for (std::size_t i = 0; i < o.intruder_s.size(); ++i) {
      const auto& w = r.by_intruder[i];
      md << "| " << r.label << " | " << fixed(o.intruder_s[i], 0) << " | " << fixed(w.ppd_random, 3) << " | "
         << fixed(w.ppd_full_knowledge, 3) << " | " << place_of(w, w.weakest_full) << " | "
         << fixed(w.idleness_mean_s, 1) << " | " << fixed(w.idleness_worst_s, 1) << " | " << w.unwatched_sections
         << " of " << w.sections.size() << " |\n";
    }
  }
  return md.str();
}

/// The agmon teams' detection against the model's, segment by segment.
std::string agmon_table_of(const std::vector<RunWatch>& runs) {
  std::ostringstream md;
  for (const auto& r : runs) {
    if (!r.agmon) continue;
    const AgmonComparison& a = *r.agmon;
    char head[512];
    std::snprintf(head, sizeof head,
                  "\n## %s against Agmon's model\n\nd = %d segments of %.3f m, a step of %.3f s, t = %d steps, tau "
                  "= %d, p = %.4f; %zu (moment, robot) pairs (docs/metrics.md, \"Against Agmon's model\").\n\n"
                  "| segment i | PPD_i measured | PPD_i model | difference |\n|---|---|---|---|\n",
                  r.label.c_str(), a.grid.d_segments, a.grid.segment_m, a.grid.step_s, a.grid.t_steps, a.tau_steps, a.p,
                  a.measured.samples);
    md << head;
    for (std::size_t i = 0; i < a.measured.ppd.size(); ++i) {
      md << "| " << i + 1 << " | " << fixed(a.measured.ppd[i], 3) << " | " << fixed(a.model_ppd[i], 3) << " | "
         << fixed(a.measured.ppd[i] - a.model_ppd[i], 3) << " |\n";
    }
    const double model_min = *std::min_element(a.model_ppd.begin(), a.model_ppd.end());
    md << "| weakest | " << fixed(a.measured.weakest_ppd, 3) << " (i = " << a.measured.weakest_segment << ") | "
       << fixed(model_min, 3) << " | " << fixed(a.measured.weakest_ppd - model_min, 3) << " |\n";
  }
  return md.str();
}

void write_chart(const fs::path& png, const std::vector<RunWatch>& runs, const PerimeterOptions& o) {
  render::ChartSpec chart;
  char title[160];
  std::snprintf(title, sizeof title, "Penetration detection along the contour (random start, T = %.0f s)",
                o.intruder_s.front());
  chart.title = title;
  chart.x_label = "along the contour (m)";
  chart.y_label = "PPD";
  for (std::size_t r = 0; r < runs.size() && r < 8; ++r) {
    render::ChartSeries series{runs[r].label, {}, {}};
    for (const auto& s : runs[r].by_intruder.front().sections)
      if (s.ppd_random) series.points.emplace_back(s.section.s_m, *s.ppd_random);
    chart.series.push_back(std::move(series));
  }
  render::write_png(png, render::plot_chart(chart));
}

int perimeter(const PerimeterOptions& o) {
  const fs::path dir(o.dir);
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "protean perimeter: %s is not a folder\n", o.dir.c_str());
    return kExitBadInput;
  }
  const auto folders = patrols_under(dir);
  if (folders.empty()) {
    std::fprintf(stderr, "protean perimeter: no run folder (scenario.yaml and trajectory.csv) at or under %s\n",
                 o.dir.c_str());
    return kExitBadInput;
  }
  std::vector<RunWatch> runs;
  std::vector<std::string> notes;
  ProgressBar progress("perimeter", !o.quiet);
  for (const auto& patrol : folders) {
    const fs::path& run = patrol.dir;
    std::string label = run == dir ? run.filename().string() : fs::relative(run, dir).string();
    if (patrol.robots.size() > 1) label += " (team of " + std::to_string(patrol.robots.size()) + ")";
    std::string note;
    try {
      if (auto w = watch_patrol(patrol, label, o, note)) runs.push_back(std::move(*w));
    } catch (const std::exception& e) {
      note = label + ": " + e.what();
    }
    if (!note.empty()) notes.push_back(note);
    const std::size_t done = runs.size() + notes.size();
    progress.update(static_cast<double>(done) / static_cast<double>(folders.size()),
                    std::to_string(done) + " of " + std::to_string(folders.size()) + " runs");
  }
  progress.finish();
  for (const auto& note : notes) std::fprintf(stderr, "protean perimeter: skipped %s\n", note.c_str());
  if (runs.empty()) {
    std::fprintf(stderr, "protean perimeter: no run had a perimeter to measure\n");
    return kExitBadInput;
  }
  std::ostringstream md;
  char head[256];
  std::snprintf(head, sizeof head,
                "# Penetration detection\n\nSections of %.2f m along each run's contour, watched while the robot's "
                "centre is within %.2f m of their middle (docs/metrics.md, \"Penetration detection and section "
                "idleness\").\n\n",
                o.section_m, runs.front().range_m);
  md << head << table_of(runs, o) << "\n![detection along the contour](perimeter.png)\n" << agmon_table_of(runs);
  try {
    sim::write_file_atomic(dir / "perimeter.md", md.str());
    write_chart(dir / "perimeter.png", runs, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean perimeter: %s\n", e.what());
    return kExitBadInput;
  }
  std::fputs(table_of(runs, o).c_str(), stdout);
  std::fputs(agmon_table_of(runs).c_str(), stdout);
  return kExitOk;
}

}  // namespace

Command add_perimeter_command(CLI::App& app) {
  auto options = std::make_shared<PerimeterOptions>();
  CLI::App* sub = app.add_subcommand(
      "perimeter", "Penetration detection and section idleness of the runs in a folder, from their trajectories");
  sub->add_option("dir", options->dir, "a run folder, or a folder of run folders (table1, sweep --keep-runs)")
      ->required();
  sub->add_option("--intruder-s", options->intruder_s, "seconds the intruder needs to cross, e.g. 10,30,60")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  sub->add_option("--section-m", options->section_m, "length of a section of the contour (m)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--range-m", options->range_m,
                  "how near a robot's centre watches a section (default: the sensor's range)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--quiet", options->quiet, "no progress line");
  return {sub, [options]() { return perimeter(*options); }};
}

}  // namespace protean::tools
