// protean strategies WORLD: every strategy at every intensity, R seeds each, on one world;
// each adversary's success against the lap-time overhead, its Pareto front, and the best
// strategy within a lap-time budget. The runs are a sweep (strategies_sweep.yaml in the
// folder), so the study resumes, shards and runs as a Slurm array like a sweep.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "controllers/plugins/plugin_registry.hpp"
#include "render/image.hpp"
#include "render/xy_chart.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/scenario/sweep_spec.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/report_text.hpp"
#include "tools/protean/strategy_study.hpp"
#include "tools/protean/study_sweep.hpp"
#include "tools/protean/sweep_runner.hpp"
#include "tools/protean/sweep_table.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct StrategiesOptions {
  std::string world;
  std::vector<std::string> strategies{
      "none", "fto", "additional_waypoints", "random_turnback", "speed_modulation", "heading_jitter"};
  std::vector<double> intensities{0.25, 0.5, 1.0, 1.5, 2.0};
  std::vector<std::string> points;  ///< "name:intensity" instead of the grid
  std::int64_t repeat = 20;
  std::int64_t laps = 40;
  std::string engine = "kinematic";
  int jobs = 0;
  std::string shard = "1/1";
  std::string out_dir;
  std::vector<std::string> sets;    ///< key.path=value for every run (e.g. fto.source=keyed)
  std::vector<std::string> report;  ///< study folders (one per shard) to report on, running nothing
  bool no_report = false;
  bool quiet = false;
};

/// The strategy values the study sweeps, as YAML flow maps.
std::vector<std::string> strategy_values(const StrategiesOptions& options, std::string& error) {
  std::set<std::string> known;
  for (const auto& [name, description] : controllers::plugin_registry().strategies()) known.insert(name);
  std::string choices;
  for (const auto& name : known) choices += (choices.empty() ? "" : ", ") + name;
  std::vector<std::pair<std::string, double>> chosen;
  if (!options.points.empty()) {
    for (const auto& point : options.points) {
      const auto colon = point.find(':');
      const std::string name = point.substr(0, colon);
      double intensity = 1.0;
      if (colon != std::string::npos) {
        try {
          std::size_t used = 0;
          intensity = std::stod(point.substr(colon + 1), &used);
          if (used != point.size() - colon - 1) throw std::invalid_argument("");
        } catch (const std::exception&) {
          error = "--points: expected name:intensity, found '" + point + "'";
          return {};
        }
      }
      chosen.emplace_back(name, intensity);
    }
  } else {
    for (const auto& name : options.strategies) {
      if (name == "none") {
        chosen.emplace_back(name, 0.0);
        continue;
      }
      for (const double intensity : options.intensities) chosen.emplace_back(name, intensity);
    }
  }
  bool has_none = false;
  std::vector<std::string> values;
  for (const auto& [name, intensity] : chosen) {
    if (!known.count(name)) {
      error = "unknown strategy '" + name + "': one of " + choices;
      return {};
    }
    if (intensity < 0.0 || intensity > 10.0) {
      error = "intensity " + number(intensity) + " of " + name + ": expected 0 to 10";
      return {};
    }
    has_none = has_none || name == "none";
    values.push_back(name == "none" ? "{name: none}" : "{name: " + name + ", intensity: " + number(intensity) + "}");
  }
  if (!has_none) values.insert(values.begin(), "{name: none}");  // the reference for every overhead
  return values;
}

std::string sweep_file_text(const StrategiesOptions& options, const std::vector<std::string>& values) {
  std::ostringstream yaml;
  yaml << "# Written by protean strategies: the study's runs as a sweep (resume it with the same command).\n"
       << "version: 1\n"
       << "scenario: " << YAML::Node(fs::absolute(options.world).lexically_normal().string()) << "\n"
       << "seeds: " << options.repeat << "\n"
       << "set:\n"
       << "  mission.laps: " << options.laps << "\n"
       << "  physics.engine: " << options.engine << "\n"
       << "  metrics.compare_with_fto_free: false\n";
  for (const auto& set : options.sets) {
    const auto eq = set.find('=');
    yaml << "  " << set.substr(0, eq) << ": " << (eq == std::string::npos ? "" : set.substr(eq + 1)) << "\n";
  }
  yaml << "parameters:\n"
       << "  strategy:\n";
  for (const auto& v : values) yaml << "    - " << v << "\n";
  return yaml.str();
}

