#include "sim/scenario/yaml_reader.hpp"

#include <algorithm>
#include <set>

#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

namespace {

std::string join(std::span<const std::string_view> items) {
  std::string text;
  for (const auto item : items) {
    if (!text.empty()) text += ", ";
    text += item;
  }
  return text;
}

bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string describe_node(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + " items";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "nothing";
}

std::string closest_match(std::string_view word, std::span<const std::string> candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

YamlReader::YamlReader(YAML::Node root, std::string origin, std::filesystem::path base_dir, OverrideOrigins overrides)
    : root_(std::move(root)),
      origin_(std::move(origin)),
      base_dir_(std::move(base_dir)),
      overrides_(std::move(overrides)) {}

void YamlReader::read(const Body& body) {
  YAML::Node root;
  root.reset(root_);
  if (!root.IsDefined() || root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap()) error(root_, "", "a map of scenario keys at the top level", describe_node(root_));
  enter(root, "");
  body(*this);
  leave();
}

std::string YamlReader::path_of(std::string_view key) const {
  const std::string& prefix = frames_.back().path;
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

YAML::Node YamlReader::lookup(std::string_view key) {
  Frame& frame = frames_.back();
  frame.known_keys.emplace_back(key);
  const bool required = require_next_;
  require_next_ = false;
  YAML::Node value(YAML::NodeType::Undefined);
  for (const auto& entry : frame.node) {
    if (entry.first.Scalar() == key) {
      value.reset(entry.second);
      break;
    }
  }
  if (required && !value.IsDefined()) {
    error(frame.node, path_of(key), "the key '" + std::string(key) + "' (it is required here)", "no such key");
  }
  return value;
}

void YamlReader::enter(YAML::Node node, std::string path) {
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const YAML::Node key_node = entry.first;
    if (!key_node.IsScalar()) {
      error(key_node, path, "text keys", describe_node(key_node));
    }
    if (!seen.insert(key_node.Scalar()).second) {
      const std::string key_path = path.empty() ? key_node.Scalar() : path + "." + key_node.Scalar();
      error(key_node, key_path, "each key once", "'" + key_node.Scalar() + "' twice");
    }
  }
  frames_.push_back(Frame{node, std::move(path), {}});
}

void YamlReader::leave() {
  const Frame& frame = frames_.back();
  for (const auto& entry : frame.node) {
    const std::string& key = entry.first.Scalar();
    if (std::find(frame.known_keys.begin(), frame.known_keys.end(), key) != frame.known_keys.end()) {
      continue;
    }
    std::string known;
    for (const auto& k : frame.known_keys) known += (known.empty() ? "" : ", ") + k;
    std::string found = "unknown key '" + key + "'";
    const std::string suggestion = closest_match(key, frame.known_keys);
    if (!suggestion.empty()) found += " (did you mean '" + suggestion + "'?)";
    const std::string key_path = frame.path.empty() ? key : frame.path + "." + key;
    error(entry.first, key_path, "one of: " + known, found);
  }
  frames_.pop_back();
}

SourceLocation YamlReader::location(const YAML::Node& at, const std::string& path) const {
  for (const auto& [override_path, option] : overrides_) {
    const bool inside =
        path == override_path ||
        (path.size() > override_path.size() && path.compare(0, override_path.size(), override_path) == 0 &&
         (path[override_path.size()] == '.' || path[override_path.size()] == '['));
    if (inside) return SourceLocation{option, 0, 0};
  }
  SourceLocation where{origin_, 0, 0};
  if (at.IsDefined()) {
    const YAML::Mark mark = at.Mark();
    if (!mark.is_null()) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
  }
  return where;
}

void YamlReader::error(const YAML::Node& at, const std::string& path, std::string expected, std::string found) const {
  throw ScenarioError(location(at, path), path, std::move(expected), std::move(found));
}

void YamlReader::fail(std::string_view relative_key, std::string expected, std::string found) {
  // Walk to the offending node for its line; fall back to the section itself.
  YAML::Node at;
  at.reset(frames_.back().node);
  std::string rest(relative_key);
  while (!rest.empty() && at.IsMap()) {
    const auto dot = rest.find('.');
    const std::string part = rest.substr(0, dot);
    YAML::Node next(YAML::NodeType::Undefined);
    for (const auto& entry : at) {
      if (entry.first.Scalar() == part) next.reset(entry.second);
    }
    if (!next.IsDefined()) break;
    at.reset(next);
    rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
  }
  error(at, path_of(relative_key), std::move(expected), std::move(found));
}

double YamlReader::read_number(const YAML::Node& node, const std::string& path, const NumberRange& range) const {
  const std::optional<double> value = is_plain_scalar(node) ? parse_number(node.Scalar()) : std::nullopt;
  if (!value || !range.contains(*value)) error(node, path, range.describe(), describe_node(node));
  return *value;
}

std::int64_t YamlReader::read_integer(const YAML::Node& node, const std::string& path, std::int64_t min,
                                      std::int64_t max) const {
  const std::optional<std::int64_t> value = is_plain_scalar(node) ? parse_integer(node.Scalar()) : std::nullopt;
  if (!value || *value < min || *value > max) {
    error(node, path, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", describe_node(node));
  }
  return *value;
}

std::size_t YamlReader::check_sequence(const YAML::Node& node, const std::string& path, std::size_t min_count,
                                       std::size_t max_count, const std::string& what) const {
  const std::string count = min_count == max_count ? std::to_string(min_count)
                                                   : std::to_string(min_count) + " to " + std::to_string(max_count);
  if (!node.IsSequence() || node.size() < min_count || node.size() > max_count) {
    error(node, path, "a list of " + count + " " + what, describe_node(node));
  }
  return node.size();
}

void YamlReader::number(std::string_view key, double& value, const NumberRange& range, std::string_view) {
  const YAML::Node node = lookup(key);
  if (node.IsDefined()) value = read_number(node, path_of(key), range);
}

void YamlReader::optional_number(std::string_view key, std::optional<double>& value, const NumberRange& range,
                                 std::string_view, std::string_view null_word) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  if (node.IsNull() || (!null_word.empty() && is_plain_scalar(node) && node.Scalar() == null_word)) {
    value.reset();
  } else {
    value = read_number(node, path_of(key), range);
  }
}

void YamlReader::integer(std::string_view key, std::int64_t& value, std::int64_t min, std::int64_t max,
                         std::string_view) {
  const YAML::Node node = lookup(key);
  if (node.IsDefined()) value = read_integer(node, path_of(key), min, max);
}

void YamlReader::boolean(std::string_view key, bool& value, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string text = is_plain_scalar(node) ? node.Scalar() : "";
  if (text == "true" || text == "True" || text == "TRUE") {
    value = true;
  } else if (text == "false" || text == "False" || text == "FALSE") {
    value = false;
  } else {
    error(node, path_of(key), "true or false", describe_node(node));
  }
}

void YamlReader::text(std::string_view key, std::string& value, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  if (!node.IsScalar()) error(node, path_of(key), "text", describe_node(node));
  value = node.Scalar();
}

void YamlReader::choice(std::string_view key, std::string& value, std::span<const std::string_view> choices,
                        std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const bool ok = node.IsScalar() && std::find(choices.begin(), choices.end(), node.Scalar()) != choices.end();
  if (!ok) {
    std::string found = describe_node(node);
    if (node.IsScalar()) {
      const std::vector<std::string> names(choices.begin(), choices.end());
      const std::string suggestion = closest_match(node.Scalar(), names);
      if (!suggestion.empty()) found += " (did you mean '" + suggestion + "'?)";
    }
    error(node, path_of(key), "one of: " + join(choices), found);
  }
  value = node.Scalar();
}

void YamlReader::file(std::string_view key, std::string& path, std::string_view) {
  const YAML::Node node = lookup(key);
  // "" where the default is no file (an optional file the resolved scenario writes so).
  if (node.IsDefined() && node.IsScalar() && node.Scalar().empty() && path.empty()) return;
  if (node.IsDefined()) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      error(node, path_of(key), "a file path", describe_node(node));
    }
    std::filesystem::path resolved(node.Scalar());
    if (resolved.is_relative()) resolved = base_dir_ / resolved;
    path = std::filesystem::absolute(resolved).lexically_normal().string();
  }
  if (path.empty()) return;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const std::string given = node.IsDefined() ? "'" + node.Scalar() + "'" : "the default";
    error(node.IsDefined() ? node : frames_.back().node, path_of(key), "an existing file",
          given + " (no file at " + path + ")");
  }
}

