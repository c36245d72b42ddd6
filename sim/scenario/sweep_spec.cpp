#include "sim/scenario/sweep_spec.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/yaml_reader.hpp"
#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

namespace {

SourceLocation at(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return {file.string(), mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

/// A value as one line of YAML (flow style): what --set takes.
std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = 1469598103934665603ull) {
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

std::string SweepRun::name() const {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "run-%06lld", static_cast<long long>(index));
  return buffer;
}

SweepSpec load_sweep_file(const std::filesystem::path& file_in) {
  const std::filesystem::path file = std::filesystem::absolute(file_in);
  const std::string origin = file.string();
  if (!std::filesystem::is_regular_file(file)) throw ScenarioError({origin, 0, 0}, "", "a sweep file", "no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(origin);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({origin, e.mark.line + 1, e.mark.column + 1}, "", "valid YAML", e.msg);
  }
  if (!root.IsMap())
    throw ScenarioError({origin, 1, 1}, "", "a map of sweep keys (version, scenario, parameters)", "something else");
  static const std::vector<std::string> kKeys{"version", "scenario", "seeds", "set", "parameters"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      const std::string hint = closest_match(key, kKeys);
      throw ScenarioError(at(file, entry.first), key,
                          "one of version, scenario, seeds, set, parameters" +
                              (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)"),
                          "'" + key + "'");
    }
  }
  SweepSpec spec;
  spec.file = file;
  auto scalar = [&](const char* key) -> YAML::Node {
    const YAML::Node node = root[key];
    if (!node) throw ScenarioError({origin, 0, 0}, key, "the key '" + std::string(key) + "'", "none");
    if (!node.IsScalar()) throw ScenarioError(at(file, node), key, "a plain value", flow_text(node));
    return node;
  };
  const YAML::Node version = scalar("version");
  if (version.as<std::string>() != "1")
    throw ScenarioError(at(file, version), "version", "1", version.as<std::string>());
  const YAML::Node scenario = scalar("scenario");
  spec.scenario_file = std::filesystem::absolute(file.parent_path() / scenario.as<std::string>()).lexically_normal();
  if (!std::filesystem::is_regular_file(spec.scenario_file)) {
    // Not beside the sweep file: a shipped world's name (paper_empty)?
    const std::filesystem::path shipped = resolve_scenario_path(scenario.as<std::string>());
    if (shipped.is_absolute() && std::filesystem::is_regular_file(shipped)) spec.scenario_file = shipped;
  }
  if (!std::filesystem::is_regular_file(spec.scenario_file)) {
    throw ScenarioError(at(file, scenario), "scenario",
                        "a scenario file (relative to the sweep file) or the name of a shipped world",
                        "'" + scenario.as<std::string>() + "': no such file");
  }
  if (root["seeds"]) {
    const YAML::Node seeds = root["seeds"];
    long long count = 0;
    if (!seeds.IsScalar() || !YAML::convert<long long>::decode(seeds, count) || count < 1 || count > 100000) {
      throw ScenarioError(at(file, seeds), "seeds", "a whole number of seeds from 1 to 100000", flow_text(seeds));
    }
    spec.seeds = count;
  }
  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) throw ScenarioError(at(file, set), "set", "a map of key.path: value", flow_text(set));
    for (const auto& entry : set) {
      spec.fixed.push_back({entry.first.as<std::string>() + "=" + flow_text(entry.second), at(file, entry.second)});
    }
  }
  const YAML::Node parameters = root["parameters"];
  if (!parameters || !parameters.IsMap() || parameters.size() == 0) {
    throw ScenarioError(parameters ? at(file, parameters) : SourceLocation{origin, 0, 0}, "parameters",
                        "a map of key.path: [value, ...] with at least one parameter",
                        parameters ? flow_text(parameters) : "none");
  }
  std::uint64_t runs = static_cast<std::uint64_t>(spec.seeds);
  for (const auto& entry : parameters) {
    SweepParameter parameter;
    parameter.key = entry.first.as<std::string>();
    const YAML::Node values = entry.second;
    if (!values.IsSequence() || values.size() == 0) {
      throw ScenarioError(at(file, values), "parameters." + parameter.key, "a list of one or more values",
                          flow_text(values));
    }
    for (const auto& value : values) parameter.values.push_back({flow_text(value), at(file, value)});
    runs *= parameter.values.size();
    if (runs > 10'000'000) {
      throw ScenarioError(at(file, values), "parameters." + parameter.key, "a sweep of at most 10 million runs",
                          "more");
    }
    spec.parameters.push_back(std::move(parameter));
  }
  // A key both fixed and swept (or one inside the other): the parameter's values would
  // replace the fixed value in every run, without a word.
  for (const auto& parameter : spec.parameters) {
    const std::string swept = override_key_path(parameter.key + "=0");
    for (const auto& fixed : spec.fixed) {
      const std::string key = override_key_path(fixed.yaml);
      if (key_path_within(key, swept) || key_path_within(swept, key)) {
        throw ScenarioError(fixed.where, "set." + key, "a key that is not also swept under parameters",
                            "'" + key + "', swept as parameters." + parameter.key);
      }
    }
  }
  // What the runs are made of, not where the files are: shards on other machines agree.
  std::string canonical = read_text(spec.scenario_file) + "\n--\nseeds " + std::to_string(spec.seeds) + "\n";
  for (const auto& f : spec.fixed) canonical += "set " + f.yaml + "\n";
  for (const auto& p : spec.parameters) {
    canonical += "parameter " + p.key + ":";
    for (const auto& v : p.values) canonical += " " + v.yaml;
    canonical += "\n";
  }
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(canonical)));
  spec.fingerprint = hex;
  return spec;
}

