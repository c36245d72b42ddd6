// protean team WORLD: every team size and team strategy, with and without FTOs, R seeds
// each, on one world (kinematic, or Bullet for a spot-check): what each team leaves an intruder (team.json's figures)
// against its lap-time cost, and whether the paper's FTO method reaches the detection of
// Agmon's optimal turn-back team (tools/protean/team_study.hpp). The runs are a sweep
// (team_sweep.yaml in the folder), each a team's run (`run --team`), so the study resumes,
// shards and runs as a Slurm array like a sweep.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "render/image.hpp"
#include "render/xy_chart.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/scenario/sweep_spec.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/report_text.hpp"
#include "tools/protean/study_sweep.hpp"
#include "tools/protean/sweep_table.hpp"
#include "tools/protean/team_study.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct TeamOptions {
  std::string world;
  std::vector<std::int64_t> sizes{1, 2, 3, 4, 6};
  std::vector<std::string> strategies{"cyclic", "spacing", "agmon", "partition"};
  std::vector<double> intruder_s{30.0, 60.0, 120.0};
  std::int64_t repeat = 20;
  std::int64_t laps = 10;
  std::string engine = "kinematic";
  int jobs = 0;
  std::string shard = "1/1";
  std::string out_dir;
  std::vector<std::string> sets;
  std::vector<std::string> report;
  bool no_report = false;
  bool quiet = false;
};

std::string sweep_file_text(const TeamOptions& o) {
  std::ostringstream yaml;
  yaml << "# Written by protean team: the study's runs as a sweep (resume it with the same command).\n"
       << "version: 1\n"
       << "scenario: " << YAML::Node(fs::absolute(o.world).lexically_normal().string()) << "\n"
       << "seeds: " << o.repeat << "\n"
       << "set:\n"
       << "  mission.laps: " << o.laps << "\n"
       << "  physics.engine: " << o.engine << "\n"
       << "  team.intruder_s: [";
  for (std::size_t i = 0; i < o.intruder_s.size(); ++i) yaml << (i ? ", " : "") << number(o.intruder_s[i]);
  // agmon's p* is for the first intruder.
  yaml << "]\n  team.agmon_intruder_s: " << number(o.intruder_s.front()) << "\n";
  for (const auto& set : o.sets) {
    const auto eq = set.find('=');
    yaml << "  " << set.substr(0, eq) << ": " << (eq == std::string::npos ? "" : set.substr(eq + 1)) << "\n";
  }
  yaml << "parameters:\n  team.size: [";
  for (std::size_t i = 0; i < o.sizes.size(); ++i) yaml << (i ? ", " : "") << o.sizes[i];
  yaml << "]\n  team.strategy: [";
  for (std::size_t i = 0; i < o.strategies.size(); ++i) yaml << (i ? ", " : "") << o.strategies[i];
  yaml << "]\n  fto.enabled: [false, true]\n";
  return yaml.str();
}

/// Every finished run in the study folders (shards), each once; `error` says what is missing.
std::vector<TeamStudyRun> collect_runs(const std::vector<fs::path>& dirs, std::string& world, std::string& engine,
                                       std::string& info, std::string& error) {
  std::vector<TeamStudyRun> runs;
  std::set<std::int64_t> seen;
  std::size_t expected = 0;
  std::optional<std::string> fingerprint;
  for (const auto& dir : dirs) {
    const auto read = study_spec(dir, "a team study folder", error);
    if (!read) return {};
    const sim::scenario::SweepSpec& spec = *read;
    if (spec.parameters.size() != 3 || spec.parameters[0].key != "team.size" ||
        spec.parameters[1].key != "team.strategy" || spec.parameters[2].key != "fto.enabled") {
      error = dir.string() + " is a sweep, not a team study";
      return {};
    }
    if (fingerprint && *fingerprint != spec.fingerprint) {
      error = dir.string() + " is another study (fingerprint " + spec.fingerprint + ", not " + *fingerprint + ")";
      return {};
    }
    if (!fingerprint) {
      world = spec.scenario_file.stem().string();
      for (const auto& f : spec.fixed) {
        if (f.yaml.rfind("physics.engine=", 0) == 0) {
          engine = f.yaml.substr(std::string("physics.engine=").size());
        } else {
          info += (info.empty() ? "" : ", ") + f.yaml;
        }
      }
      info += ", " + std::to_string(spec.seeds) + " seeds";
    }
    fingerprint = spec.fingerprint;
    const auto all = sim::scenario::expand_sweep(spec);
    expected = all.size();
    for (const auto& run : all) {
      if (seen.count(run.index)) continue;
      const auto team = finished_summary(dir / "runs" / run.name());
      if (!team || !team->contains("metrics")) continue;
      seen.insert(run.index);
      runs.push_back({YAML::Load(run.values[0]).as<int>(), YAML::Load(run.values[1]).as<std::string>(),
                      YAML::Load(run.values[2]).as<bool>(), *team});
    }
  }
  if (runs.size() < expected) {
    error = std::to_string(expected - runs.size()) + " of the study's " + std::to_string(expected) +
            " runs are not finished in these folders (name every shard's folder; run an unfinished one again)";
    return {};
  }
  return runs;
}

