// protean table1: the paper's Table 1 reproduced on our physics, with the adversary's
// view and the mission's cost, in parallel runs.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/run_folder_plot.hpp"
#include "render/xy_chart.hpp"
#include "sim/metrics/fto_intervals.hpp"
#include "sim/metrics/paper_table1.hpp"
#include "sim/metrics/statistics.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/sweep_spec.hpp"
#include "sim/text/number_format.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/job_pool.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;
using sim::metrics::kPaperTable1;
using sim::metrics::PaperCase;

struct Table1Options {
  std::string world = (sim::scenario::worlds_dir() / "paper_empty.yaml").string();
  std::string out_dir;
  std::int64_t laps = 40;
  std::vector<int> cases{1, 2, 3, 4, 5, 6, 7, 8};
  std::string source = "cat_map";
  std::string avoider = "tangent_bug";
  std::string engine;  ///< empty: the world's own physics.engine
  int repeat = 1;
  int jobs = 0;
  bool quiet = false;
  std::vector<std::string> overrides;
};

/// Seed r of a repeat: the paper's seed first, then others off the short orbits.
std::string seed_override(const std::string& source, int r) {
  if (source == "mt19937" || source == "keyed") return "seed=" + std::to_string(r + 1);
  const Eigen::Vector2d xy = sim::scenario::shifted_seed_xy({0.18, 0.35}, r);
  return "fto.seed_xy=[" + sim::format_number(xy.x()) + ", " + sim::format_number(xy.y()) + "]";
}

struct Row {
  std::string label;
  const PaperCase* paper = nullptr;
  std::vector<nlohmann::json> summaries;  // one per repeat
};

std::optional<double> metric(const nlohmann::json& summary, const std::string& key) {
  if (!summary.contains("metrics")) return std::nullopt;
  const auto& m = summary["metrics"];
  if (!m.contains(key) || !m[key].is_number()) return std::nullopt;
  return m[key].get<double>();
}

std::optional<double> lead_metric(const nlohmann::json& summary, double lead_s, const std::string& key) {
  if (!summary.contains("metrics")) return std::nullopt;
  for (const auto& l : summary["metrics"]["prediction_errors"]) {
    if (std::abs(l["lead_s"].get<double>() - lead_s) < 1e-9 && l[key].is_number()) return l[key].get<double>();
  }
  return std::nullopt;
}

/// Mean over the repeats, and the sample standard deviation when there are several.
std::pair<std::optional<double>, std::optional<double>> spread(const std::vector<std::optional<double>>& values) {
  std::vector<double> present;
  for (const auto& v : values) {
    if (v) present.push_back(*v);
  }
  const auto mean = sim::metrics::mean(present);
  if (!mean || present.size() < 2) return {mean, std::nullopt};
  double sum = 0.0;
  for (const double v : present) sum += (v - *mean) * (v - *mean);
  return {mean, std::sqrt(sum / static_cast<double>(present.size() - 1))};
}

struct Column {
  std::string name;
  std::string key;      // summary metric, or "" for derived ones below
  double lead_s = 0.0;  // for prediction-error columns
  int digits = 3;
};

