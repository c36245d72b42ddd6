#include "sim/scenario/scenario_loader.hpp"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/doc_writer.hpp"
#include "sim/scenario/scenario_schema.hpp"
#include "sim/scenario/yaml_reader.hpp"
#include "sim/scenario/yaml_writer.hpp"
#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

namespace {

/// Largest scenario file read (bytes): anything bigger is not a hand-written scenario.
constexpr std::uintmax_t kMaxScenarioBytes = 16u * 1024u * 1024u;

struct OverridePath {
  std::vector<std::string> parts;  // map keys, or decimal list indices
  std::string normalized;          // "a.b[2].c", as the reader names paths
};

OverridePath parse_override_path(const std::string& option, std::string_view path) {
  OverridePath result;
  std::string part;
  auto flush = [&]() {
    if (part.empty()) {
      throw ScenarioError({option, 0, 0}, std::string(path), "a key path like sensor.rate_hz or obstacles.0.size_m",
                          "an empty key");
    }
    const bool index = part.find_first_not_of("0123456789") == std::string::npos;
    if (index) {
      result.normalized += "[" + part + "]";
    } else {
      result.normalized += (result.normalized.empty() ? "" : ".") + part;
    }
    result.parts.push_back(part);
    part.clear();
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      flush();
    } else if (c == '[') {
      if (!part.empty()) flush();
    } else if (c == ']') {
      flush();
      if (i + 1 < path.size() && path[i + 1] == '.') ++i;
    } else {
      part += c;
    }
  }
  flush();
  return result;
}

void apply_override(YAML::Node& root, const std::string& option, OverrideOrigins& origins) {
  const auto eq = option.find('=');
  const std::string label = "--set " + option;
  if (eq == std::string::npos) {
    throw ScenarioError({label, 0, 0}, "", "key.path=value", "no '='");
  }
  const std::string path_text = option.substr(0, eq);
  const std::string value_text = option.substr(eq + 1);
  const OverridePath path = parse_override_path(label, path_text);

  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({label, 0, 0}, path.normalized, "a value in YAML syntax",
                        "'" + value_text + "' (" + e.msg + ")");
  }
  if (!value.IsDefined() || value_text.empty()) {
    throw ScenarioError({label, 0, 0}, path.normalized, "a value after '='", "nothing");
  }

  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i < path.parts.size(); ++i) {
    const std::string& part = path.parts[i];
    const bool last = i + 1 == path.parts.size();
    if (node.IsSequence()) {
      const auto index = parse_integer(part);
      if (!index || *index < 0 || static_cast<std::size_t>(*index) >= node.size()) {
        throw ScenarioError({label, 0, 0}, path.normalized, "a list index below " + std::to_string(node.size()),
                            "'" + part + "'");
      }
      if (last) {
        node[static_cast<std::size_t>(*index)] = value;
      } else {
        YAML::Node next = node[static_cast<std::size_t>(*index)];
        node.reset(next);
      }
      continue;
    }
    if (part.find_first_not_of("0123456789") == std::string::npos) {
      throw ScenarioError({label, 0, 0}, path.normalized,
                          "a path through maps and lists that exist (item " + part + " of a list)",
                          node.IsMap() || node.IsNull() ? "no list there" : "a plain value");
    }
    if (node.IsNull()) node.reset(YAML::Node(YAML::NodeType::Map));
    if (!node.IsMap()) {
      throw ScenarioError({label, 0, 0}, path.normalized, "a path through maps and lists",
                          "a plain value before '" + part + "'");
    }
    if (last) {
      node[part] = value;
    } else {
      if (!node[part].IsDefined() || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = node[part];
      node.reset(next);
    }
  }
  origins[path.normalized] = label;
}

Scenario read_scenario(YAML::Node root, const std::string& origin, const std::filesystem::path& base_dir,
                       std::span<const std::string> overrides) {
  OverrideOrigins origins;
  // A truncated or emptied file must never run as if it were a scenario: the built-in
  // defaults are the paper's case study, which would run without a word.
  if (!root.IsDefined() || root.IsNull()) {
    throw ScenarioError({origin, 0, 0}, "", "a scenario (at least 'version: 1' and what differs from the defaults)",
                        "an empty scenario (no keys: blank, or comments only)");
  }
  if (root.IsMap() && !root["version"].IsDefined()) {
    throw ScenarioError({origin, 1, 1}, "version",
                        "'version: 1' (the scenario format version; every scenario states it)", "no version key");
  }
  for (const auto& option : overrides) apply_override(root, option, origins);
  Scenario scenario = default_scenario();
  YamlReader reader(root, origin, base_dir, origins);
  reader.read([&](FieldVisitor& v) { describe(v, scenario); });
  return scenario;
}

}  // namespace

std::string override_key_path(const std::string& option) {
  const auto eq = option.find('=');
  if (eq == std::string::npos) throw ScenarioError({"--set " + option, 0, 0}, "", "key.path=value", "no '='");
  return parse_override_path("--set " + option, option.substr(0, eq)).normalized;
}

bool key_path_within(const std::string& inner, const std::string& outer) {
  if (inner.size() < outer.size() || inner.compare(0, outer.size(), outer) != 0) return false;
  return inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[';
}

Scenario default_scenario() {
  Scenario scenario;
  scenario.robot.urdf_file = (worlds_dir() / "robots" / "patrol_bot.urdf").lexically_normal().string();
  return scenario;
}

Scenario load_scenario_text(std::string_view yaml, const std::string& origin, const std::filesystem::path& base_dir,
                            std::span<const std::string> overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw ScenarioError({origin, e.mark.line + 1, e.mark.column + 1}, "", "valid YAML",
                        "a syntax error (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw ScenarioError({origin, 0, 0}, "", "valid YAML", "an error (" + e.msg + ")");
  }
  return read_scenario(root, origin, base_dir, overrides);
}

Scenario load_scenario_file(const std::filesystem::path& named, std::span<const std::string> overrides) {
  // A bare name (paper_empty) is a shipped world when no such file is here.
  const std::filesystem::path file = resolve_scenario_path(named);
  const std::string origin = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ScenarioError({origin, 0, 0}, "", "a readable scenario file (or the name of a shipped world)",
                        file.has_parent_path() ? std::string("no such file")
                                               : "no such file, nor a world of that name in " + worlds_dir().string());
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxScenarioBytes) {
    throw ScenarioError({origin, 0, 0}, "", "a scenario file of at most 16 MiB",
                        ec ? "an unreadable file" : std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError({origin, 0, 0}, "", "a readable scenario file", "a file that cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  const auto base_dir = std::filesystem::absolute(file).parent_path();
  return load_scenario_text(text.str(), origin, base_dir, overrides);
}

std::string scenario_to_yaml(const Scenario& scenario) {
  Scenario copy = scenario;
  YAML::Emitter out;
  out << YAML::BeginMap;
  YamlWriter writer(out);
  describe(writer, copy);
  out << YAML::EndMap;
  return std::string("# protean scenario, resolved: every key with its value in force\n") + out.c_str() + "\n";
}

std::string scenario_reference_markdown() {
  Scenario defaults = default_scenario();
  DocWriter writer((worlds_dir()).lexically_normal().string());
  describe(writer, defaults);
  return "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n" + writer.markdown();
}

}  // namespace protean::sim::scenario
