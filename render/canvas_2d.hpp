#pragma once
// 2D drawing on an offscreen OpenGL context, in the final image's pixel coordinates
// (x right, y down), supersampled for antialiasing; and the world-to-pixel mapping of
// a plot area with the world's aspect ratio kept.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/offscreen_context.hpp"

namespace protean::render {

class Canvas2D {
 public:
  Canvas2D(int width_px, int height_px, int supersample = 2);

  int width() const { return width_; }
  int height() const { return height_; }

  void clear(Rgba colour);
  void polyline(const std::vector<Eigen::Vector2d>& points_px, Rgba colour, double width_px, bool closed = false);
  void dashed(const std::vector<Eigen::Vector2d>& points_px, Rgba colour, double width_px, double dash_px,
              double gap_px, bool closed = false);
  void polygon(const std::vector<Eigen::Vector2d>& points_px, Rgba colour);  ///< filled, convex or not
  void rectangle(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px, Rgba colour);
  void disc(const Eigen::Vector2d& centre_px, double radius_px, Rgba colour);
  /// Text with its top-left corner at `at_px`; `scale` 1 is about 7 px per line.
  void text(const Eigen::Vector2d& at_px, const std::string& text, Rgba colour, double scale = 2.0);
  double text_width(const std::string& text, double scale = 2.0) const;

  /// Finishes drawing and returns the antialiased image.
  Image finish();

 private:
  void colour(Rgba c) const;
  int width_;
  int height_;
  int supersample_;
  OffscreenContext context_;
};

/// Maps a world rectangle into a pixel rectangle, same scale on both axes, centred.
class WorldView {
 public:
  WorldView(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max, const Eigen::Vector2d& px_min,
            const Eigen::Vector2d& px_max);
  Eigen::Vector2d to_px(const Eigen::Vector2d& world) const;
  std::vector<Eigen::Vector2d> path_px(const std::vector<Eigen::Vector2d>& world) const;
  double px_per_m() const { return scale_; }

 private:
  Eigen::Vector2d world_min_;
  Eigen::Vector2d origin_px_;
  double scale_;
};

}  // namespace protean::render
