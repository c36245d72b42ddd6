// protean threat DIR: one report of every adversary's success beside the mission's cost,
// for a run folder, a table1 or compare folder (the run folders under it), or a sweep
// folder (its sweep.csv). Rows group the runs of one setting: a table1 case's repeats
// (folder names ending -rN), or a sweep's seeds. Writes threat.md and threat.png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "render/xy_chart.hpp"
#include "sim/run/atomic_file.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct ThreatOptions {
  std::string dir;
  bool quiet = false;
};

/// The figures a row shows, each a metric key of summary.json's "metrics".
const std::vector<std::string> kKeys{"lap_time_overhead_pct",
                                     "firing_fraction_cv",
                                     "firing_fraction_kalman_cv",
                                     "firing_fraction_kalman_ca",
                                     "firing_fraction_ekf_ct",
                                     "firing_fraction_imm",
                                     "ambush_hit_weakest_out_of_sample",
                                     "ambush_hit_median_out_of_sample",
                                     "ambush_arrival_sd_median_s",
                                     "aware_recall",
                                     "aware_next_error_median_s_k5",
                                     "blind_next_error_median_s",
                                     "idleness_worst_s",
                                     "visit_order_entropy_bits",
                                     "mean_lap_s"};

struct ThreatRow {
  std::string label;
  std::map<std::string, std::vector<double>> values;  ///< per key, one per run that has it
  int runs = 0;
  std::optional<double> mean(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end() || it->second.empty()) return std::nullopt;
    double sum = 0.0;
    for (const double v : it->second) sum += v;
    return sum / static_cast<double>(it->second.size());
  }
};

/// A table1 repeat folder's name without its repeat: "case1-r3" -> "case1".
std::string without_repeat(const std::string& name) {
  const auto dash = name.rfind("-r");
  if (dash == std::string::npos || dash + 2 >= name.size()) return name;
  for (std::size_t i = dash + 2; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return name;
  }
  return name.substr(0, dash);
}

ThreatRow& row_of(std::vector<ThreatRow>& rows, const std::string& label) {
  for (auto& r : rows) {
    if (r.label == label) return r;
  }
  rows.push_back({label, {}, 0});
  return rows.back();
}

/// Rows from the run folders at or under `dir` (a run folder's own summary.json, not its
/// baseline/): grouped by their path below `dir` without the repeat suffix.
std::vector<ThreatRow> rows_from_runs(const fs::path& dir) {
  std::vector<fs::path> summaries;
  if (fs::exists(dir / "summary.json")) {
    summaries.push_back(dir / "summary.json");
  } else {
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && fs::exists(it->path() / "summary.json")) {
        summaries.push_back(it->path() / "summary.json");
        it.disable_recursion_pending();  // a run's baseline/ belongs to the run
      }
    }
  }
  std::sort(summaries.begin(), summaries.end());
  std::vector<ThreatRow> rows;
  for (const auto& file : summaries) {
    std::ifstream in(file);
    const auto summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded() || !summary.contains("metrics")) continue;
    const fs::path run = file.parent_path();
    ThreatRow& row =
        row_of(rows, run == dir ? run.filename().string() : without_repeat(fs::relative(run, dir).string()));
    ++row.runs;
    for (const auto& key : kKeys) {
      const auto& m = summary["metrics"];
      if (m.contains(key) && m[key].is_number()) row.values[key].push_back(m[key].get<double>());
    }
  }
  return rows;
}

/// Rows from a sweep folder's sweep.csv: one per setting (the columns before seed_index
/// and after it up to the first result, without run and seed).
std::vector<ThreatRow> rows_from_sweep(const fs::path& csv_file) {
  std::ifstream in(csv_file);
  std::string line;
  std::vector<std::string> header;
  std::getline(in, line);
  {
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) header.push_back(cell);
  }
  // Parameters: the columns between seed_index and the first result column.
  std::vector<std::size_t> parameters;
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  const auto seed = column.find("seed_index");
  for (std::size_t i = seed == column.end() ? 0 : seed->second + 1; i < header.size(); ++i) {
    if (header[i] == "status" || header[i].rfind("metrics.", 0) == 0) break;
    parameters.push_back(i);
  }
  std::vector<ThreatRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    std::string label;
    for (const auto p : parameters)
      label += (label.empty() ? "" : ", ") + header[p] + "=" + (p < cells.size() ? cells[p] : "");
    ThreatRow& row = row_of(rows, label.empty() ? "all runs" : label);
    ++row.runs;
    for (const auto& key : kKeys) {
      const auto it = column.find("metrics." + key);
      if (it == column.end() || it->second >= cells.size() || cells[it->second].empty()) continue;
      try {
        row.values[key].push_back(std::stod(cells[it->second]));
      } catch (const std::exception&) {
      }
    }
  }
  return rows;
}