/// PPD (full knowledge and random start, the first intruder) and worst idleness against N,
/// one line per strategy with and without FTOs; and agmon's measured weakest against the model.
void write_charts(const std::vector<TeamPoint>& points, const fs::path& file, const std::string& world) {
  std::vector<std::string> labels;
  for (const auto& p : points) {
    if (std::find(labels.begin(), labels.end(), p.label()) == labels.end()) labels.push_back(p.label());
  }
  const auto chart_of = [&](const std::string& title, const std::string& y_label, auto value_of) {
    render::ChartSpec chart;
    chart.title = world + ": " + title;
    chart.x_label = "robots in the team";
    chart.y_label = y_label;
    chart.width_px = 900;
    chart.height_px = 620;
    for (const auto& label : labels) {
      render::ChartSeries series{label, {}, {}};
      for (const auto& p : points) {
        if (p.label() != label) continue;
        if (const auto v = value_of(p)) series.points.emplace_back(p.size, *v);
      }
      chart.series.push_back(render::sorted_by_x(series));
    }
    return render::plot_chart(chart);
  };
  const std::string t = points.empty() || points.front().intruder_s.empty()
                            ? std::string()
                            : " (T = " + number(points.front().intruder_s.front()) + " s)";
  std::vector<render::Image> panels;
  panels.push_back(chart_of("full-knowledge PPD" + t, "PPD, weakest section", [](const TeamPoint& p) {
    return detection(p, TeamAdversary::full_knowledge_intruder, 0);
  }));
  panels.push_back(chart_of("random-start PPD" + t, "PPD, weakest section",
                            [](const TeamPoint& p) { return detection(p, TeamAdversary::random_intruder, 0); }));
  panels.push_back(chart_of("worst idleness", "s", [](const TeamPoint& p) { return p.idleness_worst_s; }));
  render::ChartSpec agmon;
  agmon.title = world + ": agmon team against Agmon's model" + t;
  agmon.x_label = "robots in the team";
  agmon.y_label = "weakest-moment PPD";
  agmon.width_px = 900;
  agmon.height_px = 620;
  for (const bool fto : {false, true}) {
    render::ChartSeries measured{fto ? "measured, with FTOs" : "measured, FTO-free", {}, {}};
    for (const auto& p : points) {
      if (p.strategy == "agmon" && p.fto == fto && p.agmon_weakest_measured)
        measured.points.emplace_back(p.size, *p.agmon_weakest_measured);
    }
    agmon.series.push_back(render::sorted_by_x(measured));
  }
  render::ChartSeries model{"the model's min PPD", {}, {}};
  for (const auto& p : points) {
    if (p.strategy == "agmon" && !p.fto && p.agmon_min_model) model.points.emplace_back(p.size, *p.agmon_min_model);
  }
  agmon.series.push_back(render::sorted_by_x(model));
  panels.push_back(render::plot_chart(agmon));
  render::write_png(file, render::tile_images(panels, 2));
}