/// Every per-run figure the table aggregates, in table1.csv's order.
const std::vector<Column>& table1_columns() {
  static const std::vector<Column> columns{
      {"rmsd_m", "rmsd_m", 0, 3},
      {"mtbfto_measured_s", "mtbfto_measured_s", 0, 2},
      {"mtbfto_avoided_s", "mtbfto_avoided_s", 0, 2},
      {"lap_time_overhead_pct", "", 0, 1},
      {"path_length_overhead_pct", "", 0, 1},
      {"cv_median_1s_m", "cv_median_m", 1.0, 3},
      {"cv_p90_1s_m", "cv_p90_m", 1.0, 3},
      {"cv_median_2s_m", "cv_median_m", 2.0, 3},
      {"cv_p90_2s_m", "cv_p90_m", 2.0, 3},
      {"cv_median_4s_m", "cv_median_m", 4.0, 3},
      {"cv_p90_4s_m", "cv_p90_m", 4.0, 3},
      {"ctr_median_2s_m", "ctr_median_m", 2.0, 3},
      {"firing_fraction_cv", "firing_fraction_cv", 0, 3},
      {"firing_fraction_ctr", "firing_fraction_ctr", 0, 3},
      {"firing_fraction_kalman_cv", "firing_fraction_kalman_cv", 0, 3},
      {"firing_fraction_kalman_ca", "firing_fraction_kalman_ca", 0, 3},
      {"firing_fraction_ekf_ct", "firing_fraction_ekf_ct", 0, 3},
      {"firing_fraction_imm", "firing_fraction_imm", 0, 3},
      {"firing_fraction_kalman_cv_tuned", "firing_fraction_kalman_cv_tuned", 0, 3},
      {"firing_fraction_kalman_ca_tuned", "firing_fraction_kalman_ca_tuned", 0, 3},
      {"firing_fraction_ekf_ct_tuned", "firing_fraction_ekf_ct_tuned", 0, 3},
      {"firing_fraction_imm_tuned", "firing_fraction_imm_tuned", 0, 3},
      {"ambush_hit_weakest_in_sample", "ambush_hit_weakest_in_sample", 0, 3},
      {"ambush_hit_median_in_sample", "ambush_hit_median_in_sample", 0, 3},
      {"ambush_hit_weakest_out_of_sample", "ambush_hit_weakest_out_of_sample", 0, 3},
      {"ambush_hit_median_out_of_sample", "ambush_hit_median_out_of_sample", 0, 3},
      {"ambush_arrival_sd_median_s", "ambush_arrival_sd_median_s", 0, 2},
      {"ambush_interval_sd_median_s", "ambush_interval_sd_median_s", 0, 2},
      {"idleness_mean_s", "idleness_mean_s", 0, 1},
      {"idleness_worst_s", "idleness_worst_s", 0, 1},
      {"visit_order_entropy_bits", "visit_order_entropy_bits", 0, 3},
      {"aware_recall", "aware_recall", 0, 3},
      {"aware_precision", "aware_precision", 0, 3},
      {"aware_next_error_median_s_k1", "aware_next_error_median_s_k1", 0, 2},
      {"aware_next_error_median_s_k5", "aware_next_error_median_s_k5", 0, 2},
      {"recorded_next_error_median_s_k1", "recorded_next_error_median_s_k1", 0, 2},
      {"recorded_next_error_median_s_k5", "recorded_next_error_median_s_k5", 0, 2},
      {"blind_next_error_median_s", "blind_next_error_median_s", 0, 2},
      {"straight_median_s", "straight_median_s", 0, 2},
      {"straight_time_fraction", "straight_time_fraction", 0, 3},
      {"fto_speed_ratio_median", "fto_speed_ratio_median", 0, 2},
      {"fto_dodge_median_m", "fto_dodge_median_m", 0, 3},
  };
  return columns;
}

/// Refuses cases outside 1-8 and a --set of a key the table sets itself (it would be dropped).
bool options_valid(const Table1Options& options) {
  for (const int c : options.cases) {
    if (c < 1 || c > 8) {
      std::fprintf(stderr, "protean: --cases: expected case numbers 1 to 8, found %d\n", c);
      return false;
    }
  }
  std::vector<ClaimedKey> claimed{
      {"mission.laps", "use --laps"},
      {"fto.source", "use --source"},
      {"controller.avoider", "use --avoider"},
      {"fto.enabled", "the table runs an FTO-free row and its cases with FTOs"},
      {"fto.t_s_range_s", "the cases set it (choose them with --cases; other timings: protean sweep)"},
      {"fto.t_a_range_s", "the cases set it (choose them with --cases; other timings: protean sweep)"},
      {options.source == "mt19937" || options.source == "keyed" ? "seed" : "fto.seed_xy",
       "--repeat sets it, one draw per repeat (other draws: protean sweep)"},
      {"metrics.compare_with_fto_free", "the table runs its own FTO-free row"},
      {"output.render", "the table draws its own images; draw a run folder with protean render"}};
  if (!options.engine.empty()) claimed.push_back({"physics.engine", "use --engine"});
  return overrides_free_of("table1", options.overrides, claimed);
}

