#include "render/canvas_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "controllers/geometry/polygon.hpp"
#include "render/font.hpp"
#include "render/gl_api.hpp"
#include "render/offscreen_context.hpp"

namespace protean::render {

Canvas2D::Canvas2D(int width_px, int height_px, int supersample)
    : width_(width_px), height_(height_px), supersample_(supersample) {
  if (width_px <= 0 || height_px <= 0 || supersample < 1 || supersample > 4) {
    throw std::runtime_error("canvas: size " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                             " with supersampling " + std::to_string(supersample) + " is not drawable");
  }
}

void Canvas2D::triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, Rgba colour) {
  for (const Eigen::Vector2d* p : {&a, &b, &c}) {
    vertices_.push_back({static_cast<float>(p->x()), static_cast<float>(p->y()), colour});
  }
}

void Canvas2D::quad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d, Rgba colour) {
  triangle(a, b, c, colour);
  triangle(a, c, d, colour);
}

void Canvas2D::clear(Rgba c) {
  background_ = c;
  vertices_.clear();
}

namespace {

/// Drops the points of an open path that lie within `tolerance` of the straight segment
/// joining the points kept around them (greedy, looking at most `max_run` points ahead):
/// a recorded path has about a point per pixel, and most of them add nothing visible.
std::vector<Eigen::Vector2d> simplify(const std::vector<Eigen::Vector2d>& points, double tolerance) {
  constexpr std::size_t kMaxRun = 64;
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> kept{points.front()};
  std::size_t anchor = 0;
  auto within = [&](std::size_t from, std::size_t to) {
    const Eigen::Vector2d a = points[from];
    const Eigen::Vector2d d = points[to] - a;
    const double length2 = d.squaredNorm();
    for (std::size_t k = from + 1; k < to; ++k) {
      const Eigen::Vector2d r = points[k] - a;
      const double t = length2 > 0.0 ? std::clamp(r.dot(d) / length2, 0.0, 1.0) : 0.0;
      if ((r - t * d).squaredNorm() > tolerance * tolerance) return false;
    }
    return true;
  };
  for (std::size_t i = 2; i < points.size(); ++i) {
    if (i - anchor > kMaxRun || !within(anchor, i)) {
      anchor = i - 1;
      kept.push_back(points[anchor]);
    }
  }
  kept.push_back(points.back());
  return kept;
}

}  // namespace

void Canvas2D::polyline(const std::vector<Eigen::Vector2d>& points_px, Rgba c, double width_px, bool closed) {
  if (points_px.size() < 2) return;
  // Thick lines as a quad per segment: uniform on every driver. Short paths get round
  // joints; long ones (recorded paths, about a point per pixel) are simplified first to a
  // tenth of the line's width (at most a quarter of a pixel): invisible, and several times
  // fewer triangles, with each joint's outer wedge filled.
  const bool long_path = points_px.size() >= 200;
  const std::vector<Eigen::Vector2d> points =
      long_path && !closed ? simplify(points_px, std::min(0.25, 0.1 * width_px)) : points_px;
  const double half = 0.5 * width_px;
  const std::size_t n = closed ? points.size() : points.size() - 1;
  std::optional<Eigen::Vector2d> previous_normal;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    const Eigen::Vector2d d = b - a;
    const double length = d.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()) / length * half;
    if (long_path && previous_normal) {
      triangle(a, a + *previous_normal, a + normal, c);
      triangle(a, a - *previous_normal, a - normal, c);
    }
    quad(a + normal, b + normal, b - normal, a - normal, c);
    previous_normal = normal;
  }
  if (width_px > 1.5 && !long_path) {
    for (std::size_t i = 1; i + (closed ? 0 : 1) < points.size(); ++i) disc(points[i], half, c);
  }
}

void Canvas2D::dashed(const std::vector<Eigen::Vector2d>& points, Rgba c, double width_px, double dash_px,
                      double gap_px, bool closed) {
  if (points.size() < 2) return;
  // Dash k covers [k period, k period + dash) of the distance along the path; each
  // segment draws the pieces of the dashes it overlaps (no accumulated phase to drift).
  const double period = dash_px + gap_px;
  const std::size_t n = closed ? points.size() : points.size() - 1;
  double s0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = points[i];
    const Eigen::Vector2d b = points[(i + 1) % points.size()];
    const double length = (b - a).norm();
    const double s1 = s0 + length;
    if (length > 1e-9) {
      for (auto k = static_cast<long long>(std::floor(s0 / period)); static_cast<double>(k) * period < s1; ++k) {
        const double from = std::max(s0, static_cast<double>(k) * period);
        const double to = std::min(s1, static_cast<double>(k) * period + dash_px);
        if (to > from)
          polyline({a + (b - a) * ((from - s0) / length), a + (b - a) * ((to - s0) / length)}, c, width_px);
      }
    }
    s0 = s1;
  }
}

void Canvas2D::polygon(const std::vector<Eigen::Vector2d>& points, Rgba c) {
  if (points.size() < 3) return;
  for (const auto& t : controllers::geometry::triangulate(points))
    triangle(points[t[0]], points[t[1]], points[t[2]], c);
}

void Canvas2D::rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgba c) {
  quad(a, {b.x(), a.y()}, b, {a.x(), b.y()}, c);
}

void Canvas2D::disc(const Eigen::Vector2d& centre, double radius, Rgba c) {
  constexpr int kSegments = 20;
  Eigen::Vector2d previous = centre + Eigen::Vector2d(radius, 0.0);
  for (int i = 1; i <= kSegments; ++i) {
    const double angle = 2.0 * M_PI * i / kSegments;
    const Eigen::Vector2d next = centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    triangle(centre, previous, next, c);
    previous = next;
  }
}

