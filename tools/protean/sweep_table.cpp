#include "tools/protean/sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "sim/text/number_format.hpp"

namespace protean::tools {

namespace fs = std::filesystem;
using sim::scenario::SweepParameter;
using sim::scenario::SweepSpec;

nlohmann::ordered_json sweep_record(const SweepSpec& spec, std::int64_t shard_k, std::int64_t shard_n) {
  nlohmann::ordered_json record;
  record["fingerprint"] = spec.fingerprint;
  record["sweep_file"] = spec.file.string();
  record["scenario_file"] = spec.scenario_file.string();
  record["seeds"] = spec.seeds;
  record["shard"] = std::to_string(shard_k) + "/" + std::to_string(shard_n);
  record["fixed"] = nlohmann::ordered_json::array();
  for (const auto& f : spec.fixed) record["fixed"].push_back(f.yaml);
  record["parameters"] = nlohmann::ordered_json::array();
  for (const auto& p : spec.parameters) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    for (const auto& v : p.values) values.push_back(v.yaml);
    record["parameters"].push_back({{"key", p.key}, {"values", values}});
  }
  return record;
}

SweepSpec spec_from_record(const nlohmann::ordered_json& record) {
  SweepSpec spec;
  spec.fingerprint = record.at("fingerprint").get<std::string>();
  spec.file = record.at("sweep_file").get<std::string>();
  spec.scenario_file = record.at("scenario_file").get<std::string>();
  spec.seeds = record.at("seeds").get<std::int64_t>();
  for (const auto& f : record.at("fixed")) spec.fixed.push_back({f.get<std::string>(), {}});
  for (const auto& p : record.at("parameters")) {
    SweepParameter parameter;
    parameter.key = p.at("key").get<std::string>();
    for (const auto& v : p.at("values")) parameter.values.push_back({v.get<std::string>(), {}});
    spec.parameters.push_back(std::move(parameter));
  }
  return spec;
}

std::optional<nlohmann::ordered_json> finished_summary(const fs::path& run_dir) {
  // A run's summary, or a team's (team.json, with its robots' folders beside it).
  std::ifstream in(run_dir / "summary.json");
  if (!in) in.open(run_dir / "team.json");
  if (!in) return std::nullopt;
  try {
    nlohmann::ordered_json summary = nlohmann::ordered_json::parse(in);
    const std::string status = summary.value("status", "");
    if (status == "interrupted" || status == "output_error") return std::nullopt;
    return summary;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // not a finished run's summary (files are renamed into place whole)
  }
}

namespace {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string cell_of(const nlohmann::ordered_json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) return sim::format_number(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

/// Scalars under `prefix`, objects and lists of objects flattened with dots.
void flatten(const nlohmann::ordered_json& value, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) flatten(item, prefix.empty() ? key : prefix + "." + key, out);
  } else if (value.is_array() && !value.empty() && value.front().is_object()) {
    for (std::size_t i = 0; i < value.size(); ++i) flatten(value[i], prefix + "." + std::to_string(i), out);
  } else if (!value.is_array()) {
    out.emplace_back(prefix, cell_of(value));
  }
}

}  // namespace

std::optional<double> summary_number(const nlohmann::ordered_json& summary, const std::string& column) {
  const nlohmann::ordered_json* node = &summary;
  std::size_t start = 0;
  while (start <= column.size()) {
    const std::size_t dot = column.find('.', start);
    const std::string part = column.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->is_object() && node->contains(part)) {
      node = &(*node)[part];
    } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
               std::stoul(part) < node->size()) {
      node = &(*node)[std::stoul(part)];
    } else {
      return std::nullopt;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (node->is_number()) return node->get<double>();
  if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
  return std::nullopt;
}

std::string sweep_csv(const std::vector<SweepParameter>& parameters, std::vector<SweepRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.run.index < b.run.index; });
  static const std::vector<std::string> kNotResults{"wall_time_s", "real_time_factor", "versions", "collision_events",
                                                    "scenario"};
  std::vector<std::string> columns;
  std::vector<std::vector<std::pair<std::string, std::string>>> cells(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (const auto& [key, value] : rows[i].summary.items()) {
      if (std::find(kNotResults.begin(), kNotResults.end(), key) != kNotResults.end()) continue;
      flatten(value, key, cells[i]);
    }
    for (const auto& [column, cell] : cells[i]) {
      if (std::find(columns.begin(), columns.end(), column) == columns.end()) columns.push_back(column);
    }
  }
  std::string text = "run,seed_index";
  for (const auto& p : parameters) text += "," + csv_cell(p.key);
  for (const auto& c : columns) text += "," + csv_cell(c);
  text += "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    text += rows[i].run.name() + "," + std::to_string(rows[i].run.seed_index);
    for (const auto& v : rows[i].run.values) text += "," + csv_cell(v);
    for (const auto& c : columns) {
      const auto it = std::find_if(cells[i].begin(), cells[i].end(), [&](const auto& kv) { return kv.first == c; });
      text += "," + (it == cells[i].end() ? std::string() : csv_cell(it->second));
    }
    text += "\n";
  }
  return text;
}