/// The table's runs: a row per case (the FTO-free row first), a job per run, in the order
/// the jobs start in, and which row and folder each job's run belongs to.
struct Table1Plan {
  std::vector<Row> rows;
  std::vector<Job> jobs;
  std::vector<std::pair<std::size_t, std::string>> job_dirs;  // row, run folder
};

Table1Plan plan_runs(const Table1Options& options, const std::vector<std::string>& common, const fs::path& out) {
  Table1Plan plan;
  std::vector<double> expected_load;  // per job, for the order the jobs start in
  auto add_job = [&](std::size_t row, const std::string& name, const std::vector<std::string>& sets, double load) {
    expected_load.push_back(load);
    const fs::path dir = out / name;
    Job job;
    // Runs draw nothing: the table draws each case's first laps itself at the end.
    job.arguments = {"run",         options.world,     "--quiet",
                     "--no-render", "--overwrite",     "--out",
                     dir.string(),  "--progress-file", (out / (name + ".progress")).string()};
    for (const auto& s : common) job.arguments.insert(job.arguments.end(), {"--set", s});
    for (const auto& s : sets) job.arguments.insert(job.arguments.end(), {"--set", s});
    job.progress_file = (out / (name + ".progress")).string();
    job.log_file = (out / (name + ".log")).string();
    plan.jobs.push_back(job);
    plan.job_dirs.emplace_back(row, dir.string());
  };
  plan.rows.push_back({"FTO-free", nullptr, {}});
  add_job(0, "baseline", {"fto.enabled=false"}, 0.0);
  for (const int c : options.cases) {
    const PaperCase& paper = kPaperTable1[static_cast<std::size_t>(c - 1)];
    plan.rows.push_back({std::to_string(c), &paper, {}});
    for (int r = 0; r < options.repeat; ++r) {
      add_job(
          plan.rows.size() - 1, "case" + std::to_string(c) + (options.repeat > 1 ? "-r" + std::to_string(r + 1) : ""),
          {"fto.t_s_range_s=[" + sim::format_number(paper.t_s_min_s) + ", " + sim::format_number(paper.t_s_max_s) + "]",
           "fto.t_a_range_s=[" + sim::format_number(paper.t_a_min_s) + ", " + sim::format_number(paper.t_a_max_s) + "]",
           seed_override(options.source, r)},
          0.5 * (paper.t_a_min_s + paper.t_a_max_s) / paper.paper_mtbfto_s);
    }
  }
  // Longest first, so that no long run starts last and leaves the other cores idle: a
  // case's laps grow with the share of time spent dodging, mean t_a / MTBFTO.
  std::vector<std::size_t> start_order(plan.jobs.size());
  std::iota(start_order.begin(), start_order.end(), std::size_t{0});
  std::stable_sort(start_order.begin(), start_order.end(),
                   [&](std::size_t a, std::size_t b) { return expected_load[a] > expected_load[b]; });
  std::vector<Job> sorted_jobs;
  std::vector<std::pair<std::size_t, std::string>> sorted_dirs;
  for (const std::size_t i : start_order) {
    sorted_jobs.push_back(plan.jobs[i]);
    sorted_dirs.push_back(plan.job_dirs[i]);
  }
  plan.jobs = std::move(sorted_jobs);
  plan.job_dirs = std::move(sorted_dirs);
  return plan;
}

