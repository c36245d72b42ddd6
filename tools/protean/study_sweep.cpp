#include "tools/protean/study_sweep.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/run/atomic_file.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/sweep_runner.hpp"
#include "tools/protean/sweep_table.hpp"

namespace protean::tools {

namespace fs = std::filesystem;

std::optional<sim::scenario::SweepSpec> study_spec(const fs::path& dir, const std::string& what, std::string& error) {
  std::ifstream in(dir / "sweep.json");
  if (!in) {
    error = dir.string() + ": no sweep.json (not " + what + ")";
    return std::nullopt;
  }
  try {
    return spec_from_record(nlohmann::ordered_json::parse(in));
  } catch (const std::exception& e) {
    error = dir.string() + "/sweep.json: " + e.what();
    return std::nullopt;
  }
}

bool study_engine_valid(const std::string& command, const std::string& engine) {
  if (engine == "kinematic" || engine == "bullet") return true;
  std::fprintf(stderr, "protean: %s: --engine: expected kinematic or bullet, found '%s'\n", command.c_str(),
               engine.c_str());
  return false;
}

bool study_sets_valid(const std::string& command, const std::vector<std::string>& sets,
                      const std::function<bool(const std::string& key)>& claimed, const std::string& why) {
  for (const auto& set : sets) {
    const auto eq = set.find('=');
    const std::string key = set.substr(0, eq);
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr, "protean: %s: --set: expected key.path=value, found '%s'\n", command.c_str(), set.c_str());
      return false;
    }
    if (claimed(key)) {
      std::fprintf(stderr, "protean: %s: --set %s: the study sets it (%s)\n", command.c_str(), key.c_str(),
                   why.c_str());
      return false;
    }
  }
  return true;
}

int write_study_report(const fs::path& out, const std::string& name, const std::string& csv,
                       const std::string& markdown, const std::string& image,
                       const std::function<void(const fs::path&)>& draw, bool quiet) {
  try {
    fs::create_directories(out);
    sim::write_file_atomic(out / (name + ".csv"), csv);
    sim::write_file_atomic(out / (name + ".md"), markdown);
    if (!quiet) std::fputs(markdown.c_str(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write the study's tables in %s: %s\n", out.string().c_str(), e.what());
    return kExitBadInput;
  }
  try {
    draw(out / image);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: %s.csv is written, but %s is not: %s\n", name.c_str(), image.c_str(), e.what());
  }
  if (!quiet)
    std::printf("\nwrote %s, %s.md and %s\n", (out / (name + ".csv")).string().c_str(), name.c_str(), image.c_str());
  return kExitOk;
}

int run_study_sweep(const StudySweep& study, const std::function<int(double wall_s)>& report) {
  const fs::path sweep_file = study.out / study.sweep_file_name;
  try {
    fs::create_directories(study.out);
    std::ifstream existing(sweep_file);
    std::stringstream before;
    before << existing.rdbuf();
    // A different study in the folder is refused by the sweep (its fingerprint differs).
    if (!existing || before.str() != study.sweep_text) {
      if (existing && fs::exists(study.out / "sweep.json")) {
        std::fprintf(stderr, "protean: %s holds another study (its %s differs); use another --out\n",
                     study.out.string().c_str(), study.sweep_file_name.c_str());
        return kExitBadInput;
      }
      sim::write_file_atomic(sweep_file, study.sweep_text);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write %s: %s\n", sweep_file.string().c_str(), e.what());
    return kExitBadInput;
  }
  SweepOptions sweep;
  sweep.sweep_file = sweep_file.string();
  sweep.out_dir = study.out.string();
  sweep.shard = study.shard;
  sweep.jobs = study.jobs;
  sweep.quiet = study.quiet;
  sweep.run_arguments = study.run_arguments;
  const auto start = std::chrono::steady_clock::now();
  const int status = run_sweep(sweep);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!study.quiet) std::printf("study runs: %.0f s wall\n", wall_s);
  if (status != kExitOk || study.no_report) return status;
  if (study.shard != "1/1") {
    if (!study.quiet) {
      std::printf("shard %s done; report on every shard with: protean %s --report DIR...\n", study.shard.c_str(),
                  study.command.c_str());
    }
    return status;
  }
  return report(wall_s);
}

}  // namespace protean::tools
