#pragma once
// Writes the scenario reference (docs/scenario-reference.md) from the schema itself:
// one table row per key with its type, default, allowed values and meaning.

#include <string>

#include "sim/scenario/field_visitor.hpp"

namespace protean::sim::scenario {

class DocWriter final : public FieldVisitor {
 public:
  /// Paths under `strip_prefix` are shown relative to it (so the doc is machine-independent).
  explicit DocWriter(std::string strip_prefix) : strip_prefix_(std::move(strip_prefix)) {}

  const std::string& markdown() const { return out_; }
  bool wants_all_variants() const override { return true; }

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
  void row(std::string_view key, const std::string& type, const std::string& default_value, const std::string& allowed,
           std::string_view doc);
  std::string path_of(std::string_view key) const;

  std::string strip_prefix_;
  std::string prefix_;
  std::string out_;
};

}  // namespace protean::sim::scenario