/// Reads each finished run's summary.json into its row; returns how many runs failed.
int collect_summaries(Table1Plan& plan) {
  int failures = 0;
  std::error_code ec;
  for (const auto& job : plan.jobs) fs::remove(job.progress_file, ec);
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    std::ifstream in(fs::path(plan.job_dirs[i].second) / "summary.json");
    if (plan.jobs[i].exit_status != 0 || !in) {
      ++failures;
      std::fprintf(stderr, "protean: run %s ended with status %d (see %s)\n", plan.job_dirs[i].second.c_str(),
                   plan.jobs[i].exit_status, plan.jobs[i].log_file.c_str());
      if (!in) continue;
    }
    plan.rows[plan.job_dirs[i].first].summaries.push_back(nlohmann::json::parse(in));
  }
  return failures;
}

/// The FTO-free run's mean lap, what the overheads are measured against.
struct Baseline {
  double lap_s = 0.0;
  double path_m = 0.0;
};

Baseline baseline_of(const std::vector<Row>& rows) {
  if (rows[0].summaries.empty()) return {};
  return {metric(rows[0].summaries[0], "mean_lap_s").value_or(0.0),
          metric(rows[0].summaries[0], "mean_lap_path_m").value_or(0.0)};
}

/// A column's value in each of the row's runs.
std::vector<std::optional<double>> values_of(const Row& row, const Column& column, const Baseline& baseline) {
  std::vector<std::optional<double>> values;
  for (const auto& s : row.summaries) {
    if (column.name == "lap_time_overhead_pct") {
      const auto lap = metric(s, "mean_lap_s");
      values.push_back(lap && baseline.lap_s > 0 ? std::optional(100.0 * (*lap / baseline.lap_s - 1.0)) : std::nullopt);
    } else if (column.name == "path_length_overhead_pct") {
      const auto path = metric(s, "mean_lap_path_m");
      values.push_back(path && baseline.path_m > 0 ? std::optional(100.0 * (*path / baseline.path_m - 1.0))
                                                   : std::nullopt);
    } else if (column.lead_s > 0) {
      values.push_back(lead_metric(s, column.lead_s, column.key));
    } else {
      values.push_back(metric(s, column.key));
    }
  }
  return values;
}

/// The mission's cost at its worst: over all the row's runs, the longest single lap
/// against the FTO-free run's mean lap, and the longest time without coming nearer the
/// waypoint; and how many runs completed their laps.
struct Worst {
  std::optional<double> lap_pct;
  std::optional<double> no_progress_s;
  int completed = 0;
};

Worst worst_of(const Row& row, const Baseline& baseline) {
  Worst worst;
  for (const auto& s : row.summaries) {
    if (const auto lap = metric(s, "worst_lap_s"); lap && baseline.lap_s > 0) {
      worst.lap_pct = std::max(worst.lap_pct.value_or(-100.0), 100.0 * (*lap / baseline.lap_s - 1.0));
    }
    if (const auto t = metric(s, "longest_no_progress_s"))
      worst.no_progress_s = std::max(worst.no_progress_s.value_or(0.0), *t);
    worst.completed += s.value("status", "") == "completed" ? 1 : 0;
  }
  return worst;
}

/// The longest any waypoint of any of the row's runs waited between visits.
std::optional<double> worst_idleness_of(const Row& row) {
  std::optional<double> worst;
  for (const auto& s : row.summaries) {
    if (const auto t = metric(s, "idleness_worst_s")) worst = std::max(worst.value_or(0.0), *t);
  }
  return worst;
}

/// table1.csv and the Markdown tables (the paper's, then the three adversaries').
struct Table1Text {
  std::string csv;
  std::string md;
};

