#pragma once
// Writes config structs as YAML through their describe() schema: every key, in schema
// order, with its documentation as a comment. Reading the output gives back the same
// structs exactly (numbers are written in their shortest round-trip form).

#include <yaml-cpp/yaml.h>

#include "sim/scenario/field_visitor.hpp"

namespace protean::sim::scenario {

class YamlWriter final : public FieldVisitor {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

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
  void points(std::string_view key, std::vector<Eigen::Vector2d>& values, std::size_t min_count, std::size_t max_count,
              std::string_view doc) override;
  void number_map(std::string_view key, std::map<std::string, double>& values, std::string_view doc) override;
  void section(std::string_view key, std::string_view doc, const Body& body) override;
  void list(std::string_view key, std::string_view doc, ListAccess& items, std::size_t min_count,
            std::size_t max_count) override;

 private:
  void key(std::string_view name);
  void comment(std::string_view doc);
  YAML::Emitter& out_;
};

}  // namespace protean::sim::scenario
