#pragma once
// 2D drawing in the final image's pixel coordinates (x right, y down), supersampled for
// antialiasing; and the world-to-pixel mapping of a plot area with the world's aspect
// ratio kept.
//
// Drawing calls only record coloured triangles; finish() rasterises them with OpenGL
// (OSMesa) in horizontal strips of the supersampled image, so a large image never needs
// a full-size supersampled buffer (first touching that much fresh memory would cost more
// than drawing it).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/image.hpp"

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
  /// Text (UTF-8, DejaVu Sans) with the top of its capitals at `at_px.y()` and its left
  /// end at `at_px.x()`; `scale` 1 makes capitals 7 px tall. Text is drawn over
  /// everything else, at the final resolution (render/font.hpp).
  void text(const Eigen::Vector2d& at_px, const std::string& text, Rgba colour, double scale = 2.0);
  double text_width(const std::string& text, double scale = 2.0) const;

  /// Rasterises what was drawn and returns the antialiased image.
  Image finish();

  std::size_t triangle_count() const { return vertices_.size() / 3; }

 private:
  struct Vertex {
    float x, y;
    Rgba colour;
  };
  void triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Rgba colour);
  void quad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d,
            Rgba colour);
  int width_;
  int height_;
  int supersample_;
  Rgba background_{255, 255, 255, 255};
  std::vector<Vertex> vertices_;  ///< triangles in drawing order
  struct Text {
    Eigen::Vector2d at_px;
    std::string text;
    Rgba colour;
    double scale;
  };
  std::vector<Text> texts_;
  /// The em that makes capitals 7 px tall at scale 1 (DejaVu Sans: caps are 0.73 em).
  static constexpr double kEmPerScale = 9.6;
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
