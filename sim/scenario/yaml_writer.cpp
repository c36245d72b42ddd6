#include "sim/scenario/yaml_writer.hpp"

#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

void YamlWriter::key(std::string_view name) { out_ << YAML::Key << std::string(name) << YAML::Value; }

void YamlWriter::comment(std::string_view doc) {
  if (!doc.empty()) out_ << YAML::Comment(std::string(doc));
}

void YamlWriter::number(std::string_view name, double& value, const NumberRange&, std::string_view doc) {
  key(name);
  out_ << format_number(value);
  comment(doc);
}

void YamlWriter::optional_number(std::string_view name, std::optional<double>& value, const NumberRange&,
                                 std::string_view doc, std::string_view) {
  key(name);
  if (value) {
    out_ << format_number(*value);
  } else {
    out_ << YAML::Null;
  }
  comment(doc);
}

void YamlWriter::integer(std::string_view name, std::int64_t& value, std::int64_t, std::int64_t, std::string_view doc) {
  key(name);
  out_ << std::to_string(value);
  comment(doc);
}

void YamlWriter::boolean(std::string_view name, bool& value, std::string_view doc) {
  key(name);
  out_ << (value ? "true" : "false");
  comment(doc);
}

void YamlWriter::text(std::string_view name, std::string& value, std::string_view doc) {
  key(name);
  out_ << YAML::DoubleQuoted << value;
  comment(doc);
}

void YamlWriter::choice(std::string_view name, std::string& value, std::span<const std::string_view>,
                        std::string_view doc) {
  key(name);
  out_ << value;
  comment(doc);
}

void YamlWriter::file(std::string_view name, std::string& path, std::string_view doc) {
  key(name);
  out_ << YAML::DoubleQuoted << path;
  comment(doc);
}

void YamlWriter::numbers(std::string_view name, std::vector<double>& values, std::size_t, std::size_t,
                         const NumberRange&, std::string_view doc) {
  key(name);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) out_ << format_number(v);
  out_ << YAML::EndSeq;
  comment(doc);
}

void YamlWriter::integers(std::string_view name, std::vector<std::int64_t>& values, std::size_t, std::size_t,
                          std::int64_t, std::int64_t, std::string_view doc) {
  key(name);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const auto v : values) out_ << std::to_string(v);
  out_ << YAML::EndSeq;
  comment(doc);
}

void YamlWriter::texts(std::string_view name, std::vector<std::string>& values, std::string_view doc) {
  key(name);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const auto& v : values) out_ << YAML::DoubleQuoted << v;
  out_ << YAML::EndSeq;
  comment(doc);
}

void YamlWriter::directories(std::string_view name, std::vector<std::string>& paths, std::string_view doc) {
  texts(name, paths, doc);
}

void YamlWriter::files(std::string_view name, std::vector<std::string>& paths, std::string_view doc) {
  texts(name, paths, doc);
}

void YamlWriter::points(std::string_view name, std::vector<Eigen::Vector2d>& values, std::size_t, std::size_t,
                        std::string_view doc) {
  key(name);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : values) {
    out_ << YAML::Flow << YAML::BeginSeq << format_number(p.x()) << format_number(p.y()) << YAML::EndSeq;
  }
  out_ << YAML::EndSeq;
  comment(doc);
}

void YamlWriter::number_map(std::string_view name, std::map<std::string, double>& values, std::string_view doc) {
  key(name);
  out_ << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, v] : values) out_ << YAML::Key << k << YAML::Value << format_number(v);
  out_ << YAML::EndMap;
  comment(doc);
}

void YamlWriter::section(std::string_view name, std::string_view doc, const Body& body) {
  key(name);
  comment(doc);
  out_ << YAML::BeginMap;
  body(*this);
  out_ << YAML::EndMap;
}

void YamlWriter::list(std::string_view name, std::string_view doc, ListAccess& items, std::size_t, std::size_t) {
  key(name);
  comment(doc);
  if (items.size() == 0) {
    out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    return;
  }
  out_ << YAML::BeginSeq;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out_ << YAML::BeginMap;
    items.visit(i, *this);
    out_ << YAML::EndMap;
  }
  out_ << YAML::EndSeq;
}

}  // namespace protean::sim::scenario
