// protean compare SCENARIO... --avoiders A,B: every scenario with every avoider, in
// parallel runs, and one table of how each ended (status, simulated time, path length,
// collisions). For trap worlds, avoider studies, or a user's own set of worlds.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/plugins/plugin_registry.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/job_pool.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/plugin_options.hpp"
#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> avoiders{"tangent_bug", "bug0", "bug2"};
  std::string out_dir = "runs/compare";
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  int jobs = 0;
  bool quiet = false;
};

struct Cell {
  std::string scenario_name;
  std::string avoider;
  fs::path dir;
  int job = -1;
};

/// "completed · 52.9 s · 14.1 m", or the status in bold when the run ended early.
std::string describe(const nlohmann::json& summary) {
  const std::string status = summary.value("status", "?");
  std::string text = (status == "completed" ? status : "**" + status + "**") + " · " +
                     fixed(summary.value("sim_time_s", 0.0), 1) + " s · " +
                     fixed(summary.value("path_length_m", 0.0), 1) + " m";
  const auto collisions = summary.value("collisions", std::int64_t{0});
  if (collisions > 0) text += " · " + std::to_string(collisions) + (collisions == 1 ? " collision" : " collisions");
  return text;
}

std::string csv_text(std::string text) {
  for (char& c : text) {
    if (c == ',' || c == '\n') c = ';';
  }
  return text;
}

int compare(const CompareOptions& options) {
  const ClaimedKey avoider_key{"controller.avoider", "use --avoiders"};
  if (!overrides_free_of("compare", options.overrides, {&avoider_key, 1})) return kExitBadInput;
  if (!load_plugins(options.plugins)) return kExitBadInput;
  const auto& registry = controllers::plugin_registry();
  for (const auto& avoider : options.avoiders) {
    bool known = false;
    for (const auto& [name, description] : registry.avoiders()) known = known || name == avoider;
    if (!known) {
      std::fprintf(stderr, "protean: --avoiders: expected avoider names among %s, found '%s'\n",
                   registry.avoider_names().c_str(), avoider.c_str());
      return kExitBadInput;
    }
  }
  // Every run is checked before any starts.
  std::vector<Cell> cells;
  std::vector<std::string> names;
  std::map<std::string, int> stems;  // a folder per scenario file, numbered only if two share a name
  for (const auto& file : options.scenarios) {
    const std::string stem = fs::path(file).stem().string();
    const int seen = stems[stem]++;
    const std::string folder = seen == 0 ? stem : stem + "-" + std::to_string(seen + 1);
    for (const auto& avoider : options.avoiders) {
      std::vector<std::string> sets = options.overrides;
      sets.push_back("controller.avoider=" + avoider);
      const sim::Scenario scenario = sim::scenario::load_scenario_file(file, sets);
      if (avoider == options.avoiders.front()) names.push_back(scenario.name);
      cells.push_back({scenario.name, avoider, fs::path(options.out_dir) / folder / avoider});
    }
  }
  const auto lock = lock_output_folder(options.out_dir);
  if (!lock) return kExitBadInput;
  std::error_code ec;

  std::vector<Job> jobs;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    Cell& cell = cells[i];
    const std::string& file = options.scenarios[i / options.avoiders.size()];
    Job job;
    // The command owns its folder (locked): a run of an earlier compare there is replaced.
    job.arguments = {"run",
                     file,
                     "--quiet",
                     "--overwrite",
                     "--out",
                     cell.dir.string(),
                     "--progress-file",
                     cell.dir.string() + ".progress",
                     "--set",
                     "controller.avoider=" + cell.avoider};
    for (const auto& s : options.overrides) job.arguments.insert(job.arguments.end(), {"--set", s});
    for (const auto& p : options.plugins) job.arguments.insert(job.arguments.end(), {"--plugin", p});
    job.progress_file = cell.dir.string() + ".progress";
    job.log_file = cell.dir.string() + ".log";
    fs::create_directories(cell.dir.parent_path(), ec);
    cell.job = static_cast<int>(jobs.size());
    jobs.push_back(job);
  }
  const int parallel = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  run_jobs(jobs, parallel, "compare", !options.quiet);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (jobs_were_interrupted()) {
    std::fprintf(stderr, "protean: compare interrupted; the finished runs are in %s\n", options.out_dir.c_str());
    return kExitRunFailed;
  }

  std::ostringstream md;
  std::ostringstream csv;
  csv << "scenario,avoider,status,sim_time_s,path_length_m,laps_completed,collisions,message,run\n";
  md << "| scenario |";
  for (const auto& a : options.avoiders) md << " " << a << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < options.avoiders.size(); ++i) md << "---|";
  md << "\n";
  int missing = 0;
  for (std::size_t s = 0; s < options.scenarios.size(); ++s) {
    md << "| " << names[s] << " |";
    for (std::size_t a = 0; a < options.avoiders.size(); ++a) {
      const Cell& cell = cells[s * options.avoiders.size() + a];
      fs::remove(jobs[static_cast<std::size_t>(cell.job)].progress_file, ec);
      std::ifstream in(cell.dir / "summary.json");
      if (!in) {
        ++missing;
        md << " no result (see " << jobs[static_cast<std::size_t>(cell.job)].log_file << ") |";
        continue;
      }
      const auto summary = nlohmann::json::parse(in);
      md << " " << describe(summary) << " |";
      csv << csv_text(names[s]) << "," << cell.avoider << "," << summary.value("status", "") << ","
          << summary.value("sim_time_s", 0.0) << "," << summary.value("path_length_m", 0.0) << ","
          << summary.value("laps_completed", std::int64_t{0}) << "," << summary.value("collisions", std::int64_t{0})
          << "," << csv_text(summary.value("message", "")) << "," << cell.dir.string() << "\n";
    }
    md << "\n";
  }
  std::ostringstream header;
  header << "# " << options.scenarios.size() << " scenarios x " << options.avoiders.size() << " avoiders\n\n"
         << "Each cell: how the run ended, the simulated time, the path driven, and collisions if any; " << cells.size()
         << " runs in " << fixed(wall_s, 1) << " s wall on " << parallel << " parallel jobs. "
         << "Each run folder holds its trajectory.png.\n\n";
  sim::write_file_atomic(fs::path(options.out_dir) / "compare.md", header.str() + md.str());
  sim::write_file_atomic(fs::path(options.out_dir) / "compare.csv", csv.str());
  if (!options.quiet) {
    std::fputs((header.str() + md.str()).c_str(), stdout);
    std::printf("\nwrote %s and %s\n", (fs::path(options.out_dir) / "compare.md").string().c_str(),
                (fs::path(options.out_dir) / "compare.csv").string().c_str());
  }
  // Runs that ended early are results here (a trap may defeat an avoider); only runs
  // without a result are failures of the command.
  return missing == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand("compare", "Run every scenario with every avoider and tabulate how each ended");
  sub->add_option("scenarios", options->scenarios, "scenario YAML files")->required();
  sub->add_option("--avoiders", options->avoiders, "avoiders to compare, e.g. tangent_bug,bug2")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--out", options->out_dir, "output folder")->capture_default_str();
  sub->add_option("--set", options->overrides, "override a key in every run: key.path=value");
  sub->add_option("--plugin", options->plugins, "load avoiders from a shared library (repeatable)");
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--quiet,-q", options->quiet, "no progress bar, no table on stdout");
  return {sub, [options]() { return compare(*options); }};
}

}  // namespace protean::tools
