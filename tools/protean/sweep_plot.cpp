#include "tools/protean/sweep_plot.hpp"

#include <charconv>
#include <map>
#include <optional>

#include "render/xy_chart.hpp"

namespace protean::tools {

namespace {

std::optional<double> number_of(const std::string& yaml) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(yaml.data(), yaml.data() + yaml.size(), value);
  if (error != std::errc() || end != yaml.data() + yaml.size()) return std::nullopt;
  return value;
}

std::string file_part(std::string text) {
  for (char& c : text) {
    if (c == '.' || c == '/' || c == ' ') c = '_';
  }
  return text;
}

}  // namespace

std::vector<std::filesystem::path> plot_sweep(const std::vector<sim::scenario::SweepParameter>& parameters,
                                              const std::vector<SweepRow>& rows,
                                              const std::vector<std::string>& metrics,
                                              const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> written;
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    bool numeric = true;
    for (const auto& v : parameters[p].values) numeric = numeric && number_of(v.yaml).has_value();
    if (!numeric) continue;
    for (const auto& metric : metrics) {
      // Series: the other parameters' values; points: this one's, averaged over seeds.
      std::map<std::string, std::map<double, std::pair<double, int>>> series;
      for (const auto& row : rows) {
        const auto y = summary_number(row.summary, metric);
        if (!y) continue;
        std::string name;
        for (std::size_t q = 0; q < parameters.size(); ++q) {
          if (q != p) name += (name.empty() ? "" : ", ") + parameters[q].key + "=" + row.run.values[q];
        }
        auto& point = series[name][*number_of(row.run.values[p])];
        point.first += *y;
        point.second += 1;
      }
      if (series.empty()) continue;
      render::ChartSpec chart;
      chart.title = metric + " against " + parameters[p].key + " (mean over seeds)";
      chart.x_label = parameters[p].key;
      chart.y_label = metric;
      for (const auto& [name, points] : series) {
        render::ChartSeries s{name.empty() ? metric : name, {}, {}};
        for (const auto& [x, sum] : points) s.points.emplace_back(x, sum.first / sum.second);
        chart.series.push_back(std::move(s));
      }
      const auto file = dir / ("plot-" + file_part(metric) + "-vs-" + file_part(parameters[p].key) + ".png");
      render::write_png(file, render::plot_chart(chart));
      written.push_back(file);
    }
  }
  return written;
}

}  // namespace protean::tools
