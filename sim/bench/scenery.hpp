#pragma once
// Scenery generated for measuring how the cost of a run grows with the world: boxes
// scattered off a patrol contour, and a building written as a finely triangulated mesh.
// Used by the world-scaling benchmark and by tests; nothing here is shipped as a world.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world_config.hpp"

namespace protean::sim::bench {

/// The shortest distance from `point_m` to the patrol contour through `waypoints_m`
/// (closed back to the first waypoint when `loop`).
double distance_to_contour(const std::vector<Eigen::Vector2d>& waypoints_m, bool loop, const Eigen::Vector2d& point_m);

struct ScatteredBoxes {
  std::int64_t count = 0;
  double size_m = 0.2;  ///< edge of each cube-like box on the ground
  double height_m = 0.3;
  double clearance_m = 2.0;  ///< no box centre nearer the contour than this
  double spread_m = 15.0;    ///< boxes fill the contour's bounding box grown by this
  std::uint64_t seed = 1;
};

/// `spec.count` boxes at seeded uniform positions (random yaw), rejected nearer the
/// contour than `spec.clearance_m`; the same spec gives the same boxes.
std::vector<ObstacleConfig> scattered_boxes(const std::vector<Eigen::Vector2d>& waypoints_m, bool loop,
                                            const ScatteredBoxes& spec);

/// Writes a closed box of `size_m` (x, y, z; standing on z = 0, centred on x = y = 0)
/// whose six faces are grids of small squares, two triangles each, as a Wavefront OBJ
/// with at least `min_triangles` triangles. Returns the number of triangles written.
std::int64_t write_building_obj(const std::filesystem::path& file, const Eigen::Vector3d& size_m,
                                std::int64_t min_triangles);

}  // namespace protean::sim::bench