void YamlReader::numbers(std::string_view key, std::vector<double>& values, std::size_t min_count,
                         std::size_t max_count, const NumberRange& range, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  const std::size_t n = check_sequence(node, path, min_count, max_count, "numbers");
  std::vector<double> read(n);
  for (std::size_t i = 0; i < n; ++i) {
    read[i] = read_number(node[i], path + "[" + std::to_string(i) + "]", range);
  }
  values = std::move(read);
}

void YamlReader::integers(std::string_view key, std::vector<std::int64_t>& values, std::size_t min_count,
                          std::size_t max_count, std::int64_t min, std::int64_t max, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  const std::size_t n = check_sequence(node, path, min_count, max_count, "integers");
  std::vector<std::int64_t> read(n);
  for (std::size_t i = 0; i < n; ++i) {
    read[i] = read_integer(node[i], path + "[" + std::to_string(i) + "]", min, max);
  }
  values = std::move(read);
}

void YamlReader::texts(std::string_view key, std::vector<std::string>& values, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  const std::size_t n = check_sequence(node, path, 0, 1000, "names");
  std::vector<std::string> read(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!node[i].IsScalar()) {
      error(node[i], path + "[" + std::to_string(i) + "]", "a name", describe_node(node[i]));
    }
    read[i] = node[i].Scalar();
  }
  values = std::move(read);
}