Table1Text write_tables(const std::vector<Row>& rows, const sim::Scenario& world, const Table1Options& options) {
  const std::vector<Column>& columns = table1_columns();
  const Baseline baseline = baseline_of(rows);
  std::ostringstream csv;
  std::ostringstream md;
  csv << "case,t_s_min_s,t_s_max_s,t_a_min_s,t_a_max_s,mtbfto_eq6_s,paper_mtbfto_s,mtbfto_expected_s,runs,laps,"
         "collisions,"
         "completed,worst_lap_overhead_pct,longest_no_progress_s";
  md << "| case | t_s (s) | t_a (s) | MTBFTO eq. 6 (s) | MTBFTO expected (s) | RMSD at P (m)";
  for (const auto& c : columns) {
    csv << "," << c.name << (options.repeat > 1 ? "," + c.name + "_std" : "");
  }
  md << " | MTBFTO measured (s) | lap time +% | path +% | CV error 1 s med/p90 (m) | CV error 2 s med/p90 (m) | "
        "CV error 4 s med/p90 (m) | firing solution CV / CTR | straight run median (s) | time in aimable runs | "
        "speed during FTOs / cruise | sideways dodge (m) | worst lap +% | longest without progress (s) | "
        "runs completed | collisions |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "\n";
  // The adversaries' success beside the mission's cost, one row per case.
  std::ostringstream adversaries;
  adversaries << "\n## Against the tracking-filter snipers\n\n"
              << "Firing solution of each sniper (the same rule as CV / CTR above), seeing the chassis position with "
              << sim::format_number(world.metrics.observer_noise_m)
              << " m of noise per coordinate; self-tuned: the process noise that fired most on the first half of the "
                 "laps, scored on the second half (docs/metrics.md).\n\n"
              << "| case | lap time +% | CV / CTR | Kalman CV | Kalman CA | EKF coordinated turn | IMM (CV + CT) | "
                 "self-tuned: Kalman CV / CA / CT / IMM |\n"
              << "|---|---|---|---|---|---|---|---|\n";
  std::ostringstream aware;
  aware << "\n## Against the adversary who knows the method\n\n"
        << "It sees FTOs only as dodges in the trajectory (recall: share of the FTOs it saw; precision: share of its "
           "dodges that were FTOs), inverts eq. 5 through the cat map over the last k it saw, and predicts when the "
           "next FTO appears: median absolute error. From the record: the same with every FTO seen to the control "
           "tick. Blind: the previous FTO's vanishing plus the middle of the t_s range (docs/metrics.md).\n\n"
        << "| case | lap time +% | dodges seen: recall / precision | next FTO from dodges, k = 1 / 5 (s) | "
           "from the record, k = 1 / 5 (s) | blind (s) |\n"
        << "|---|---|---|---|---|---|\n";
  std::ostringstream ambush;
  ambush
      << "\n## Against the ambusher who learns, and the schedule\n\n"
      << "Per-lap hit probability of a spot of radius " << sim::format_number(world.metrics.hit_radius_m)
      << " m aimed where most laps crossed, at sections every " << sim::format_number(world.metrics.ambush_spacing_m)
      << " m along each side (" << sim::format_number(world.metrics.ambush_corner_margin_m)
      << " m clear of the corners): at the weakest section and the median one; in-sample (learnt on every lap) and "
         "out-of-sample (learnt on the first half, scored on the second). Arrival spread: the median over the "
         "sections of the standard deviation of when a lap passes, after its start and after the previous lap's pass. "
         "Idleness: time between visits of a waypoint (docs/metrics.md).\n\n"
      << "| case | lap time +% | in-sample weakest / median | out-of-sample weakest / median | arrival spread after "
         "lap start (s) | after previous pass (s) | idleness mean / worst (s) | visit-order entropy (bits) |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    std::int64_t laps = 0;
    std::int64_t collisions = 0;
    for (const auto& s : row.summaries) {
      laps += s.value("laps_completed", 0);
      collisions += s.value("collisions", 0);
    }
    const bool has_fto = row.paper != nullptr;
    const Eigen::Vector2d ts =
        has_fto ? Eigen::Vector2d(row.paper->t_s_min_s, row.paper->t_s_max_s) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d ta =
        has_fto ? Eigen::Vector2d(row.paper->t_a_min_s, row.paper->t_a_max_s) : Eigen::Vector2d::Zero();
    const std::optional<double> eq6 = has_fto ? std::optional(sim::metrics::mtbfto_eq6_s(ts, ta)) : std::nullopt;
    const std::optional<double> expected =
        has_fto ? std::optional(sim::metrics::mtbfto_expected_s(ts, ta)) : std::nullopt;
    csv << row.label << ","
        << (has_fto ? fixed(ts.x(), 1) + "," + fixed(ts.y(), 1) + "," + fixed(ta.x(), 1) + "," + fixed(ta.y(), 1)
                    : ",,,")
        << "," << fixed(eq6, 2) << "," << (has_fto ? fixed(row.paper->paper_mtbfto_s, 2) : "") << ","
        << fixed(expected, 2) << "," << row.summaries.size() << "," << laps << "," << collisions;
    const Worst worst = worst_of(row, baseline);
    csv << "," << worst.completed << "," << fixed(worst.lap_pct, 2) << "," << fixed(worst.no_progress_s, 2);
    std::map<std::string, std::pair<std::optional<double>, std::optional<double>>> agg;
    for (const auto& c : columns) {
      agg[c.name] = spread(values_of(row, c, baseline));
      csv << "," << fixed(agg[c.name].first, c.digits + 2);
      if (options.repeat > 1) csv << "," << fixed(agg[c.name].second, c.digits + 2);
    }
    csv << "\n";
    auto cell = [&](const std::string& name, int digits) {
      const auto& [m, s] = agg[name];
      return fixed(m, digits) + (s ? " ± " + fixed(s, digits) : "");
    };
    md << "| " << row.label << " | " << (has_fto ? fixed(ts.x(), 0) + "-" + fixed(ts.y(), 0) : "") << " | "
       << (has_fto ? fixed(ta.x(), 1) + "-" + fixed(ta.y(), 1) : "") << " | " << fixed(eq6, 2) << " | "
       << fixed(expected, 2) << " | " << cell("rmsd_m", 3) << " | " << cell("mtbfto_measured_s", 2) << " | "
       << cell("lap_time_overhead_pct", 1) << " | " << cell("path_length_overhead_pct", 1) << " | "
       << cell("cv_median_1s_m", 3) << " / " << cell("cv_p90_1s_m", 3) << " | " << cell("cv_median_2s_m", 3) << " / "
       << cell("cv_p90_2s_m", 3) << " | " << cell("cv_median_4s_m", 3) << " / " << cell("cv_p90_4s_m", 3) << " | "
       << cell("firing_fraction_cv", 3) << " / " << cell("firing_fraction_ctr", 3) << " | "
       << cell("straight_median_s", 1) << " | " << cell("straight_time_fraction", 3) << " | "
       << cell("fto_speed_ratio_median", 2) << " | " << cell("fto_dodge_median_m", 3) << " | "
       << fixed(worst.lap_pct, 1) << " | " << fixed(worst.no_progress_s, 1) << " | " << worst.completed << "/"
       << row.summaries.size() << " | " << collisions << " |\n";
    adversaries << "| " << row.label << " | " << cell("lap_time_overhead_pct", 1) << " | "
                << cell("firing_fraction_cv", 3) << " / " << cell("firing_fraction_ctr", 3) << " | "
                << cell("firing_fraction_kalman_cv", 3) << " | " << cell("firing_fraction_kalman_ca", 3) << " | "
                << cell("firing_fraction_ekf_ct", 3) << " | " << cell("firing_fraction_imm", 3) << " | "
                << cell("firing_fraction_kalman_cv_tuned", 3) << " / " << cell("firing_fraction_kalman_ca_tuned", 3)
                << " / " << cell("firing_fraction_ekf_ct_tuned", 3) << " / " << cell("firing_fraction_imm_tuned", 3)
                << " |\n";
    ambush << "| " << row.label << " | " << cell("lap_time_overhead_pct", 1) << " | "
           << cell("ambush_hit_weakest_in_sample", 3) << " / " << cell("ambush_hit_median_in_sample", 3) << " | "
           << cell("ambush_hit_weakest_out_of_sample", 3) << " / " << cell("ambush_hit_median_out_of_sample", 3)
           << " | " << cell("ambush_arrival_sd_median_s", 2) << " | " << cell("ambush_interval_sd_median_s", 2) << " | "
           << cell("idleness_mean_s", 1) << " / " << fixed(worst_idleness_of(row), 1) << " | "
           << cell("visit_order_entropy_bits", 3) << " |\n";
    if (row.paper) {
      aware << "| " << row.label << " | " << cell("lap_time_overhead_pct", 1) << " | " << cell("aware_recall", 3)
            << " / " << cell("aware_precision", 3) << " | " << cell("aware_next_error_median_s_k1", 2) << " / "
            << cell("aware_next_error_median_s_k5", 2) << " | " << cell("recorded_next_error_median_s_k1", 2) << " / "
            << cell("recorded_next_error_median_s_k5", 2) << " | " << cell("blind_next_error_median_s", 2) << " |\n";
    }
  }
  md << adversaries.str() << ambush.str() << aware.str();
  return {csv.str(), md.str()};
}