namespace {

struct Setting {
  std::vector<std::string> values;
  std::vector<const SweepRow*> runs;
};

/// The runs grouped by their parameter values, in sweep order.
std::vector<Setting> settings_of(std::vector<SweepRow>& rows) {
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.run.index < b.run.index; });
  std::vector<Setting> settings;
  for (const auto& row : rows) {
    auto it =
        std::find_if(settings.begin(), settings.end(), [&](const Setting& s) { return s.values == row.run.values; });
    if (it == settings.end()) {
      settings.push_back({row.run.values, {}});
      it = settings.end() - 1;
    }
    it->runs.push_back(&row);
  }
  return settings;
}

/// Every numeric column of the runs' summaries, in first-seen order.
/// The result columns of the runs' summaries: those holding a number in some run, or
/// (`with_empty`) also those every run leaves empty (null: a kinematic run's slip).
std::vector<std::string> result_columns(const std::vector<SweepRow>& rows, bool with_empty) {
  static const std::vector<std::string> kNotResults{"wall_time_s",      "real_time_factor", "versions",
                                                    "collision_events", "scenario",         "seed"};
  std::vector<std::string> columns;
  for (const auto& row : rows) {
    std::vector<std::pair<std::string, std::string>> cells;
    for (const auto& [key, value] : row.summary.items()) {
      if (std::find(kNotResults.begin(), kNotResults.end(), key) == kNotResults.end()) flatten(value, key, cells);
    }
    for (const auto& [column, cell] : cells) {
      const bool counts = summary_number(row.summary, column) || (with_empty && cell.empty());
      if (counts && std::find(columns.begin(), columns.end(), column) == columns.end()) columns.push_back(column);
    }
  }
  return columns;
}

std::vector<std::string> numeric_columns(const std::vector<SweepRow>& rows) { return result_columns(rows, false); }

/// Mean and sample standard deviation of a column over a setting's runs.
std::pair<std::optional<double>, std::optional<double>> mean_and_std(const Setting& setting,
                                                                     const std::string& column) {
  std::vector<double> values;
  for (const auto* run : setting.runs) {
    if (const auto v = summary_number(run->summary, column)) values.push_back(*v);
  }
  if (values.empty()) return {};
  double mean = 0.0;
  for (const double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  if (values.size() < 2) return {mean, std::nullopt};
  double sum = 0.0;
  for (const double v : values) sum += (v - mean) * (v - mean);
  return {mean, std::sqrt(sum / static_cast<double>(values.size() - 1))};
}

std::string number_cell(const std::optional<double>& v) { return v ? sim::format_number(*v) : ""; }

/// A mean for people: 3 significant digits.
std::string rounded(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

std::string sweep_means_csv(const std::vector<SweepParameter>& parameters, std::vector<SweepRow> rows) {
  const auto columns = numeric_columns(rows);
  const auto settings = settings_of(rows);
  std::string text;
  for (const auto& p : parameters) text += csv_cell(p.key) + ",";
  text += "runs";
  for (const auto& c : columns) text += "," + csv_cell(c) + "," + csv_cell(c + "_std");
  text += "\n";
  for (const auto& setting : settings) {
    for (const auto& v : setting.values) text += csv_cell(v) + ",";
    text += std::to_string(setting.runs.size());
    for (const auto& c : columns) {
      const auto [mean, std] = mean_and_std(setting, c);
      text += "," + number_cell(mean) + "," + number_cell(std);
    }
    text += "\n";
  }
  return text;
}

std::string sweep_means_markdown(const std::vector<SweepParameter>& parameters, std::vector<SweepRow> rows,
                                 const std::vector<std::string>& columns) {
  const auto known = result_columns(rows, true);
  for (const auto& c : columns) {
    if (std::find(known.begin(), known.end(), c) == known.end()) {
      throw std::invalid_argument("--table: no run has a numeric column '" + c + "' (see sweep.csv for the columns)");
    }
  }
  const auto settings = settings_of(rows);
  std::string text = "|";
  for (const auto& p : parameters) text += " " + p.key + " |";
  text += " runs |";
  for (const auto& c : columns) text += " " + c + " |";
  text += "\n|";
  for (std::size_t i = 0; i < parameters.size() + 1 + columns.size(); ++i) text += "---|";
  text += "\n";
  for (const auto& setting : settings) {
    text += "|";
    for (const auto& v : setting.values) text += " " + v + " |";
    text += " " + std::to_string(setting.runs.size()) + " |";
    for (const auto& c : columns) {
      const auto [mean, std] = mean_and_std(setting, c);
      text += " " + (mean ? rounded(*mean) : std::string()) + (std ? " ± " + rounded(*std) : std::string()) + " |";
    }
    text += "\n";
  }
  return text;
}

}  // namespace protean::tools