std::vector<SweepRun> expand_sweep(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  std::vector<std::size_t> digit(spec.parameters.size(), 0);
  for (;;) {
    for (std::int64_t r = 0; r < spec.seeds; ++r) {
      SweepRun run;
      run.index = static_cast<std::int64_t>(runs.size());
      run.seed_index = r;
      for (const auto& f : spec.fixed) run.overrides.push_back(f.yaml);
      for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
        const std::string& value = spec.parameters[p].values[digit[p]].yaml;
        run.values.push_back(value);
        run.overrides.push_back(spec.parameters[p].key + "=" + value);
      }
      runs.push_back(std::move(run));
    }
    // The next combination: the last parameter varies fastest.
    std::size_t p = spec.parameters.size();
    while (p > 0) {
      --p;
      if (++digit[p] < spec.parameters[p].values.size()) break;
      digit[p] = 0;
      if (p == 0) return runs;
    }
    if (spec.parameters.empty()) return runs;
  }
}

Scenario resolve_sweep_run(const SweepSpec& spec, SweepRun& run) {
  // Where a --set override came from in the sweep file, for errors.
  auto origin_of = [&](const std::string& label) -> std::optional<SourceLocation> {
    for (const auto& f : spec.fixed) {
      if (label == "--set " + f.yaml) return f.where;
    }
    for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
      for (const auto& v : spec.parameters[p].values) {
        if (label == "--set " + spec.parameters[p].key + "=" + v.yaml) return v.where;
      }
    }
    return std::nullopt;
  };
  try {
    Scenario scenario = load_scenario_file(spec.scenario_file, run.overrides);
    if (run.seed_index == 0) return scenario;
    for (const auto& o : repeat_seed_overrides(scenario, run.seed_index)) run.overrides.push_back(o);
    return load_scenario_file(spec.scenario_file, run.overrides);
  } catch (const ScenarioError& e) {
    if (const auto where = origin_of(e.where().origin)) {
      throw ScenarioError(*where, e.key_path(), e.expected(), e.found() + " (in " + run.name() + ")");
    }
    throw;
  }
}

Eigen::Vector2d shifted_seed_xy(const Eigen::Vector2d& seed_xy, std::int64_t r) {
  const double k = static_cast<double>(r);
  return {std::fmod(seed_xy.x() + 0.1234567891 * k, 1.0), std::fmod(seed_xy.y() + 0.0987654321 * k, 1.0)};
}

std::vector<std::string> repeat_seed_overrides(const Scenario& scenario, std::int64_t r) {
  if (r == 0) return {};
  std::vector<std::string> overrides{"seed=" + std::to_string(scenario.seed + r)};
  if (scenario.fto.source == controllers::FtoSourceKind::cat_map ||
      scenario.fto.source == controllers::FtoSourceKind::cat_map_lattice) {
    const Eigen::Vector2d xy = shifted_seed_xy(scenario.fto.seed_xy, r);
    overrides.push_back("fto.seed_xy=[" + format_number(xy.x()) + ", " + format_number(xy.y()) + "]");
  }
  return overrides;
}

bool in_shard(const SweepRun& run, std::int64_t k, std::int64_t n) { return run.index % n == k - 1; }

}  // namespace protean::sim::scenario