int threat(const ThreatOptions& options) {
  const fs::path dir(options.dir);
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "protean: threat: expected a run, table1, compare or sweep folder, found '%s'\n",
                 options.dir.c_str());
    return kExitBadInput;
  }
  std::vector<ThreatRow> rows =
      fs::exists(dir / "sweep.csv") ? rows_from_sweep(dir / "sweep.csv") : rows_from_runs(dir);
  if (rows.empty()) {
    std::fprintf(stderr, "protean: threat: no run summaries (summary.json) or sweep.csv in %s\n", options.dir.c_str());
    return kExitBadInput;
  }
  // A table1 folder's runs have no baseline of their own: their lap time is against its
  // FTO-free run, the folder "baseline".
  const auto baseline =
      std::find_if(rows.begin(), rows.end(), [](const ThreatRow& r) { return r.label == "baseline"; });
  if (baseline != rows.end() && baseline->mean("mean_lap_s")) {
    const double lap_s = *baseline->mean("mean_lap_s");
    for (ThreatRow& row : rows) {
      if (!row.values["lap_time_overhead_pct"].empty()) continue;
      for (const double lap : row.values["mean_lap_s"])
        row.values["lap_time_overhead_pct"].push_back(100.0 * (lap / lap_s - 1.0));
    }
  }
  std::ostringstream md;
  md << "# Threat report: " << dir.filename().string() << "\n\n"
     << "Each adversary's success beside the mission's cost (docs/metrics.md), the mean over each row's runs. Firing: "
        "share of the time a sniper has a firing solution; best filter: the tracking filter (default noises) that "
        "fired "
        "most. Ambusher: per-lap hit probability out-of-sample, at the weakest and the median section. Method-aware: "
        "median error predicting the next FTO's appearance from the last 5 dodges seen, against the blind guess; its "
        "skill is 1 - error / blind. Lap time +%: against the run's own FTO-free baseline (empty without one).\n\n"
     << "| row | runs | lap time +% | CV sniper firing | best filter firing | ambusher weakest / median | arrival "
        "spread (s) "
        "| method-aware error / blind (s) | skill | worst idleness (s) | visit-order entropy (bits) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  render::ChartSeries sniper{"CV sniper firing", {}, {}}, filter{"best tracking filter firing", {}, {}},
      ambush{"ambusher hit, weakest section", {}, {}}, aware{"method-aware skill", {}, {}};
  for (const ThreatRow& row : rows) {
    std::optional<double> best;
    std::string best_name;
    for (const std::string model : {"kalman_cv", "kalman_ca", "ekf_ct", "imm"}) {
      const auto v = row.mean("firing_fraction_" + model);
      if (v && (!best || *v > *best)) {
        best = v;
        best_name = model;
      }
    }
    const auto error = row.mean("aware_next_error_median_s_k5");
    const auto blind = row.mean("blind_next_error_median_s");
    const std::optional<double> skill =
        error && blind && *blind > 0.0 ? std::optional(std::max(0.0, 1.0 - *error / *blind)) : std::nullopt;
    md << "| " << row.label << " | " << row.runs << " | " << fixed(row.mean("lap_time_overhead_pct"), 1) << " | "
       << fixed(row.mean("firing_fraction_cv"), 3) << " | " << fixed(best, 3) << (best ? " (" + best_name + ")" : "")
       << " | " << fixed(row.mean("ambush_hit_weakest_out_of_sample"), 3) << " / "
       << fixed(row.mean("ambush_hit_median_out_of_sample"), 3) << " | "
       << fixed(row.mean("ambush_arrival_sd_median_s"), 2) << " | " << fixed(error, 2) << " / " << fixed(blind, 2)
       << " | " << fixed(skill, 2) << " | " << fixed(row.mean("idleness_worst_s"), 1) << " | "
       << fixed(row.mean("visit_order_entropy_bits"), 3) << " |\n";
    const auto cost = row.mean("lap_time_overhead_pct");
    if (!cost) continue;
    auto add = [&](render::ChartSeries& series, const std::optional<double>& y) {
      if (!y) return;
      series.points.emplace_back(*cost, *y);
      series.labels.push_back(row.label);
    };
    add(sniper, row.mean("firing_fraction_cv"));
    add(filter, best);
    add(ambush, row.mean("ambush_hit_weakest_out_of_sample"));
    add(aware, skill);
  }
  sim::write_file_atomic(dir / "threat.md", md.str());
  render::ChartSpec chart;
  chart.title = "Adversaries' success against the mission's cost: " + dir.filename().string();
  chart.x_label = "lap time overhead (%)";
  chart.y_label = "adversary success (share)";
  for (auto* series : {&sniper, &filter, &ambush, &aware}) {
    if (!series->points.empty()) chart.series.push_back(render::sorted_by_x(*series));
  }
  bool drawn = false;
  if (!chart.series.empty()) {
    try {
      render::write_png(dir / "threat.png", render::plot_chart(chart));
      drawn = true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "protean: threat.md is written, but threat.png is not: %s\n", e.what());
    }
  }
  if (!options.quiet) {
    std::fputs(md.str().c_str(), stdout);
    std::printf(
        "\nwrote %s%s\n", (dir / "threat.md").string().c_str(),
        drawn ? (" and " + (dir / "threat.png").string()).c_str() : " (no plot: no row has a lap-time overhead)");
  }
  return kExitOk;
}

}  // namespace

Command add_threat_command(CLI::App& app) {
  auto options = std::make_shared<ThreatOptions>();
  CLI::App* sub =
      app.add_subcommand("threat", "One report of every adversary's success beside the mission's cost, for a folder");
  sub->add_option("dir", options->dir, "a run, table1, compare or sweep folder")->required();
  sub->add_flag("--quiet,-q", options->quiet, "no report on stdout");
  return {sub, [options]() { return threat(*options); }};
}

}  // namespace protean::tools
