// protean sensitivity SCENARIO --seed-errors 1e-3,1e-6,...: twin runs of a cat-map
// scenario whose seeds differ by epsilon in x, beside a twin with epsilon = 0, and when
// each pair parts (sim/metrics/twin_divergence.hpp): the first FTO whose times differ by
// more than a control tick, and the time the paths are more than the hit radius apart,
// against the cat map's Lyapunov exponent. The epsilon = 0 twin must be identical.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "render/image.hpp"
#include "render/xy_chart.hpp"
#include "sim/metrics/twin_divergence.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/number_format.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/job_pool.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct SensitivityOptions {
  std::string scenario;
  std::vector<double> seed_errors{1e-3, 1e-6, 1e-9, 1e-12};
  int laps = 10;
  std::string out_dir;
  std::vector<std::string> overrides;
  int jobs = 0;
  bool quiet = false;
};

std::string exact(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The named columns of a CSV file with a header row, as numbers (rows with fewer cells
/// are skipped).
std::vector<std::vector<double>> csv_columns(const fs::path& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<double>> columns(names.size());
  if (!std::getline(in, line)) return columns;
  std::vector<int> index(names.size(), -1);
  {
    std::stringstream header(line);
    int i = 0;
    for (std::string cell; std::getline(header, cell, ','); ++i) {
      for (std::size_t n = 0; n < names.size(); ++n) {
        if (cell == names[n]) index[n] = i;
      }
    }
  }
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    bool complete = true;
    for (const int i : index) complete = complete && i >= 0 && static_cast<std::size_t>(i) < cells.size();
    if (!complete) continue;
    for (std::size_t n = 0; n < names.size(); ++n)
      columns[n].push_back(std::stod(cells[static_cast<std::size_t>(index[n])]));
  }
  return columns;
}

struct RunFiles {
  std::vector<double> times_s;
  std::vector<Eigen::Vector2d> positions_m;
  std::vector<sim::metrics::DrawnFto> ftos;
};

RunFiles read_run(const fs::path& dir) {
  RunFiles run;
  const auto trajectory = csv_columns(dir / "trajectory.csv", {"t_s", "x_m", "y_m"});
  run.times_s = trajectory[0];
  for (std::size_t i = 0; i < trajectory[0].size(); ++i)
    run.positions_m.emplace_back(trajectory[1][i], trajectory[2][i]);
  const auto ftos = csv_columns(dir / "ftos.csv", {"t_s", "t_a", "placed_s"});
  for (std::size_t i = 0; i < ftos[0].size(); ++i) run.ftos.push_back({ftos[0][i], ftos[1][i], ftos[2][i]});
  return run;
}

int sensitivity(const SensitivityOptions& options) {
  const std::vector<ClaimedKey> claimed{{"fto.seed_xy", "the twins set it from the scenario's own seed"},
                                        {"mission.laps", "use --laps"},
                                        {"metrics.compare_with_fto_free", "the twins have no FTO-free run"}};
  if (!overrides_free_of("sensitivity", options.overrides, claimed)) return kExitBadInput;
  std::vector<std::string> common = options.overrides;
  common.insert(common.end(), {"mission.laps=" + std::to_string(options.laps), "metrics.compare_with_fto_free=false"});
  const sim::Scenario scenario = sim::scenario::load_scenario_file(options.scenario, common);
  using controllers::FtoSourceKind;
  if (!scenario.fto.enabled ||
      (scenario.fto.source != FtoSourceKind::cat_map && scenario.fto.source != FtoSourceKind::cat_map_lattice)) {
    std::fprintf(stderr,
                 "protean: sensitivity perturbs the cat map's seed: the scenario needs fto.enabled true and fto.source "
                 "cat_map or cat_map_lattice\n");
    return kExitBadInput;
  }
  const Eigen::Vector2d seed = scenario.fto.seed_xy;
  for (const double e : options.seed_errors) {
    if (!(std::isfinite(e) && e > 0.0 && seed.x() + e < 1.0)) {
      std::fprintf(stderr, "protean: --seed-errors: expected values in (0, %s) (the seed's x is %s), found %s\n",
                   exact(1.0 - seed.x()).c_str(), exact(seed.x()).c_str(), exact(e).c_str());
      return kExitBadInput;
    }
  }
  // Every twin's scenario is checked (a perturbed seed may sit on a short orbit).
  std::vector<double> errors{0.0};
  errors.insert(errors.end(), options.seed_errors.begin(), options.seed_errors.end());
  auto seed_set = [&](double e) { return "fto.seed_xy=[" + exact(seed.x() + e) + ", " + exact(seed.y()) + "]"; };
  for (const double e : errors) {
    std::vector<std::string> sets = common;
    sets.push_back(seed_set(e));
    try {
      sim::scenario::load_scenario_file(options.scenario, sets);
    } catch (const sim::ScenarioError& error) {
      std::fprintf(stderr, "protean: the twin with seed error %s: %s\n", exact(e).c_str(), error.what());
      return kExitBadInput;
    }
  }
  const fs::path out = options.out_dir.empty()
                           ? fs::path("runs") / ("sensitivity-" + fs::path(options.scenario).stem().string())
                           : fs::path(options.out_dir);
  const auto lock = lock_output_folder(out);
  if (!lock) return kExitBadInput;

  std::vector<Job> jobs;
  std::vector<fs::path> dirs;
  auto add_job = [&](const std::string& name, double e) {
    const fs::path dir = out / name;
    Job job;
    job.arguments = {"run",         options.scenario,  "--quiet",
                     "--no-render", "--overwrite",     "--out",
                     dir.string(),  "--progress-file", (out / (name + ".progress")).string()};
    for (const auto& s : common) job.arguments.insert(job.arguments.end(), {"--set", s});
    job.arguments.insert(job.arguments.end(), {"--set", seed_set(e)});
    job.progress_file = (out / (name + ".progress")).string();
    job.log_file = (out / (name + ".log")).string();
    jobs.push_back(job);
    dirs.push_back(dir);
  };
  add_job("base", 0.0);
  for (std::size_t i = 0; i < errors.size(); ++i) add_job("twin-" + std::to_string(i), errors[i]);
  const int parallel = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  run_jobs(jobs, parallel, "sensitivity", !options.quiet);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  for (const auto& job : jobs) fs::remove(job.progress_file, ec);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (jobs[i].exit_status != 0 || !fs::exists(dirs[i] / "trajectory.csv")) {
      std::fprintf(stderr, "protean: run %s ended with status %d (see %s)\n", dirs[i].string().c_str(),
                   jobs[i].exit_status, jobs[i].log_file.c_str());
      return kExitRunFailed;
    }
  }

  const RunFiles base = read_run(dirs[0]);
  const double tick_s = 1.0 / static_cast<double>(scenario.controller.rate_hz);
  const double delta = tick_s / (scenario.fto.t_s_range_s.y() - scenario.fto.t_s_range_s.x());
  const double separation_m = scenario.metrics.hit_radius_m;
  const double per_decade = std::log(10.0) / std::log(sim::metrics::kCatMapStretch);
  std::ostringstream csv, md;
  csv << "seed_error,identical,first_fto_differs,first_fto_diverged,ftos_predicted,separated_s,ftos_before_separation,"
         "run\n";
  md << "| seed error | identical to the base | first FTO that differs | first FTO off by more than a tick | "
        "predicted | twins part by the hit radius at (s) | FTOs by then |\n|---|---|---|---|---|---|---|\n";
  render::ChartSeries measured{"first FTO off by a tick", {}, {}};
  render::ChartSeries parted{"FTOs before the paths part by the hit radius", {}, {}};
  render::ChartSeries predicted{"ln(delta / epsilon) / ln 2.618", {}, {}};
  bool zero_identical = false;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int fitted = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const fs::path& dir = dirs[i + 1];
    const bool identical = file_text(dir / "trajectory.csv") == file_text(dirs[0] / "trajectory.csv") &&
                           file_text(dir / "ftos.csv") == file_text(dirs[0] / "ftos.csv");
    if (errors[i] == 0.0) zero_identical = identical;
    const RunFiles twin = read_run(dir);
    const auto d = sim::metrics::twin_divergence(base.times_s, base.positions_m, twin.positions_m, base.ftos, twin.ftos,
                                                 separation_m, tick_s);
    const std::optional<double> expected =
        errors[i] > 0.0 ? std::optional(sim::metrics::ftos_until_divergence(errors[i], delta)) : std::nullopt;
    auto text = [](const auto& v) { return v ? std::to_string(*v) : std::string(); };
    csv << exact(errors[i]) << "," << (identical ? 1 : 0) << "," << text(d.first_fto_differs) << ","
        << text(d.first_fto_diverged) << "," << (expected ? fixed(*expected, 2) : "") << ","
        << (d.separated_s ? fixed(*d.separated_s, 2) : "") << "," << text(d.ftos_before_separation) << ","
        << dir.string() << "\n";
    md << "| " << (errors[i] == 0.0 ? "0" : sim::format_number(errors[i])) << " | " << (identical ? "yes" : "**no**")
       << " | " << (d.first_fto_differs ? std::to_string(*d.first_fto_differs) : "none") << " | "
       << (d.first_fto_diverged ? std::to_string(*d.first_fto_diverged) : "none") << " | "
       << (expected ? fixed(*expected, 1) : "") << " | " << (d.separated_s ? fixed(*d.separated_s, 1) : "never")
       << " | " << (d.ftos_before_separation ? std::to_string(*d.ftos_before_separation) : "") << " |\n";
    if (errors[i] > 0.0) {
      const double decades = -std::log10(errors[i]);
      predicted.points.emplace_back(decades, *expected);
      if (d.first_fto_diverged) {
        measured.points.emplace_back(decades, static_cast<double>(*d.first_fto_diverged));
        sx += decades;
        sy += static_cast<double>(*d.first_fto_diverged);
        sxx += decades * decades;
        sxy += decades * static_cast<double>(*d.first_fto_diverged);
        ++fitted;
      }
      if (d.ftos_before_separation) parted.points.emplace_back(decades, static_cast<double>(*d.ftos_before_separation));
    }
  }
  std::ostringstream header;
  header << "# Seed sensitivity of " << scenario.name << "\n\n"
         << "Twin runs of " << options.laps << " laps whose cat-map seed differs from (" << exact(seed.x()) << ", "
         << exact(seed.y()) << ") by epsilon in x, beside a twin with epsilon = 0; " << jobs.size() << " runs in "
         << fixed(wall_s, 1) << " s wall on " << parallel
         << " parallel jobs. Predicted: the FTOs an error epsilon takes "
         << "to grow past one control tick of t_s (delta = " << sim::format_number(tick_s) << " s / "
         << sim::format_number(scenario.fto.t_s_range_s.y() - scenario.fto.t_s_range_s.x())
         << " s) at the cat map's Lyapunov exponent ln 2.618 = 0.962 per FTO, " << fixed(per_decade, 2)
         << " FTOs more per decade of epsilon (docs/metrics.md).\n\n";
  std::ostringstream footer;
  if (fitted >= 2) {
    const double slope = (fitted * sxy - sx * sy) / (fitted * sxx - sx * sx);
    footer << "\nMeasured: " << fixed(slope, 2) << " FTOs more per decade of epsilon (least squares over " << fitted
           << " twins), against " << fixed(per_decade, 2) << " predicted.\n";
  }
  footer << "\nThe twin with epsilon = 0 is "
         << (zero_identical ? "identical to the base run, file for file."
                            : "**not identical** to the base run: the run is not deterministic.")
         << "\n";
  render::ChartSpec chart;
  chart.title = "Seed sensitivity: FTOs until twins part, " + scenario.name;
  chart.x_label = "decades of seed error, -log10(epsilon)";
  chart.y_label = "FTOs";
  for (auto* series : {&measured, &parted, &predicted}) {
    if (!series->points.empty()) chart.series.push_back(*series);
  }
  try {
    render::write_png(out / "sensitivity.png", render::plot_chart(chart));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: the table is written, but its plot is not: %s\n", e.what());
  }
  sim::write_file_atomic(out / "sensitivity.csv", csv.str());
  sim::write_file_atomic(out / "sensitivity.md", header.str() + md.str() + footer.str());
  if (!options.quiet) {
    std::fputs((header.str() + md.str() + footer.str()).c_str(), stdout);
    std::printf("\nwrote %s, %s and %s\n", (out / "sensitivity.md").string().c_str(),
                (out / "sensitivity.csv").string().c_str(), (out / "sensitivity.png").string().c_str());
  }
  if (!zero_identical) {
    std::fprintf(stderr, "protean: the twin with seed error 0 differs from the base run\n");
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_sensitivity_command(CLI::App& app) {
  auto options = std::make_shared<SensitivityOptions>();
  CLI::App* sub =
      app.add_subcommand("sensitivity", "Twin runs whose cat-map seeds differ by epsilon: when their paths part");
  sub->add_option("scenario", options->scenario, "scenario YAML file (fto.source cat_map or cat_map_lattice)")
      ->required();
  sub->add_option("--seed-errors", options->seed_errors, "seed errors epsilon added to the seed's x, e.g. 1e-3,1e-6")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--laps", options->laps, "laps per run")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--out", options->out_dir, "output folder (default runs/sensitivity-NAME)");
  sub->add_option("--set", options->overrides, "override a key in every run: key.path=value");
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--quiet,-q", options->quiet, "no progress bar, no table on stdout");
  return {sub, [options]() { return sensitivity(*options); }};
}

}  // namespace protean::tools