/// table1.md's first lines: what ran, how much of it, in how long, and what the columns mean.
std::string table_header(const Table1Plan& plan, const sim::Scenario& world, const Table1Options& options,
                         const std::string& world_name, double wall_s, int parallel) {
  double simulated_s = 0.0;
  std::int64_t steps = 0;
  for (const auto& row : plan.rows) {
    for (const auto& s : row.summaries) {
      simulated_s += s.value("sim_time_s", 0.0);
      steps += s.value("physics_steps", std::int64_t{0});
    }
  }
  std::ostringstream header;
  header << "# Table 1 on " << world_name << "\n\n"
         << options.laps << " laps per run, engine "
         << (world.physics.engine == sim::EngineKind::kinematic ? "kinematic" : "bullet") << ", source "
         << options.source << ", avoider " << options.avoider << ", " << options.repeat << " seed(s) per case"
         << (options.repeat > 1 ? " (mean ± standard deviation)" : "") << "; " << plan.jobs.size() << " runs ("
         << fixed(simulated_s, 0) << " simulated s, " << steps << " physics steps) in " << fixed(wall_s, 1)
         << " s wall on " << parallel << " parallel jobs.\n"
         << "RMSD at P(" << sim::format_number(world.metrics.cross_section_point_m.x()) << ", "
         << sim::format_number(world.metrics.cross_section_point_m.y()) << ") over the laps' crossings of the "
         << "cross-section; prediction errors of an observer seeing the robot at " << world.sensor.rate_hz
         << " Hz; firing solution: prediction within " << sim::format_number(world.metrics.hit_radius_m)
         << " m over a whole " << sim::format_number(world.metrics.aim_s)
         << " s aim window (constant-velocity / constant-turn-rate predictor); straight runs: no heading change over "
         << sim::format_number(world.metrics.heading_change_threshold_deg) << " deg, 0.5 s or longer; aimable: "
         << "at least the aim time; speed during FTOs and sideways dodge: medians over the FTOs of the robot's mean "
         << "forward speed while each was active and of its sideways displacement when it vanished (ftos.csv); "
         << "worst lap and longest without progress: the longest single lap of any of the row's runs against the "
         << "FTO-free run's mean lap, and the longest time any of them went without coming 5 cm nearer its waypoint; "
         << "collisions: over all the row's runs.\n\n";
  return header.str();
}