/// Every finished run in the study folders (shards), each once.
std::vector<StudyRun> collect_runs(const std::vector<fs::path>& dirs, std::int64_t& laps, std::string& world,
                                   std::string& heading_info, std::string& error) {
  std::vector<StudyRun> runs;
  std::set<std::int64_t> seen;
  std::size_t expected = 0;
  std::optional<std::string> fingerprint;
  for (const auto& dir : dirs) {
    const auto read = study_spec(dir, "a strategies folder", error);
    if (!read) return {};
    const sim::scenario::SweepSpec& spec = *read;
    if (spec.parameters.size() != 1 || spec.parameters.front().key != "strategy") {
      error = dir.string() + " is a sweep, not a strategies study";
      return {};
    }
    if (fingerprint && *fingerprint != spec.fingerprint) {
      error = dir.string() + " is another study (fingerprint " + spec.fingerprint + ", not " + *fingerprint + ")";
      return {};
    }
    const bool first = !fingerprint;
    fingerprint = spec.fingerprint;
    std::string sets;
    for (const auto& f : spec.fixed) {
      if (!first) break;  // every shard's record is the same study
      if (f.yaml.rfind("mission.laps=", 0) == 0) {
        laps = std::stoll(f.yaml.substr(13));
      } else if (f.yaml.rfind("physics.engine=", 0) == 0) {
        heading_info = f.yaml.substr(15) + " engine";
      } else if (f.yaml.rfind("metrics.compare_with_fto_free=", 0) != 0) {
        sets += ", " + f.yaml;
      }
    }
    if (first) {
      heading_info += sets + ", " + std::to_string(spec.seeds) + " seeds";
      world = spec.scenario_file.stem().string();
    }
    const auto all = sim::scenario::expand_sweep(spec);
    expected = all.size();
    for (const auto& run : all) {
      if (seen.count(run.index)) continue;
      const auto summary = finished_summary(dir / "runs" / run.name());
      if (!summary) continue;
      seen.insert(run.index);
      const YAML::Node value = YAML::Load(run.values.front());
      runs.push_back(
          {value["name"].as<std::string>(), value["intensity"] ? value["intensity"].as<double>() : 1.0, *summary});
    }
  }
  if (runs.size() < expected) {
    // A shard still running, or one not named: a report on part of the study is no result.
    error = std::to_string(expected - runs.size()) + " of the study's " + std::to_string(expected) +
            " runs are not finished in these folders (name every shard's folder; run an unfinished one again)";
    return {};
  }
  return runs;
}

/// The budgets that matter are 10 % and 25 %: points far beyond would squeeze them.
constexpr double kMaxPlottedOverheadPct = 60.0;

void write_pareto_png(const std::vector<StudyPoint>& points, const fs::path& file, const std::string& title) {
  std::vector<render::Image> panels;
  for (const Adversary a : kAdversaries) {
    render::ChartSpec chart;
    chart.title = title + ": " + adversary_label(a);
    chart.x_label = "lap time overhead against strategy none (%; points up to " + number(kMaxPlottedOverheadPct) +
                    " %, the rest in strategies.md)";
    chart.y_label = a == Adversary::idleness ? "worst idleness / the fixed patrol's" : "adversary success";
    chart.width_px = 900;
    chart.height_px = 620;
    std::vector<std::string> order;
    for (const auto& p : points) {
      if (std::find(order.begin(), order.end(), p.strategy) == order.end()) order.push_back(p.strategy);
    }
    for (const auto& name : order) {
      render::ChartSeries series{name, {}, {}};
      for (const auto& p : points) {
        if (p.strategy != name || !p.overhead_pct || *p.overhead_pct > kMaxPlottedOverheadPct || !p.success.count(a))
          continue;
        series.points.emplace_back(*p.overhead_pct, p.success.at(a));
        series.labels.push_back(name == "none" ? "" : number(p.intensity));
      }
      chart.series.push_back(render::sorted_by_x(series));  // empty ones too: each strategy keeps its colour
    }
    render::ChartSeries front{"Pareto front", {}, {}};
    for (const auto& p : points) {
      if (p.on_front.count(a) && p.on_front.at(a) && *p.overhead_pct <= kMaxPlottedOverheadPct) {
        front.points.emplace_back(*p.overhead_pct, p.success.at(a));
        front.labels.push_back("");
      }
    }
    chart.series.push_back(render::sorted_by_x(front));
    if (!front.points.empty()) panels.push_back(render::plot_chart(chart));
  }
  render::write_png(file, render::tile_images(panels, 2));
}

