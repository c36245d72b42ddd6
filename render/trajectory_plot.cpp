#include "render/trajectory_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/canvas_2d.hpp"

namespace protean::render {

namespace palette {

Rgba lap(int index) {
  static constexpr Rgba kColours[] = {
      {31, 119, 180, 255}, {44, 160, 44, 255},   {255, 127, 14, 255}, {148, 103, 189, 255}, {23, 190, 207, 255},
      {140, 86, 75, 255},  {227, 119, 194, 255}, {188, 189, 34, 255}, {0, 0, 128, 255},     {0, 128, 128, 255}};
  if (index <= 0) return {170, 170, 170, 255};
  return kColours[(index - 1) % 10];
}

Rgba slip(double f) {
  f = std::clamp(f, 0.0, 1.0);
  // blue -> green -> yellow -> red
  const double r = std::clamp(2.0 * f, 0.0, 1.0);
  const double g = f < 0.5 ? 0.4 + 1.2 * f : 1.0 - 2.0 * (f - 0.5);
  const double b = std::clamp(1.0 - 2.0 * f, 0.0, 1.0);
  return {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * std::clamp(g, 0.0, 1.0)),
          static_cast<std::uint8_t>(255 * b), 255};
}

}  // namespace palette

namespace {

constexpr Rgba kGrid{225, 225, 225, 255};
constexpr Rgba kFrame{60, 60, 60, 255};
constexpr Rgba kText{30, 30, 30, 255};
constexpr Rgba kContour{120, 120, 120, 255};
constexpr Rgba kWaypoint{0, 0, 0, 255};
constexpr Rgba kCross{200, 0, 160, 255};

std::string format(double value, const char* pattern) {
  if (std::abs(value) < 1e-12) value = 0.0;  // no "-0" label (a tick computed as -0.0 or -1e-17)
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

/// A round grid step giving about `target` lines across `span`.
double grid_step(double span, double target) {
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10.0 * power;
}

}  // namespace

namespace {
double margin_of(const TrajectoryPlotOptions& o) { return 0.07 * std::min(o.width_px, o.height_px); }
double legend_width_of(const TrajectoryPlotOptions& o) { return (o.slip_overlay ? 0.12 : 0.14) * o.width_px; }
}  // namespace

WorldView trajectory_plot_view(const TrajectoryPlotData& data, const TrajectoryPlotOptions& options) {
  const double margin = margin_of(options);
  return WorldView(data.workspace_min_m, data.workspace_max_m, {margin, margin},
                   {options.width_px - margin - legend_width_of(options), options.height_px - margin});
}

Image plot_trajectory(const TrajectoryPlotData& data, const TrajectoryPlotOptions& options) {
  Canvas2D canvas(options.width_px, options.height_px, options.supersample);
  canvas.clear(palette::kBackground);
  const double w = options.width_px;
  const double h = options.height_px;
  const double text_scale = std::max(1.0, std::min(w, h) / 500.0);
  const double margin = margin_of(options);
  const double legend_width = legend_width_of(options);
  const WorldView view = trajectory_plot_view(data, options);
  const double line_px = std::max(1.0, std::min(w, h) / 600.0);

  // Grid, with metre labels.
  const Eigen::Vector2d size = data.workspace_max_m - data.workspace_min_m;
  const double step = grid_step(std::max(size.x(), size.y()), 12.0);
  for (double x = std::ceil(data.workspace_min_m.x() / step) * step; x <= data.workspace_max_m.x() + 1e-9; x += step) {
    canvas.polyline(view.path_px({{x, data.workspace_min_m.y()}, {x, data.workspace_max_m.y()}}), kGrid, line_px);
    const auto p = view.to_px({x, data.workspace_min_m.y()});
    canvas.text({p.x() - 4 * text_scale, p.y() + 4 * text_scale}, format(x, "%g"), kText, text_scale);
  }
  for (double y = std::ceil(data.workspace_min_m.y() / step) * step; y <= data.workspace_max_m.y() + 1e-9; y += step) {
    canvas.polyline(view.path_px({{data.workspace_min_m.x(), y}, {data.workspace_max_m.x(), y}}), kGrid, line_px);
    const auto p = view.to_px({data.workspace_min_m.x(), y});
    const std::string label = format(y, "%g");
    canvas.text({p.x() - canvas.text_width(label, text_scale) - 4 * text_scale, p.y() - 3 * text_scale}, label, kText,
                text_scale);
  }
  const std::vector<Eigen::Vector2d> frame{data.workspace_min_m,
                                           {data.workspace_max_m.x(), data.workspace_min_m.y()},
                                           data.workspace_max_m,
                                           {data.workspace_min_m.x(), data.workspace_max_m.y()}};
  canvas.polyline(view.path_px(frame), data.workspace_walls ? palette::kObstacle : kFrame,
                  data.workspace_walls ? 4 * line_px : line_px, true);

  for (std::size_t i = 0; i < data.patches_m.size(); ++i) {
    canvas.polygon(view.path_px(data.patches_m[i]), {120, 180, 255, 70});
    const auto p = view.to_px(data.patches_m[i].front());
    canvas.text({p.x() + 3, p.y() - 12 * text_scale}, "mu " + format(data.patch_friction[i], "%.2f"),
                {40, 90, 170, 255}, text_scale);
  }
  for (const auto& obstacle : data.obstacles_m) canvas.polygon(view.path_px(obstacle), palette::kObstacle);

  // The patrol contour, dotted, and the waypoints.
  if (data.waypoints_m.size() > 1) {
    canvas.dashed(view.path_px(data.waypoints_m), kContour, line_px, 3 * line_px, 4 * line_px, data.loop);
  }
  // Cross-section through P.
  const double span = 0.08 * std::max(size.x(), size.y());
  const Eigen::Vector2d along = data.cross_axis == 0 ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
  canvas.polyline(view.path_px({data.cross_point_m - span * along, data.cross_point_m + span * along}), kCross,
                  1.5 * line_px);

  // Laps (or slip).
  for (const auto& lap : data.laps) {
    const auto px = view.path_px(lap.points_m);
    if (options.slip_overlay && !lap.slip.empty() && lap.slip.size() == lap.points_m.size()) {
      for (std::size_t i = 1; i < px.size(); ++i) {
        canvas.polyline({px[i - 1], px[i]}, palette::slip(lap.slip[i] / options.slip_full_scale), 1.5 * line_px);
      }
    } else {
      canvas.polyline(px, palette::lap(lap.index), 1.5 * line_px);
    }
  }
  // FTOs where they appeared.
  for (const auto& fto : data.ftos) {
    auto px = view.path_px(fto.polygon_m);
    if (fto.polygon_m.size() == 4 && (fto.polygon_m[0] - fto.polygon_m[3]).norm() < 0.05) {
      // A thin segment: draw its centre line wide enough to see.
      canvas.polyline({0.5 * (px[0] + px[3]), 0.5 * (px[1] + px[2])}, palette::kFto, 2.5 * line_px);
    } else {
      canvas.polygon(px, {220, 30, 30, 60});
      canvas.polyline(px, palette::kFto, 1.5 * line_px, true);
    }
    if (options.fto_labels) {
      canvas.text(px[1] + Eigen::Vector2d(3, 3), std::to_string(fto.index), palette::kFto, 0.8 * text_scale);
    }
  }
  for (const auto& waypoint : data.waypoints_m) canvas.disc(view.to_px(waypoint), 3.5 * line_px, kWaypoint);
  canvas.disc(view.to_px(data.cross_point_m), 4 * line_px, kCross);
  canvas.text(view.to_px(data.cross_point_m) + Eigen::Vector2d(6 * line_px, 2 * line_px), "P", kCross, text_scale);

  // Title and scale bar.
  canvas.text({margin, 0.35 * margin}, data.title, kText, 1.3 * text_scale);
  const double bar_m = grid_step(std::max(size.x(), size.y()), 6.0);
  const Eigen::Vector2d bar_start(margin, h - 0.45 * margin);
  canvas.rectangle(bar_start, bar_start + Eigen::Vector2d(bar_m * view.px_per_m(), 3 * line_px), kFrame);
  canvas.text(bar_start + Eigen::Vector2d(bar_m * view.px_per_m() + 8, -4 * text_scale), format(bar_m, "%g m"), kText,
              text_scale);

  // Legend.
  const double lx = w - margin - legend_width + 0.1 * legend_width;
  double ly = margin;
  const double row = 12 * text_scale;
  bool has_slip = false;
  for (const auto& lap : data.laps)
    has_slip = has_slip || (!lap.slip.empty() && lap.slip.size() == lap.points_m.size());
  if (options.slip_overlay && has_slip) {
    canvas.text({lx, ly}, "|slip ratio|", kText, text_scale);
    ly += row * 1.3;
    const double bar_h = 0.4 * h;
    for (int i = 0; i < 100; ++i) {
      const double f0 = 1.0 - i / 100.0;
      canvas.rectangle({lx, ly + bar_h * i / 100.0}, {lx + 0.15 * legend_width, ly + bar_h * (i + 1) / 100.0},
                       palette::slip(f0));
    }
    canvas.text({lx + 0.2 * legend_width, ly}, format(options.slip_full_scale, ">= %.2f"), kText, text_scale);
    canvas.text({lx + 0.2 * legend_width, ly + bar_h - row}, "0", kText, text_scale);
  } else {
    int shown = 0;
    for (const auto& lap : data.laps) {
      if (lap.index <= 0) continue;
      if (++shown > 12) {
        canvas.text({lx, ly}, "...", kText, text_scale);
        ly += row;
        break;
      }
      canvas.polyline({{lx, ly + 0.4 * row}, {lx + 0.25 * legend_width, ly + 0.4 * row}}, palette::lap(lap.index),
                      2 * line_px);
      canvas.text({lx + 0.3 * legend_width, ly}, lap.label.empty() ? "lap " + std::to_string(lap.index) : lap.label,
                  kText, text_scale);
      ly += row;
    }
    ly += 0.5 * row;
    canvas.polyline({{lx, ly + 0.4 * row}, {lx + 0.25 * legend_width, ly + 0.4 * row}}, palette::kFto, 2.5 * line_px);
    canvas.text({lx + 0.3 * legend_width, ly}, "FTO", kText, text_scale);
    ly += row;
    canvas.rectangle({lx, ly}, {lx + 0.25 * legend_width, ly + 0.8 * row}, palette::kObstacle);
    canvas.text({lx + 0.3 * legend_width, ly}, "obstacle", kText, text_scale);
    ly += row;
    canvas.dashed({{lx, ly + 0.4 * row}, {lx + 0.25 * legend_width, ly + 0.4 * row}}, kContour, line_px, 3 * line_px,
                  4 * line_px);
    canvas.text({lx + 0.3 * legend_width, ly}, "contour", kText, text_scale);
    ly += row;
    canvas.polyline({{lx + 0.12 * legend_width, ly}, {lx + 0.12 * legend_width, ly + 0.8 * row}}, kCross,
                    1.5 * line_px);
    canvas.text({lx + 0.3 * legend_width, ly}, "cross-section", kText, text_scale);
  }
  return canvas.finish();
}

}  // namespace protean::render
