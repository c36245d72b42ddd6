#include "sim/engine/footprint_world.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/geometry/ray_cast.hpp"
#include "sim/world/obstacle_footprint.hpp"

namespace protean::sim {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether segments p0-p1 and q0-q1 meet (touching counts).
bool segments_meet(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                   const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0, s = q1 - q0;
  const double d1 = cross(r, q0 - p0), d2 = cross(r, q1 - p0);
  const double d3 = cross(s, p0 - q0), d4 = cross(s, p1 - q0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p, double side) {
    return side == 0.0 && p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
           p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
  };
  return on(p0, p1, q0, d1) || on(p0, p1, q1, d2) || on(q0, q1, p0, d3) || on(q0, q1, p1, d4);
}

/// The distance from `p` to the segment a-b.
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

FootprintWorld::Outline FootprintWorld::outline_of(std::vector<Eigen::Vector2d> polygon_m, double bottom_m,
                                                   double top_m) {
  Outline o;
  o.polygon_m = std::move(polygon_m);
  o.bottom_m = bottom_m;
  o.top_m = top_m;
  o.bound();
  return o;
}

FootprintWorld::FootprintWorld(const std::vector<ObstacleConfig>& solids) {
  outlines_.reserve(solids.size());
  for (std::size_t i = 0; i < solids.size(); ++i) {
    ObstacleOutline outline = obstacle_outline(solids[i], i);
    outlines_.push_back(outline_of(std::move(outline.polygon_m), outline.bottom_m, outline.top_m));
  }
}

void FootprintWorld::set_movers(std::span<const Mover> movers) {
  // Set once a tick: the outlines' storage is kept from tick to tick.
  movers_.resize(movers.size());
  for (std::size_t i = 0; i < movers.size(); ++i) {
    Outline& o = movers_[i];
    o.polygon_m.assign(movers[i].polygon_m.begin(), movers[i].polygon_m.end());
    o.bottom_m = movers[i].bottom_m;
    o.top_m = movers[i].top_m;
    o.bound();
  }
}

bool FootprintWorld::overlaps_any(std::span<const Mover> movers, std::span<const Eigen::Vector2d> body_W) {
  FootprintWorld bodies(std::vector<ObstacleConfig>{});
  bodies.set_movers(movers);
  return bodies.overlaps(body_W);
}

namespace {

/// The squared distance from `p` to the box [lo, hi] (0 inside).
double squared_distance_to_box(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return dx * dx + dy * dy;
}

}  // namespace

void FootprintWorld::reachable(const Eigen::Vector2d& origin_W, double height_m, double max_range_m,
                               std::vector<const Outline*>& out) const {
  // An outline out of reach of the whole scan is out of reach of each ray: every ray's
  // nearest hit so far is at most max_range_m (nearest's own test, at its loosest).
  out.clear();
  for (const auto* list : {&outlines_, &movers_}) {
    for (const Outline& o : *list) {
      if (height_m < o.bottom_m || height_m > o.top_m) continue;
      if (squared_distance_to_box(origin_W, o.min_m, o.max_m) > max_range_m * max_range_m) continue;
      out.push_back(&o);
    }
  }
}

double FootprintWorld::nearest(std::span<const Outline* const> candidates, const Eigen::Vector2d& origin_W,
                               const Eigen::Vector2d& direction_W, double max_range_m) {
  double best = max_range_m;
  for (const Outline* o : candidates) {
    // Outlines whose box lies beyond the nearest hit so far cannot be nearer.
    if (squared_distance_to_box(origin_W, o->min_m, o->max_m) > best * best) continue;
    best = std::min(best, controllers::geometry::ray_polygon_distance(origin_W, direction_W, o->polygon_m, best));
  }
  return best;
}

double FootprintWorld::cast(const Eigen::Vector2d& origin_W, const Eigen::Vector2d& direction_W, double height_m,
                            double max_range_m) const {
  std::vector<const Outline*> candidates;
  reachable(origin_W, height_m, max_range_m, candidates);
  return nearest(candidates, origin_W, direction_W, max_range_m);
}

void FootprintWorld::cast_scan(const Eigen::Vector2d& origin_W, std::span<const Eigen::Vector2d> directions_W,
                               double height_m, double max_range_m, std::span<double> range_m) const {
  reachable(origin_W, height_m, max_range_m, candidates_);
  for (std::size_t i = 0; i < directions_W.size(); ++i)
    range_m[i] = candidates_.empty() ? max_range_m : nearest(candidates_, origin_W, directions_W[i], max_range_m);
}

void FootprintWorld::Outline::bound() {
  min_m = max_m = polygon_m.front();
  for (const auto& p : polygon_m) {
    min_m = min_m.cwiseMin(p);
    max_m = max_m.cwiseMax(p);
  }
}

bool FootprintWorld::Outline::overlaps(std::span<const Eigen::Vector2d> body_W) const {
  // Two outlines overlap when an edge of one crosses an edge of the other, or one lies
  // inside the other.
  if (controllers::geometry::point_in_polygon(body_W.front(), polygon_m)) return true;
  if (controllers::geometry::point_in_polygon(polygon_m.front(), body_W)) return true;
  for (std::size_t i = 0; i < body_W.size(); ++i) {
    const auto& a = body_W[i];
    const auto& b = body_W[(i + 1) % body_W.size()];
    for (std::size_t j = 0; j < polygon_m.size(); ++j) {
      if (segments_meet(a, b, polygon_m[j], polygon_m[(j + 1) % polygon_m.size()])) return true;
    }
  }
  return false;
}

bool FootprintWorld::overlaps(std::span<const Eigen::Vector2d> body_W) const {
  Eigen::Vector2d lo = body_W.front(), hi = lo;
  for (const auto& p : body_W) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (const auto* list : {&outlines_, &movers_}) {
    for (const Outline& o : *list) {
      if (o.max_m.x() < lo.x() || o.min_m.x() > hi.x() || o.max_m.y() < lo.y() || o.min_m.y() > hi.y()) continue;
      if (o.overlaps(body_W)) return true;
    }
  }
  return false;
}

double FootprintWorld::distance_m(std::span<const Eigen::Vector2d> body_W, double cap_m) const {
  Eigen::Vector2d lo = body_W.front(), hi = lo;
  for (const auto& p : body_W) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double best = cap_m;
  for (const auto* list : {&outlines_, &movers_}) {
    for (const Outline& o : *list) {
      // The gap between the bounding boxes bounds the outlines' from below.
      const double gx = std::max({o.min_m.x() - hi.x(), lo.x() - o.max_m.x(), 0.0});
      const double gy = std::max({o.min_m.y() - hi.y(), lo.y() - o.max_m.y(), 0.0});
      if (gx * gx + gy * gy >= best * best) continue;
      if (o.overlaps(body_W)) return 0.0;
      // Apart, their distance is that of the nearest vertex of either to an edge of the other.
      for (std::size_t i = 0; i < body_W.size(); ++i) {
        const auto& a = body_W[i];
        const auto& b = body_W[(i + 1) % body_W.size()];
        for (std::size_t j = 0; j < o.polygon_m.size(); ++j) {
          const auto& p = o.polygon_m[j];
          const auto& q = o.polygon_m[(j + 1) % o.polygon_m.size()];
          best = std::min({best, point_segment_distance(a, p, q), point_segment_distance(p, a, b)});
        }
      }
    }
  }
  return best;
}

}  // namespace protean::sim
