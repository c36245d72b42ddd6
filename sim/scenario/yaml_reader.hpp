#pragma once
// Reads a YAML tree into config structs through their describe() schema, strictly:
// unknown keys, duplicate keys, wrong types, non-finite numbers and out-of-range values
// are ScenarioErrors naming the file, line, column and key path.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/field_visitor.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim::scenario {

/// Key paths whose values came from the command line, mapped to the option text
/// (e.g. "sensor.rate_hz" -> "--set sensor.rate_hz=7"), so errors point there.
using OverrideOrigins = std::map<std::string, std::string>;

class YamlReader final : public FieldVisitor {
 public:
  YamlReader(YAML::Node root, std::string origin, std::filesystem::path base_dir, OverrideOrigins overrides = {});

  /// Reads the whole document (a map) through `body`.
  void read(const Body& body);

  void require_next() override { require_next_ = true; }
  void fail(std::string_view relative_key, std::string expected, std::string found) override;

  void number(std::string_view key, double& value, const NumberRange& range, std::string_view doc) override;
  void optional_number(std::string_view key, std::optional<double>& value, const NumberRange& range,
                       std::string_view doc, std::string_view null_word) override;
  void integer(std::string_view key, std::int64_t& value, std::int64_t min, std::int64_t max,
               std::string_view doc) override;
  void boolean(std::string_view key, bool& value, std::string_view doc) override;
  void text(std::string_view key, std::string& value, std::string_view doc) override;
  void choice(std::string_view key, std::string& value, std::span<const std::string_view> choices,
              std::string_view doc) override;
  void file(std::string_view key, std::string& path, std::string_view doc) override;
  void numbers(std::string_view key, std::vector<double>& values, std::size_t min_count, std::size_t max_count,
               const NumberRange& range, std::string_view doc) override;
  void integers(std::string_view key, std::vector<std::int64_t>& values, std::size_t min_count, std::size_t max_count,
                std::int64_t min, std::int64_t max, std::string_view doc) override;
  void texts(std::string_view key, std::vector<std::string>& values, std::string_view doc) override;
  void directories(std::string_view key, std::vector<std::string>& paths, std::string_view doc) override;
  void files(std::string_view key, std::vector<std::string>& paths, std::string_view doc) override;
  /// directories and files: a list of existing folders (or files), made absolute.
  void read_paths(std::string_view key, std::vector<std::string>& paths, bool folders);
  void points(std::string_view key, std::vector<Eigen::Vector2d>& values, std::size_t min_count, std::size_t max_count,
              std::string_view doc) override;
  void number_map(std::string_view key, std::map<std::string, double>& values, std::string_view doc) override;
  void section(std::string_view key, std::string_view doc, const Body& body) override;
  void list(std::string_view key, std::string_view doc, ListAccess& items, std::size_t min_count,
            std::size_t max_count) override;

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
    std::vector<std::string> known_keys;
  };

  std::string path_of(std::string_view key) const;
  /// The value at `key` in the current map (invalid if absent); records the key as known.
  YAML::Node lookup(std::string_view key);
  void enter(YAML::Node node, std::string path);
  void leave();
  [[noreturn]] void error(const YAML::Node& at, const std::string& path, std::string expected, std::string found) const;
  SourceLocation location(const YAML::Node& at, const std::string& path) const;
  double read_number(const YAML::Node& node, const std::string& path, const NumberRange& range) const;
  std::int64_t read_integer(const YAML::Node& node, const std::string& path, std::int64_t min, std::int64_t max) const;
  std::size_t check_sequence(const YAML::Node& node, const std::string& path, std::size_t min_count,
                             std::size_t max_count, const std::string& what) const;

  YAML::Node root_;
  std::string origin_;
  std::filesystem::path base_dir_;
  OverrideOrigins overrides_;
  std::vector<Frame> frames_;
  bool require_next_ = false;
};

/// How a YAML node reads to a person in an error message: 'abc', a list of 3 items, a map.
std::string describe_node(const YAML::Node& node);

/// The closest of `candidates` to `word` by edit distance, if close enough to suggest.
std::string closest_match(std::string_view word, std::span<const std::string> candidates);

}  // namespace protean::sim::scenario