int report(const std::vector<fs::path>& dirs, const fs::path& out, double wall_s, bool quiet) {
  std::int64_t laps = 0;
  std::string world, info, error;
  const auto runs = collect_runs(dirs, laps, world, info, error);
  if (!error.empty()) {
    std::fprintf(stderr, "protean: strategies: %s\n", error.c_str());
    return kExitBadInput;
  }
  std::vector<StudyPoint> points;
  try {
    points = study_points(runs, laps);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "protean: strategies: %s\n", e.what());
    return kExitBadInput;
  }
  std::ostringstream heading;
  heading << "# Strategies on " << world << "\n\n" << runs.size() << " runs of " << laps << " laps (" << info << ")";
  if (wall_s > 0.0) {
    heading << ", " << std::thread::hardware_concurrency() << " cores, " << number(std::round(wall_s)) << " s wall";
  }
  heading << ". Written by `protean strategies`.";
  return write_study_report(
      out, "strategies", strategies_csv(points), strategies_markdown(points, heading.str()), "pareto.png",
      [&](const fs::path& png) { write_pareto_png(points, png, world); }, quiet);
}

int strategies(const StrategiesOptions& options) {
  if (!options.report.empty()) {
    std::vector<fs::path> dirs(options.report.begin(), options.report.end());
    const fs::path out = options.out_dir.empty() ? dirs.front() : fs::path(options.out_dir);
    return report(dirs, out, 0.0, options.quiet);
  }
  if (options.world.empty()) {
    std::fprintf(stderr, "protean: strategies: name a world (a scenario file), or --report study folders\n");
    return kExitBadInput;
  }
  if (!study_engine_valid("strategies", options.engine)) return kExitBadInput;
  const auto claimed = [](const std::string& key) {
    return key == "mission.laps" || key == "physics.engine" || key == "metrics.compare_with_fto_free" ||
           key.rfind("strategy", 0) == 0;
  };
  if (!study_sets_valid("strategies", options.sets, claimed,
                        "--laps, --engine; the strategy section is swept: its settings come from the world file"))
    return kExitBadInput;
  std::string error;
  const auto values = strategy_values(options, error);
  if (!error.empty()) {
    std::fprintf(stderr, "protean: strategies: %s\n", error.c_str());
    return kExitBadInput;
  }
  const std::string stem = fs::path(options.world).stem().string();
  const fs::path out = options.out_dir.empty() ? fs::path("runs") / ("strategies-" + stem + "-" + options.engine)
                                               : fs::path(options.out_dir);
  StudySweep study{
      "strategies", out,           "strategies_sweep.yaml", sweep_file_text(options, values), {}, options.shard,
      options.jobs, options.quiet, options.no_report};
  return run_study_sweep(study, [&](double wall_s) { return report({out}, out, wall_s, options.quiet); });
}

}  // namespace

Command add_strategies_command(CLI::App& app) {
  auto options = std::make_shared<StrategiesOptions>();
  CLI::App* sub = app.add_subcommand(
      "strategies",
      "Every strategy at every intensity on one world: each adversary's success against the lap-time cost");
  sub->add_option("world", options->world, "scenario file (a world)");
  sub->add_option("--strategies", options->strategies, "strategies to run (none is always run: the reference)")
      ->delimiter(',');
  sub->add_option("--intensities", options->intensities, "intensities for every strategy but none")->delimiter(',');
  sub->add_option("--points", options->points, "name:intensity points instead of the grid (a spot-check)")
      ->delimiter(',');
  sub->add_option("--repeat", options->repeat, "seeds per point")->check(CLI::PositiveNumber);
  sub->add_option("--laps", options->laps, "laps per run")->check(CLI::PositiveNumber);
  sub->add_option("--engine", options->engine, "kinematic or bullet");
  sub->add_option("--set", options->sets,
                  "key.path=value for every run (e.g. fto.source=keyed); not the keys the study sets itself");
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_option("--shard", options->shard, "run only share k of N: k/N (then --report the shard folders)");
  sub->add_option("--out", options->out_dir,
                  "study folder (default runs/strategies-<world>-<engine>); run again to resume");
  sub->add_option("--report", options->report,
                  "write the report from these study folders (one per shard), running nothing")
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--no-report", options->no_report, "run only (a shard of a cluster job)");
  sub->add_flag("--quiet", options->quiet, "no progress and no report");
  return {sub, [options]() { return strategies(*options); }};
}

}  // namespace protean::tools
