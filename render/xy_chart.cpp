#include "render/xy_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/canvas_2d.hpp"
#include "render/trajectory_plot.hpp"

namespace protean::render {

namespace {
std::string format(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // no "-0" tick
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

double nice_step(double span) {
  const double raw = span / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10.0 * power;
}
}  // namespace

ChartSeries sorted_by_x(const ChartSeries& series) {
  std::vector<std::size_t> order(series.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return series.points[a].x() < series.points[b].x(); });
  ChartSeries sorted{series.name, {}, {}};
  for (const auto k : order) {
    sorted.points.push_back(series.points[k]);
    if (k < series.labels.size()) sorted.labels.push_back(series.labels[k]);
  }
  return sorted;
}

Image plot_chart(const ChartSpec& spec) {
  Canvas2D canvas(spec.width_px, spec.height_px, 2);
  canvas.clear(palette::kBackground);
  const Rgba text{30, 30, 30, 255};
  const double w = spec.width_px;
  const double h = spec.height_px;
  const double s = std::max(1.0, std::min(w, h) / 450.0);
  Eigen::Vector2d lo(1e300, 1e300);
  Eigen::Vector2d hi(-1e300, -1e300);
  for (const auto& series : spec.series) {
    for (const auto& p : series.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  lo.y() = std::min(lo.y(), 0.0);
  const Eigen::Vector2d pad = 0.08 * (hi - lo).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  lo -= pad;
  hi += pad;
  const double left = 0.12 * w;
  // The legend gets the room its longest name needs (up to nearly half the width).
  double widest = 0.0;
  for (const auto& series : spec.series) widest = std::max(widest, canvas.text_width(series.name, s));
  const double right = w - std::min(0.45 * w, std::max(0.2 * w, widest + 0.1 * w));
  const double top = 0.1 * h;
  const double bottom = h - 0.12 * h;
  auto px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(left + (p.x() - lo.x()) / (hi.x() - lo.x()) * (right - left),
                           bottom - (p.y() - lo.y()) / (hi.y() - lo.y()) * (bottom - top));
  };
  const Rgba axis{60, 60, 60, 255};
  const Rgba grid{225, 225, 225, 255};
  const double xs = nice_step(hi.x() - lo.x());
  for (double x = std::ceil(lo.x() / xs) * xs; x <= hi.x(); x += xs) {
    canvas.polyline({px({x, lo.y()}), px({x, hi.y()})}, grid, s);
    canvas.text(px({x, lo.y()}) + Eigen::Vector2d(-4 * s, 5 * s), format(x), text, s);
  }
  const double ys = nice_step(hi.y() - lo.y());
  for (double y = std::ceil(lo.y() / ys) * ys; y <= hi.y(); y += ys) {
    canvas.polyline({px({lo.x(), y}), px({hi.x(), y})}, grid, s);
    canvas.text(px({lo.x(), y}) + Eigen::Vector2d(-canvas.text_width(format(y), s) - 6 * s, -3 * s), format(y), text,
                s);
  }
  canvas.polyline({{left, top}, {left, bottom}, {right, bottom}}, axis, 1.5 * s);
  canvas.text({left, 0.03 * h}, spec.title, text, 1.3 * s);
  canvas.text({0.5 * (left + right) - 0.5 * canvas.text_width(spec.x_label, s), bottom + 20 * s}, spec.x_label, text,
              s);
  canvas.text({0.01 * w, top - 14 * s}, spec.y_label, text, s);
  double ly = top;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const auto& series = spec.series[k];
    const Rgba colour = palette::lap(static_cast<int>(k) + 1);
    std::vector<Eigen::Vector2d> line;
    for (const auto& p : series.points) line.push_back(px(p));
    canvas.polyline(line, colour, 1.5 * s);
    for (std::size_t i = 0; i < line.size(); ++i) {
      canvas.disc(line[i], 3.5 * s, colour);
      if (i < series.labels.size()) canvas.text(line[i] + Eigen::Vector2d(5 * s, -10 * s), series.labels[i], text, s);
    }
    canvas.polyline({{right + 0.02 * w, ly + 4 * s}, {right + 0.06 * w, ly + 4 * s}}, colour, 2 * s);
    canvas.text({right + 0.07 * w, ly}, series.name, text, s);
    ly += 14 * s;
  }
  return canvas.finish();
}

}  // namespace protean::render