/// Pictures: each run's first three laps (the paper's figures 7, 8, 10), and RMSD against
/// MTBFTO for the cases run. A failure to draw leaves the tables written.
void draw_images(const Table1Plan& plan, const sim::Scenario& world, const std::string& world_name,
                 const fs::path& out) {
  try {
    sim::OutputConfig image = world.output;
    image.laps_shown = {1, 2, 3};
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
      if (plan.jobs[i].exit_status != 0) continue;
      const fs::path dir(plan.job_dirs[i].second);
      render::render_run_folder(dir, out / (dir.filename().string() + ".png"), image);
    }
    render::ChartSpec chart;
    chart.title = "RMSD at P against MTBFTO (eq. 6), " + world_name;
    chart.x_label = "MTBFTO by eq. 6 (s)";
    chart.y_label = "RMSD (m)";
    render::ChartSeries short_active{"t_a <= 2.5 s", {}, {}};
    render::ChartSeries long_active{"t_a <= 5 s", {}, {}};
    const Baseline baseline = baseline_of(plan.rows);
    for (const auto& row : plan.rows) {
      if (!row.paper) continue;
      const auto rmsd = spread(values_of(row, table1_columns()[0], baseline)).first;
      if (!rmsd) continue;
      auto& series = row.paper->t_a_max_s > 2.5 ? long_active : short_active;
      series.points.emplace_back(row.paper->paper_mtbfto_s, *rmsd);
      series.labels.push_back("case " + row.label);
    }
    for (const auto* series : {&short_active, &long_active}) {
      if (!series->points.empty()) chart.series.push_back(render::sorted_by_x(*series));
    }
    render::write_png(out / "rmsd_vs_mtbfto.png", render::plot_chart(chart));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: the table is written, but its images are not: %s\n", e.what());
  }
}

