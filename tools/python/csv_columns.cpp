#include "tools/python/csv_columns.hpp"

#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/text/number_format.hpp"

namespace protean::python {

namespace {

/// The fields of one CSV record starting at `pos` (which moves past it).
std::vector<std::string> next_record(const std::string& text, std::size_t& pos) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (; pos < text.size(); ++pos) {
    const char c = text[pos];
    if (quoted) {
      if (c == '"' && pos + 1 < text.size() && text[pos + 1] == '"') {
        fields.back() += '"';
        ++pos;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++pos;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

/// Our files spell non-finite values nan, inf and -inf (trajectory.csv) or YAML's .nan.
std::optional<double> cell_number(const std::string& cell) {
  if (cell == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (cell == "inf") return std::numeric_limits<double>::infinity();
  if (cell == "-inf") return -std::numeric_limits<double>::infinity();
  return sim::parse_number(cell);
}

}  // namespace

sim::TrajectoryTable read_csv_columns(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t pos = 0;
  sim::TrajectoryTable table;
  table.names = next_record(text, pos);
  const std::size_t width = table.names.size();
  std::vector<std::vector<std::string>> cells(width);
  for (int line = 2; pos < text.size(); ++line) {
    auto fields = next_record(text, pos);
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    if (fields.size() != width) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(width));
    }
    for (std::size_t c = 0; c < width; ++c) cells[c].push_back(std::move(fields[c]));
  }
  table.numbers.resize(width);
  table.text.resize(width);
  for (std::size_t c = 0; c < width; ++c) {
    std::vector<double> numbers;
    numbers.reserve(cells[c].size());
    bool numeric = true;
    for (const auto& cell : cells[c]) {
      if (cell.empty()) {
        numbers.push_back(std::numeric_limits<double>::quiet_NaN());
      } else if (const auto value = cell_number(cell)) {
        numbers.push_back(*value);
      } else {
        numeric = false;
        break;
      }
    }
    if (numeric) {
      table.numbers[c] = std::move(numbers);
    } else {
      table.text[c] = std::move(cells[c]);
    }
  }
  return table;
}

}  // namespace protean::python
