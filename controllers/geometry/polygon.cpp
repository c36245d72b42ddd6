#include "controllers/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace protean::controllers::geometry {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return cross(b - a, c - a);
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = orient(c, d, a);
  const double d2 = orient(c, d, b);
  const double d3 = orient(a, b, c);
  const double d4 = orient(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

bool point_in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

}  // namespace

double signed_area2(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return area;
}

bool is_simple(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) return false;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the wrap
      if (segments_cross(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) return false;
    }
  }
  return std::abs(signed_area2(polygon)) > 0.0;
}

bool is_convex(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  const double sign = signed_area2(polygon) > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (sign * orient(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]) < 0) return false;
  }
  return true;
}

std::vector<std::array<int, 3>> triangulate(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<int> remaining(polygon.size());
  std::iota(remaining.begin(), remaining.end(), 0);
  if (signed_area2(polygon) < 0) std::reverse(remaining.begin(), remaining.end());
  std::vector<std::array<int, 3>> triangles;
  std::size_t guard = 0;
  while (remaining.size() > 3 && guard < polygon.size() * polygon.size()) {
    ++guard;
    bool clipped = false;
    for (std::size_t i = 0; i < remaining.size(); ++i) {
      const int ia = remaining[(i + remaining.size() - 1) % remaining.size()];
      const int ib = remaining[i];
      const int ic = remaining[(i + 1) % remaining.size()];
      const auto& a = polygon[ia];
      const auto& b = polygon[ib];
      const auto& c = polygon[ic];
      if (orient(a, b, c) <= 0) continue;  // reflex or degenerate corner: not an ear
      bool empty = true;
      for (const int k : remaining) {
        if (k == ia || k == ib || k == ic) continue;
        if (point_in_triangle(polygon[k], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (remaining.size() == 3) triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

}  // namespace protean::controllers::geometry