int table1(const Table1Options& options) {
  if (!options_valid(options)) return kExitBadInput;
  const std::string world_name = fs::path(options.world).stem().string();
  const fs::path out =
      options.out_dir.empty() ? fs::path("runs") / ("table1-" + world_name) : fs::path(options.out_dir);
  // Validate the world and every case's settings before starting anything.
  std::vector<std::string> common = options.overrides;
  common.insert(common.end(), {"mission.laps=" + std::to_string(options.laps), "fto.source=" + options.source,
                               "controller.avoider=" + options.avoider, "metrics.compare_with_fto_free=false"});
  if (!options.engine.empty()) common.push_back("physics.engine=" + options.engine);
  const sim::Scenario world = sim::scenario::load_scenario_file(options.world, common);
  const auto lock = lock_output_folder(out);
  if (!lock) return kExitBadInput;

  Table1Plan plan = plan_runs(options, common, out);
  const int parallel = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  run_jobs(plan.jobs, parallel, "table1 " + world_name, !options.quiet);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int failures = collect_summaries(plan);

  const Table1Text text = write_tables(plan.rows, world, options);
  const std::string header = table_header(plan, world, options, world_name, wall_s, parallel);
  if (world.output.render) draw_images(plan, world, world_name, out);
  sim::write_file_atomic(out / "table1.csv", text.csv);
  sim::write_file_atomic(out / "table1.md", header + text.md);
  if (!options.quiet) {
    std::fputs((header + text.md).c_str(), stdout);
    std::printf("\nwrote %s and %s\n", (out / "table1.md").string().c_str(), (out / "table1.csv").string().c_str());
  }
  return failures == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Command add_table1_command(CLI::App& app) {
  auto options = std::make_shared<Table1Options>();
  CLI::App* sub = app.add_subcommand("table1", "Reproduce the paper's Table 1 (8 cases) with adversary metrics");
  sub->add_option("--world", options->world, "scenario to run the cases on")->capture_default_str();
  sub->add_option("--out", options->out_dir, "output folder (default runs/table1-WORLD)");
  sub->add_option("--laps", options->laps, "laps per run")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--cases", options->cases, "cases to run, e.g. 1,5")->delimiter(',');
  sub->add_option("--source", options->source, "FTO source")
      ->check(CLI::IsMember({"cat_map", "cat_map_lattice", "mt19937", "keyed"}))
      ->capture_default_str();
  sub->add_option("--avoider", options->avoider, "avoider")->capture_default_str();
  sub->add_option("--engine", options->engine, "bullet or kinematic (default: the world's physics.engine)")
      ->check(CLI::IsMember({"bullet", "kinematic"}));
  sub->add_option("--repeat", options->repeat, "seeds per case (mean and spread)")->check(CLI::Range(1, 1000));
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_option("--set", options->overrides, "override a key in every run: key.path=value");
  sub->add_flag("--quiet,-q", options->quiet, "no progress bar, no table on stdout");
  return {sub, [options]() { return table1(*options); }};
}

}  // namespace protean::tools