int report(const std::vector<fs::path>& dirs, const fs::path& out, double wall_s, bool quiet) {
  std::string world, engine = "kinematic", info, error;
  const auto runs = collect_runs(dirs, world, engine, info, error);
  if (!error.empty()) {
    std::fprintf(stderr, "protean: team: %s\n", error.c_str());
    return kExitBadInput;
  }
  const auto points = team_points(runs);
  std::ostringstream heading;
  heading << "# Teams on " << world << "\n\n" << runs.size() << " team runs, " << engine << " engine (" << info << ")";
  if (wall_s > 0.0) {
    heading << ", " << std::thread::hardware_concurrency() << " cores, " << number(std::round(wall_s)) << " s wall";
  }
  heading << ". Written by `protean team`; the figures are defined in docs/metrics.md, \"The team study\".\n\n"
          << "![PPD, idleness and the agmon team against the model, against N](team.png)";
  return write_study_report(
      out, "team", team_csv(points), team_markdown(points, heading.str()), "team.png",
      [&](const fs::path& png) { write_charts(points, png, world); }, quiet);
}

int team(const TeamOptions& options) {
  if (!options.report.empty()) {
    std::vector<fs::path> dirs(options.report.begin(), options.report.end());
    return report(dirs, options.out_dir.empty() ? dirs.front() : fs::path(options.out_dir), 0.0, options.quiet);
  }
  if (options.world.empty()) {
    std::fprintf(stderr, "protean: team: name a world (a scenario file), or --report study folders\n");
    return kExitBadInput;
  }
  for (const auto& s : options.strategies) {
    if (std::find(controllers::kTeamStrategies.begin(), controllers::kTeamStrategies.end(), s) ==
        controllers::kTeamStrategies.end()) {
      std::fprintf(stderr, "protean: team: --strategies: expected cyclic, spacing, agmon or partition, found '%s'\n",
                   s.c_str());
      return kExitBadInput;
    }
  }
  if (!study_engine_valid("team", options.engine)) return kExitBadInput;
  for (const auto n : options.sizes) {
    if (n < 1 || n > 32) {
      std::fprintf(stderr, "protean: team: --sizes: expected 1 to 32 robots, found %lld\n", static_cast<long long>(n));
      return kExitBadInput;
    }
  }
  const auto claimed = [](const std::string& key) {
    return key == "mission.laps" || key == "physics.engine" || key == "team.size" || key == "team.strategy" ||
           key == "fto.enabled" || key == "team.intruder_s" || key == "team.agmon_intruder_s";
  };
  if (!study_sets_valid("team", options.sets, claimed, "--laps, --engine, --sizes, --strategies, --intruder-s"))
    return kExitBadInput;
  const fs::path out = options.out_dir.empty() ? fs::path("runs") / ("team-" + fs::path(options.world).stem().string())
                                               : fs::path(options.out_dir);
  StudySweep study{"team",        out,          "team_sweep.yaml", sweep_file_text(options), {"--team"},
                   options.shard, options.jobs, options.quiet,     options.no_report};
  return run_study_sweep(study, [&](double wall_s) { return report({out}, out, wall_s, options.quiet); });
}

}  // namespace

Command add_team_command(CLI::App& app) {
  auto options = std::make_shared<TeamOptions>();
  CLI::App* sub = app.add_subcommand(
      "team", "Team sizes x team strategies, with and without FTOs, on one world: detection against lap-time cost");
  sub->add_option("world", options->world, "scenario file (a world with a closed-loop mission)");
  sub->add_option("--sizes", options->sizes, "team sizes, e.g. 1,2,3,4,6")->delimiter(',');
  sub->add_option("--strategies", options->strategies, "team strategies: cyclic, spacing, agmon, partition")
      ->delimiter(',');
  sub->add_option("--intruder-s", options->intruder_s, "the intruders' times T (s); agmon's p* is for the first")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  sub->add_option("--repeat", options->repeat, "seeds per point")->check(CLI::PositiveNumber);
  sub->add_option("--laps", options->laps, "laps per robot")->check(CLI::PositiveNumber);
  sub->add_option("--engine", options->engine, "kinematic (the default) or bullet (a spot-check: fewer seeds)");
  sub->add_option("--set", options->sets, "key.path=value for every run; not the keys the study sets itself");
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_option("--shard", options->shard, "run only share k of N: k/N (then --report the shard folders)");
  sub->add_option("--out", options->out_dir, "study folder (default runs/team-<world>); run again to resume");
  sub->add_option("--report", options->report,
                  "write the report from these study folders (one per shard), running nothing")
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--no-report", options->no_report, "run only (a shard of a cluster job)");
  sub->add_flag("--quiet", options->quiet, "no progress and no report");
  return {sub, [options]() { return team(*options); }};
}

}  // namespace protean::tools
