#pragma once
// A small XY chart (axes, ticks, labelled points joined per series), for study plots
// such as RMSD against MTBFTO over the paper's cases.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/image.hpp"

namespace protean::render {

struct ChartSeries {
  std::string name;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::string> labels;  ///< beside each point (may be empty)
};

struct ChartSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<ChartSeries> series;
  int width_px = 1000;
  int height_px = 700;
};

Image plot_chart(const ChartSpec& spec);

/// The series with its points (and their labels) in order of x, so the joined points
/// read left to right.
ChartSeries sorted_by_x(const ChartSeries& series);

}  // namespace protean::render
