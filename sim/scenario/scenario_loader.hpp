#pragma once
// Loading, overriding, writing and documenting scenarios. The only place that reads YAML.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "sim/scenario/data_paths.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim::scenario {

/// Loads and validates a scenario file, after applying `overrides` ("key.path=value",
/// the value in YAML syntax, list items by index: "obstacles.0.size_m=[1, 1, 1]").
/// Relative file paths resolve against the scenario's folder. A bare name that is no file
/// here (paper_empty, paper_empty.yaml) is the shipped world of that name
/// (resolve_scenario_path). Throws ScenarioError.
Scenario load_scenario_file(const std::filesystem::path& file, std::span<const std::string> overrides = {});

/// Same, from text; `origin` names it in errors, `base_dir` resolves relative paths.
Scenario load_scenario_text(std::string_view yaml, const std::string& origin, const std::filesystem::path& base_dir,
                            std::span<const std::string> overrides = {});

/// The key path an override sets, as errors name it ("obstacles[0].size_m" for
/// "obstacles.0.size_m=[1, 1, 1]"). Throws ScenarioError when it has no key path.
std::string override_key_path(const std::string& option);

/// Whether key path `inner` is `outer` or a key inside it ("fto.t_s_range_s" in "fto",
/// "obstacles[0].size_m" in "obstacles"): an override of either then touches the other.
bool key_path_within(const std::string& inner, const std::string& outer);

/// The resolved scenario as YAML (every key, defaults filled in, documented).
std::string scenario_to_yaml(const Scenario& scenario);

/// The reference table of every key (Markdown), generated from the schema.
std::string scenario_reference_markdown();

/// A scenario with every default (the paper's case study, case 1, FTOs on).
Scenario default_scenario();

}  // namespace protean::sim::scenario
