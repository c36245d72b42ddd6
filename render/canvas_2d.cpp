#include "render/canvas_2d.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "controllers/geometry/polygon.hpp"

// stb_easy_font's functions are static; its own includes are already done above.
#include <math.h>
#include <stdlib.h>
namespace {
#include <stb_easy_font.h>
}  // namespace

namespace protean::render {

Canvas2D::Canvas2D(int width_px, int height_px, int supersample)
    : width_(width_px),
      height_(height_px),
      supersample_(supersample),
      context_(width_px * supersample, height_px * supersample, false) {
  glViewport(0, 0, width_px * supersample, height_px * supersample);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width_px, height_px, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void Canvas2D::colour(Rgba c) const { glColor4ub(c.r, c.g, c.b, c.a); }

void Canvas2D::clear(Rgba c) {
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas2D::polyline(const std::vector<Eigen::Vector2d>& points, Rgba c, double width_px, bool closed) {
  if (points.size() < 2) return;
  // Thick lines as quads per segment plus round-ish joints: uniform on every driver.
  colour(c);
  const double half = 0.5 * width_px;
  glBegin(GL_QUADS);
  const std::size_t n = closed ? points.size() : points.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    Eigen::Vector2d d = b - a;
    const double length = d.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()) / length * half;
    glVertex2d(a.x() + normal.x(), a.y() + normal.y());
    glVertex2d(b.x() + normal.x(), b.y() + normal.y());
    glVertex2d(b.x() - normal.x(), b.y() - normal.y());
    glVertex2d(a.x() - normal.x(), a.y() - normal.y());
  }
  glEnd();
  // Round joints where they show: wide lines with few, far-apart vertices.
  if (width_px > 1.5 && points.size() < 200) {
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
        if (to > from) polyline({a + (b - a) * ((from - s0) / length), a + (b - a) * ((to - s0) / length)}, c, width_px);
      }
    }
    s0 = s1;
  }
}

void Canvas2D::polygon(const std::vector<Eigen::Vector2d>& points, Rgba c) {
  if (points.size() < 3) return;
  colour(c);
  glBegin(GL_TRIANGLES);
  for (const auto& t : controllers::geometry::triangulate(points)) {
    for (const int i : t) glVertex2d(points[i].x(), points[i].y());
  }
  glEnd();
}

void Canvas2D::rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgba c) {
  colour(c);
  glBegin(GL_QUADS);
  glVertex2d(a.x(), a.y());
  glVertex2d(b.x(), a.y());
  glVertex2d(b.x(), b.y());
  glVertex2d(a.x(), b.y());
  glEnd();
}

void Canvas2D::disc(const Eigen::Vector2d& centre, double radius, Rgba c) {
  colour(c);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(centre.x(), centre.y());
  constexpr int kSegments = 20;
  for (int i = 0; i <= kSegments; ++i) {
    const double angle = 2.0 * M_PI * i / kSegments;
    glVertex2d(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle));
  }
  glEnd();
}

void Canvas2D::text(const Eigen::Vector2d& at, const std::string& text, Rgba c, double scale) {
  static thread_local std::vector<char> buffer(1 << 16);
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  colour(c);
  glPushMatrix();
  glTranslated(at.x(), at.y(), 0.0);
  glScaled(scale, scale, 1.0);
  glBegin(GL_QUADS);
  for (int i = 0; i < quads * 4; ++i) {
    const float* v = reinterpret_cast<const float*>(buffer.data() + i * 16);
    glVertex2f(v[0], v[1]);
  }
  glEnd();
  glPopMatrix();
}

double Canvas2D::text_width(const std::string& text, double scale) const {
  return scale * stb_easy_font_width(const_cast<char*>(text.c_str()));
}

Image Canvas2D::finish() {
  glFinish();
  return downsample_gl_buffer(context_.pixels(), width_ * supersample_, height_ * supersample_, supersample_);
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
