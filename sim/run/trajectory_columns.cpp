#include "sim/run/trajectory_columns.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace protean::sim {

std::vector<std::vector<double>> read_csv_columns(const std::filesystem::path& file,
                                                  const std::vector<std::string>& names) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + " is empty");
  // Which output column each header column feeds (or none).
  std::vector<int> feeds;
  std::string_view header(line);
  while (true) {
    const auto comma = header.find(',');
    const auto name = header.substr(0, comma);
    const auto it = std::find(names.begin(), names.end(), name);
    feeds.push_back(it == names.end() ? -1 : static_cast<int>(it - names.begin()));
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  std::size_t last = 0;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto at = std::find(feeds.begin(), feeds.end(), static_cast<int>(k));
    if (at == feeds.end()) throw std::runtime_error(file.string() + " has no column '" + names[k] + "'");
    last = std::max(last, static_cast<std::size_t>(at - feeds.begin()));
  }
  std::vector<std::vector<double>> columns(names.size());
  std::vector<double> row(names.size());
  while (std::getline(in, line)) {
    std::string_view rest(line);
    std::size_t c = 0;
    for (; c <= last; ++c) {
      const auto comma = rest.find(',');
      if (feeds[c] >= 0) {
        const auto cell = rest.substr(0, comma);
        double value = std::nan("");
        std::from_chars(cell.data(), cell.data() + cell.size(), value);
        row[static_cast<std::size_t>(feeds[c])] = value;
      }
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (c < last) continue;  // a short row
    for (std::size_t k = 0; k < names.size(); ++k) columns[k].push_back(row[k]);
  }
  return columns;
}

}  // namespace protean::sim
