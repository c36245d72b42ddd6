#include "controllers/avoiders/scan_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace protean::controllers {

void to_world(const Pose2& pose, const RangeScan& scan, ScanPoints& points) {
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  points.origin_W = sensor_origin_W(pose, scan);
  const std::size_t n = scan.range_m.size();
  points.point_W.resize(n);
  points.dir_W.resize(n);
  points.range_m.assign(scan.range_m.begin(), scan.range_m.end());
  points.hit.resize(n);
  points.max_range_m = scan.max_range_m;
  if (points.angle_R != scan.angle_rad) {
    points.angle_R = scan.angle_rad;
    points.dir_R.resize(n);
    for (std::size_t i = 0; i < n; ++i) points.dir_R[i] = {std::cos(scan.angle_rad[i]), std::sin(scan.angle_rad[i])};
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& d = points.dir_R[i];
    points.dir_W[i] = {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
    points.point_W[i] = points.origin_W + scan.range_m[i] * points.dir_W[i];
    points.hit[i] = scan.range_m[i] < scan.max_range_m;
  }
  points.full_circle = n > 2 && std::abs(wrap_angle(scan.angle_rad.back() + (scan.angle_rad[1] - scan.angle_rad[0]) -
                                                    scan.angle_rad.front())) < 1e-6;
}

bool corridor_clear(const ScanPoints& points, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                    double half_width_m, double extra_m, double behind_m) {
  const Eigen::Vector2d d = to_m - from_m;
  const double length = d.norm();
  if (length < 1e-9) return true;
  const Eigen::Vector2d u = d / length;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d p = points.point_W[i] - from_m;
    const double along = p.dot(u);
    const double lateral = std::abs(p.x() * u.y() - p.y() * u.x());
    if (along > -behind_m && along < length + extra_m && lateral < half_width_m) return false;
  }
  return true;
}

void obstacle_ends(const ScanPoints& points, double clearance_m, double jump_m, std::vector<ObstacleEnd>& ends) {
  ends.clear();
  const std::size_t n = points.point_W.size();
  const std::size_t pairs = points.full_circle ? n : (n > 0 ? n - 1 : 0);
  auto add = [&](std::size_t edge, int free_turn) {
    // free_turn +1: the free side is counter-clockwise of the edge ray.
    const Eigen::Vector2d& dir = points.dir_W[edge];
    const Eigen::Vector2d perpendicular =
        free_turn > 0 ? Eigen::Vector2d(-dir.y(), dir.x()) : Eigen::Vector2d(dir.y(), -dir.x());
    ends.push_back({points.point_W[edge], points.point_W[edge] + clearance_m * perpendicular, -free_turn, edge});
  };
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::size_t j = (i + 1) % n;
    if (points.hit[i] && !points.hit[j]) {
      add(i, +1);
    } else if (!points.hit[i] && points.hit[j]) {
      add(j, -1);
    } else if (points.hit[i] && points.hit[j]) {
      if (points.range_m[i] - points.range_m[j] > jump_m) add(j, -1);
      if (points.range_m[j] - points.range_m[i] > jump_m) add(i, +1);
    }
  }
  // The ends of a partial fan are obstacle ends too when they see something.
  if (!points.full_circle && n > 0) {
    if (points.hit.front()) add(0, -1);
    if (points.hit.back()) add(n - 1, +1);
  }
}

double reach_distance(const ScanPoints& points, const Eigen::Vector2d& goal_m, double half_width_m) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = points.point_W.size();
  // The hits from the sensor origin, once (each ray is checked against all of them).
  std::vector<Eigen::Vector2d> hits;
  hits.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    if (points.hit[j]) hits.push_back(points.point_W[j] - points.origin_W);
  }
  for (std::size_t i = 0; i < n; ++i) {
    double free = points.max_range_m;
    for (const Eigen::Vector2d& p : hits) {
      const double along = p.dot(points.dir_W[i]);
      if (along <= 0.0 || along >= free + half_width_m) continue;
      const double lateral = std::abs(p.x() * points.dir_W[i].y() - p.y() * points.dir_W[i].x());
      if (lateral < half_width_m) free = std::min(free, along - half_width_m);
    }
    const double reach = std::max(0.0, free);
    // Closest point of the segment origin -> origin + reach * dir to the goal.
    const Eigen::Vector2d w = goal_m - points.origin_W;
    const double t = std::clamp(w.dot(points.dir_W[i]), 0.0, reach);
    best = std::min(best, (points.origin_W + t * points.dir_W[i] - goal_m).norm());
  }
  return best;
}

double free_arc_length(const ScanPoints& points, const geometry::Arc& arc, double clearance_m) {
  constexpr double kStepM = 0.02;
  // Only hits that could come within the clearance of the arc.
  std::vector<Eigen::Vector2d> near;
  near.reserve(points.point_W.size());
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (points.point_W[i] - arc.start_m).norm() < arc.length_m + clearance_m)
      near.push_back(points.point_W[i]);
  }
  if (near.empty()) return arc.length_m;  // nothing the arc could come near
  const double clearance2 = clearance_m * clearance_m;
  for (double s = 0.0; s < arc.length_m + 0.5 * kStepM; s += kStepM) {
    const double at = std::min(s, arc.length_m);
    const Eigen::Vector2d p = arc.point_at(at);
    for (const auto& h : near) {
      if ((h - p).squaredNorm() < clearance2) return std::max(0.0, at - kStepM);
    }
  }
  return arc.length_m;
}

double nearest_hit_distance(const ScanPoints& points, const Eigen::Vector2d& point_m) {
  // The least squared distance, then one root: the root is monotonic, so this is the
  // least of the distances exactly.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i]) best = std::min(best, (points.point_W[i] - point_m).squaredNorm());
  }
  return std::sqrt(best);
}

double closest_hit_distance(const ScanPoints& points, const Eigen::Vector2d& goal_m) {
  return nearest_hit_distance(points, goal_m);
}

}  // namespace protean::controllers
