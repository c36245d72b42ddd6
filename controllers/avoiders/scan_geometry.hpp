#pragma once
// A range scan as points in the world, and the questions avoiders ask of it: is the
// corridor to a point free, where are the ends of the visible obstacles.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "controllers/core/types.hpp"
#include "controllers/geometry/arc.hpp"

namespace protean::controllers {

/// The avoiders' corridor toward a goal: its half-width as a share of the clearance they
/// keep (the FTO injector's "in the way" uses the same corridor).
inline constexpr double kCorridorShare = 0.8;
/// The range jump between neighbouring rays that separates two obstacles (the avoiders'
/// `jump_m` for obstacle_ends and the rays of one obstacle).
inline constexpr double kObstacleJumpM = 0.15;

struct ScanPoints {
  Eigen::Vector2d origin_W{0, 0};        ///< sensor origin
  std::vector<Eigen::Vector2d> point_W;  ///< ray end: the hit, or the max-range point
  std::vector<Eigen::Vector2d> dir_W;    ///< unit ray directions
  std::vector<double> range_m;
  std::vector<std::uint8_t> hit;  ///< 1 where the ray hit (bytes, not bits: read in every loop)
  double max_range_m = 0.5;
  bool full_circle = true;  ///< the last ray neighbours the first
  /// The scan's ray angles in the robot frame and their cosines and sines, kept while
  /// the scans' angles stay the same (a sensor's do): a ray's world direction is then
  /// its robot-frame one turned by the heading, without two trigonometric calls a ray.
  std::vector<double> angle_R;
  std::vector<Eigen::Vector2d> dir_R;
};

/// Fills `points` from `scan` seen at `pose` (vectors are reused).
void to_world(const Pose2& pose, const RangeScan& scan, ScanPoints& points);

/// True if no sensed hit lies within `half_width_m` of the segment from `from_m` to
/// `to_m` (from `behind_m` behind `from_m` to `extra_m` beyond `to_m`).
bool corridor_clear(const ScanPoints& points, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                    double half_width_m, double extra_m = 0.0, double behind_m = 0.05);

/// A visible obstacle end and the free point beside it that an avoider can aim at.
struct ObstacleEnd {
  Eigen::Vector2d edge_m;    ///< the last hit point of the obstacle
  Eigen::Vector2d target_m;  ///< `clearance` beside the edge, on the free side
  int obstacle_side = 0;     ///< +1: passing the target leaves the obstacle on the robot's left
  std::size_t ray = 0;       ///< the ray that sees edge_m
};

/// The ends of the visible obstacles: range discontinuities (hit to no hit, or a jump
/// of more than `jump_m` between neighbouring rays).
void obstacle_ends(const ScanPoints& points, double clearance_m, double jump_m, std::vector<ObstacleEnd>& ends);

/// The distance to `goal_m` of the closest point the robot could reach in the sensed free
/// space driving straight from the sensor along some ray, in a corridor of half-width
/// `half_width_m` free of hits, stopping `half_width_m` short of the first hit in it
/// (TangentBug's d_reach: a gap narrower than the corridor does not count as a way).
double reach_distance(const ScanPoints& points, const Eigen::Vector2d& goal_m, double half_width_m);

/// How far along `arc` the path stays at least `clearance_m` from every hit (the whole
/// arc's length when it does throughout; 0 when its start is already nearer).
double free_arc_length(const ScanPoints& points, const geometry::Arc& arc, double clearance_m);

/// The least distance from the sensed hits to `point_m` (infinity when nothing is hit).
double nearest_hit_distance(const ScanPoints& points, const Eigen::Vector2d& point_m);

/// The closest distance to `goal_m` among the hit points (the followed boundary).
double closest_hit_distance(const ScanPoints& points, const Eigen::Vector2d& goal_m);

}  // namespace protean::controllers
