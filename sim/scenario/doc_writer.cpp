#include "sim/scenario/doc_writer.hpp"

#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

namespace {

std::string count_text(std::size_t min_count, std::size_t max_count) {
  if (min_count == max_count) return std::to_string(min_count);
  if (max_count >= 100000) return std::to_string(min_count) + " or more";
  return std::to_string(min_count) + " to " + std::to_string(max_count);
}

std::string list_text(const std::vector<std::string>& items) {
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  return text + "]";
}

}  // namespace

std::string DocWriter::path_of(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void DocWriter::row(std::string_view key, const std::string& type, const std::string& default_value,
                    const std::string& allowed, std::string_view doc) {
  out_ += "| `" + path_of(key) + "` | " + type + " | `" + default_value + "` | " + allowed + " | " + std::string(doc) +
          " |\n";
}

void DocWriter::number(std::string_view key, double& value, const NumberRange& range, std::string_view doc) {
  row(key, "number", format_number(value), range.describe(), doc);
}

void DocWriter::optional_number(std::string_view key, std::optional<double>& value, const NumberRange& range,
                                std::string_view doc, std::string_view null_word) {
  const std::string none = null_word.empty() ? "null" : "null (or " + std::string(null_word) + ")";
  row(key, "number or null", value ? format_number(*value) : "null", range.describe() + ", or " + none, doc);
}

void DocWriter::integer(std::string_view key, std::int64_t& value, std::int64_t min, std::int64_t max,
                        std::string_view doc) {
  row(key, "integer", std::to_string(value), "[" + std::to_string(min) + ", " + std::to_string(max) + "]", doc);
}

void DocWriter::boolean(std::string_view key, bool& value, std::string_view doc) {
  row(key, "boolean", value ? "true" : "false", "true, false", doc);
}

void DocWriter::text(std::string_view key, std::string& value, std::string_view doc) {
  row(key, "text", "\"" + value + "\"", "any text", doc);
}

void DocWriter::choice(std::string_view key, std::string& value, std::span<const std::string_view> choices,
                       std::string_view doc) {
  std::string allowed;
  for (const auto c : choices) allowed += (allowed.empty() ? "" : ", ") + std::string(c);
  row(key, "choice", value, allowed, doc);
}

void DocWriter::file(std::string_view key, std::string& path, std::string_view doc) {
  std::string shown = path;
  if (!strip_prefix_.empty() && shown.rfind(strip_prefix_, 0) == 0) {
    shown = "worlds" + shown.substr(strip_prefix_.size());
  }
  row(key, "file", shown, "an existing file; relative to the scenario's folder", doc);
}

void DocWriter::numbers(std::string_view key, std::vector<double>& values, std::size_t min_count, std::size_t max_count,
                        const NumberRange& range, std::string_view doc) {
  std::vector<std::string> items;
  for (const double v : values) items.push_back(format_number(v));
  row(key, "list of " + count_text(min_count, max_count) + " numbers", list_text(items), "each " + range.describe(),
      doc);
}

void DocWriter::integers(std::string_view key, std::vector<std::int64_t>& values, std::size_t min_count,
                         std::size_t max_count, std::int64_t min, std::int64_t max, std::string_view doc) {
  std::vector<std::string> items;
  for (const auto v : values) items.push_back(std::to_string(v));
  row(key, "list of " + count_text(min_count, max_count) + " integers", list_text(items),
      "each in [" + std::to_string(min) + ", " + std::to_string(max) + "]", doc);
}

void DocWriter::texts(std::string_view key, std::vector<std::string>& values, std::string_view doc) {
  row(key, "list of names", list_text(values), "registered names", doc);
}

void DocWriter::directories(std::string_view key, std::vector<std::string>& paths, std::string_view doc) {
  row(key, "list of folders", list_text(paths), "existing folders; relative to the scenario's folder", doc);
}

void DocWriter::files(std::string_view key, std::vector<std::string>& paths, std::string_view doc) {
  row(key, "list of files", list_text(paths), "existing files; relative to the scenario's folder", doc);
}

void DocWriter::points(std::string_view key, std::vector<Eigen::Vector2d>& values, std::size_t min_count,
                       std::size_t max_count, std::string_view doc) {
  std::vector<std::string> items;
  for (const auto& p : values) items.push_back("[" + format_number(p.x()) + ", " + format_number(p.y()) + "]");
  row(key, "list of " + count_text(min_count, max_count) + " points [x, y]", list_text(items), "finite numbers (m)",
      doc);
}

void DocWriter::number_map(std::string_view key, std::map<std::string, double>&, std::string_view doc) {
  row(key, "map of names to numbers", "{}", "any names", doc);
}

void DocWriter::section(std::string_view key, std::string_view doc, const Body& body) {
  out_ += "| **`" + path_of(key) + "`** | section | | | " + std::string(doc) + " |\n";
  const std::string saved = prefix_;
  prefix_ = path_of(key);
  body(*this);
  prefix_ = saved;
}

void DocWriter::list(std::string_view key, std::string_view doc, ListAccess& items, std::size_t min_count,
                     std::size_t max_count) {
  out_ += "| **`" + path_of(key) + "`** | list of " + count_text(min_count, max_count) + " maps | `[]` | | " +
          std::string(doc) + " |\n";
  const std::string saved = prefix_;
  prefix_ = path_of(key) + "[]";
  items.resize(1);
  items.visit(0, *this);
  prefix_ = saved;
}

}  // namespace protean::sim::scenario
