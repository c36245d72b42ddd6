#pragma once
// The top-down trajectory image (the paper's figures 7, 8 and 10): the workspace with a
// metric grid and a scale bar, real obstacles filled, friction patches tinted, the
// patrol contour dotted, waypoints marked, the cross-section and P, the FTOs where they
// appeared, and the laps as polylines in distinct colours with a legend; or the path
// coloured by wheel slip with a colour bar.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/canvas_2d.hpp"
#include "render/image.hpp"

namespace protean::render {

struct PlotLap {
  int index = 0;  ///< 1-based lap number; 0 for the part outside any lap
  std::vector<Eigen::Vector2d> points_m;
  std::vector<double> slip;  ///< per point, |slip ratio| (for the slip overlay)
  std::string label;         ///< the legend's text; empty: "lap N"
};

struct PlotFto {
  int index = 0;
  std::vector<Eigen::Vector2d> polygon_m;
};

struct TrajectoryPlotData {
  std::string title;
  Eigen::Vector2d workspace_min_m{0, 0};
  Eigen::Vector2d workspace_max_m{12, 12};
  bool workspace_walls = false;                           ///< the border is a wall
  std::vector<std::vector<Eigen::Vector2d>> obstacles_m;  ///< footprints
  std::vector<std::vector<Eigen::Vector2d>> patches_m;
  std::vector<double> patch_friction;
  std::vector<Eigen::Vector2d> waypoints_m;
  bool loop = true;
  Eigen::Vector2d cross_point_m{4, 1};
  int cross_axis = 0;  ///< 0: the line x = P.x; 1: y = P.y
  std::vector<PlotFto> ftos;
  std::vector<PlotLap> laps;
};

struct TrajectoryPlotOptions {
  int width_px = 1200;
  int height_px = 1200;
  bool fto_labels = false;
  bool slip_overlay = false;
  double slip_full_scale = 0.5;  ///< |slip| drawn with the colour bar's top colour
  int supersample = 2;
};

Image plot_trajectory(const TrajectoryPlotData& data, const TrajectoryPlotOptions& options);

/// Where plot_trajectory puts the world (for tests and overlays).
WorldView trajectory_plot_view(const TrajectoryPlotData& data, const TrajectoryPlotOptions& options);

/// The colours of the plot, so tests can look for them.
namespace palette {
inline constexpr Rgba kBackground{255, 255, 255, 255};
inline constexpr Rgba kObstacle{90, 90, 96, 255};
inline constexpr Rgba kFto{220, 30, 30, 255};
Rgba lap(int index);         ///< distinct colours for laps 1, 2, ...
Rgba slip(double fraction);  ///< 0 blue ... 1 red
}  // namespace palette

}  // namespace protean::render
