#include "controllers/geometry/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace protean::controllers::geometry {

double wrapped_arc_m(double ds_m, double length_m) {
  double d = std::fmod(ds_m + length_m / 2.0, length_m);
  if (d < 0.0) d += length_m;
  return d - length_m / 2.0;
}

ClosedLoop::ClosedLoop(std::span<const Eigen::Vector2d> points_m) : points_m_(points_m.begin(), points_m.end()) {
  if (points_m_.size() < 2) throw std::invalid_argument("a closed loop needs at least two points");
  for (std::size_t i = 0; i < points_m_.size(); ++i) {
    starts_m_.push_back(length_m_);
    length_m_ += (points_m_[(i + 1) % points_m_.size()] - points_m_[i]).norm();
  }
  if (!(length_m_ > 0.0)) throw std::invalid_argument("the loop has no length");
}

std::size_t ClosedLoop::edge_at(double s_m) const {
  std::size_t e = 0;
  while (e + 1 < points_m_.size() && s_m >= starts_m_[e + 1]) ++e;
  return e;
}

Eigen::Vector2d ClosedLoop::direction(std::size_t edge) const {
  const Eigen::Vector2d d = points_m_[(edge + 1) % points_m_.size()] - points_m_[edge];
  const double n = d.norm();
  return n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1.0, 0.0);
}

Eigen::Vector2d ClosedLoop::point_at(double s_m) const {
  const std::size_t e = edge_at(s_m);
  return points_m_[e] + (s_m - starts_m_[e]) * direction(e);
}

std::optional<double> ClosedLoop::nearest_s(const Eigen::Vector2d& p_m, double within_m) const {
  std::optional<double> best_s;
  double best_d = within_m;
  for (std::size_t e = 0; e < points_m_.size(); ++e) {
    const Eigen::Vector2d a = points_m_[e], ab = points_m_[(e + 1) % points_m_.size()] - a;
    const double edge2 = ab.squaredNorm();
    const double u = edge2 > 0.0 ? std::clamp((p_m - a).dot(ab) / edge2, 0.0, 1.0) : 0.0;
    const double d = (a + u * ab - p_m).norm();
    if (d < best_d || (!best_s && d <= best_d)) {
      best_d = d;
      best_s = starts_m_[e] + u * std::sqrt(edge2);
    }
  }
  return best_s;
}

}  // namespace protean::controllers::geometry