void YamlReader::directories(std::string_view key, std::vector<std::string>& paths, std::string_view) {
  read_paths(key, paths, true);
}

void YamlReader::files(std::string_view key, std::vector<std::string>& paths, std::string_view) {
  read_paths(key, paths, false);
}

void YamlReader::read_paths(std::string_view key, std::vector<std::string>& paths, bool folders) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  const std::string kind = folders ? "folder" : "file";
  const std::size_t n = check_sequence(node, path, 0, 1000, kind + "s");
  std::vector<std::string> read(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    if (!node[i].IsScalar() || node[i].Scalar().empty())
      error(node[i], item, "a " + kind + " path", describe_node(node[i]));
    std::filesystem::path resolved(node[i].Scalar());
    if (resolved.is_relative()) resolved = base_dir_ / resolved;
    read[i] = std::filesystem::absolute(resolved).lexically_normal().string();
    std::error_code ec;
    if (folders ? !std::filesystem::is_directory(read[i], ec) : !std::filesystem::is_regular_file(read[i], ec)) {
      error(node[i], item, "an existing " + kind, "'" + node[i].Scalar() + "' (no " + kind + " at " + read[i] + ")");
    }
  }
  paths = std::move(read);
}

void YamlReader::points(std::string_view key, std::vector<Eigen::Vector2d>& values, std::size_t min_count,
                        std::size_t max_count, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  const std::size_t n = check_sequence(node, path, min_count, max_count, "[x, y] points");
  std::vector<Eigen::Vector2d> read(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    check_sequence(node[i], item, 2, 2, "numbers (a point [x, y])");
    read[i] = {read_number(node[i][0], item + "[0]", any_number()),
               read_number(node[i][1], item + "[1]", any_number())};
  }
  values = std::move(read);
}

void YamlReader::number_map(std::string_view key, std::map<std::string, double>& values, std::string_view) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = path_of(key);
  if (!node.IsMap()) error(node, path, "a map of names to numbers", describe_node(node));
  std::map<std::string, double> read;
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    if (!read.emplace(name, read_number(entry.second, path + "." + name, any_number())).second) {
      error(entry.first, path + "." + name, "each key once", "'" + name + "' twice");
    }
  }
  values = std::move(read);
}

void YamlReader::section(std::string_view key, std::string_view, const Body& body) {
  YAML::Node node = lookup(key);
  const std::string path = path_of(key);
  // An absent section is an empty one: its defaults still get their checks (files exist...).
  if (!node.IsDefined() || node.IsNull()) node.reset(YAML::Node(YAML::NodeType::Map));
  if (!node.IsMap()) error(node, path, "a map", describe_node(node));
  enter(node, path);
  body(*this);
  leave();
}

void YamlReader::list(std::string_view key, std::string_view, ListAccess& items, std::size_t min_count,
                      std::size_t max_count) {
  const YAML::Node node = lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = path_of(key);
  std::size_t n = 0;
  if (!node.IsNull()) n = check_sequence(node, path, min_count, max_count, "maps");
  items.resize(0);  // fresh defaults for every element
  items.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    YAML::Node element;
    element.reset(node[i]);
    if (element.IsNull()) element.reset(YAML::Node(YAML::NodeType::Map));
    if (!element.IsMap()) error(element, item, "a map", describe_node(element));
    enter(element, item);
    items.visit(i, *this);
    leave();
  }
}

}  // namespace protean::sim::scenario