void Canvas2D::text(const Eigen::Vector2d& at, const std::string& text, Rgba c, double scale) {
  texts_.push_back({at, text, c, scale});
}

double Canvas2D::text_width(const std::string& text, double scale) const {
  return Font::sans().width_px(text, kEmPerScale * scale);
}

Image Canvas2D::finish() {
  // Strips of the supersampled image at most kStripPixels large (2 MB: no slower than
  // larger ones, and less memory), each rasterising only the triangles that reach
  // into it, in drawing order (blending is order-dependent).
  constexpr long long kStripPixels = 1LL << 19;
  const int ss = supersample_;
  const int wide = width_ * ss;
  const int strip_rows = static_cast<int>(std::clamp<long long>(kStripPixels / wide / ss, 1, height_));
  OffscreenContext context(wide, strip_rows * ss, false);
  gl::api().Disable(GL_DEPTH_TEST);
  gl::api().Enable(GL_BLEND);
  gl::api().BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl::api().MatrixMode(GL_MODELVIEW);
  gl::api().LoadIdentity();
  gl::api().EnableClientState(GL_VERTEX_ARRAY);
  gl::api().EnableClientState(GL_COLOR_ARRAY);
  gl::api().ClearColor(background_.r / 255.0f, background_.g / 255.0f, background_.b / 255.0f, background_.a / 255.0f);

  Image image;
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  // Triangles bucketed by the strips they reach into (in drawing order within each, as
  // blending needs), so that each strip draws one contiguous range: OpenGL uploads a
  // client array by the range drawn.
  const int strips = (height_ + strip_rows - 1) / strip_rows;
  auto strip_span = [&](const Vertex* v) {
    const float low = std::min({v[0].y, v[1].y, v[2].y}) - 1.0f;
    const float high = std::max({v[0].y, v[1].y, v[2].y}) + 1.0f;
    const int first = std::clamp(static_cast<int>(std::floor(low / static_cast<float>(strip_rows))), 0, strips);
    const int last = std::clamp(static_cast<int>(std::floor(high / static_cast<float>(strip_rows))), -1, strips - 1);
    return std::pair{first, last};
  };
  std::vector<std::size_t> strip_start(static_cast<std::size_t>(strips) + 1, 0);
  for (std::size_t i = 0; i + 2 < vertices_.size(); i += 3) {
    const auto [first, last] = strip_span(&vertices_[i]);
    for (int k = first; k <= last; ++k) strip_start[static_cast<std::size_t>(k) + 1] += 3;
  }
  for (int k = 0; k < strips; ++k) strip_start[k + 1] += strip_start[k];
  std::vector<Vertex> bucketed(strip_start.back());
  std::vector<std::size_t> fill(strip_start.begin(), strip_start.end() - 1);
  for (std::size_t i = 0; i + 2 < vertices_.size(); i += 3) {
    const auto [first, last] = strip_span(&vertices_[i]);
    for (int k = first; k <= last; ++k) {
      std::copy_n(&vertices_[i], 3, &bucketed[fill[k]]);
      fill[k] += 3;
    }
  }
  if (!bucketed.empty()) {
    gl::api().VertexPointer(2, GL_FLOAT, sizeof(Vertex), &bucketed.data()->x);
    gl::api().ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &bucketed.data()->colour);
  }
  for (int k = 0; k < strips; ++k) {
    const int top = k * strip_rows;
    const int rows = std::min(strip_rows, height_ - top);
    gl::api().Viewport(0, 0, wide, rows * ss);
    gl::api().MatrixMode(GL_PROJECTION);
    gl::api().LoadIdentity();
    gl::api().Ortho(0.0, width_, top + rows, top, -1.0, 1.0);
    gl::api().Clear(GL_COLOR_BUFFER_BIT);
    const std::size_t count = strip_start[k + 1] - strip_start[k];
    if (count > 0) gl::api().DrawArrays(GL_TRIANGLES, static_cast<GLint>(strip_start[k]), static_cast<GLsizei>(count));
    gl::api().Finish();
    downsample_gl_rows(context.pixels(), wide, rows * ss, ss, image, top);
  }
  gl::api().DisableClientState(GL_COLOR_ARRAY);
  gl::api().DisableClientState(GL_VERTEX_ARRAY);
  // Text last, at the final resolution: the glyphs are anti-aliased by the rasteriser.
  const Font& font = Font::sans();
  for (const auto& t : texts_) {
    const double em = kEmPerScale * t.scale;
    font.draw(image, t.at_px.x(), t.at_px.y() + font.cap_height_px(em), t.text, t.colour, em);
  }
  return image;
}

WorldView::WorldView(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max, const Eigen::Vector2d& px_min,
                     const Eigen::Vector2d& px_max)
    : world_min_(world_min) {
  const Eigen::Vector2d world_size = world_max - world_min;
  const Eigen::Vector2d px_size = px_max - px_min;
  scale_ = std::min(px_size.x() / world_size.x(), px_size.y() / world_size.y());
  // Centre the world in the pixel box; y flips (world up, pixels down).
  origin_px_ = Eigen::Vector2d(px_min.x() + 0.5 * (px_size.x() - scale_ * world_size.x()),
                               px_max.y() - 0.5 * (px_size.y() - scale_ * world_size.y()));
}

Eigen::Vector2d WorldView::to_px(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d d = world - world_min_;
  return {origin_px_.x() + scale_ * d.x(), origin_px_.y() - scale_ * d.y()};
}

std::vector<Eigen::Vector2d> WorldView::path_px(const std::vector<Eigen::Vector2d>& world) const {
  std::vector<Eigen::Vector2d> px;
  px.reserve(world.size());
  for (const auto& p : world) px.push_back(to_px(p));
  return px;
}

}  // namespace protean::render
