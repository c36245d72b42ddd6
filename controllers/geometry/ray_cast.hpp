#pragma once
// Rays against 2D polygons: the fictive obstacles' half of the sensor.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers::geometry {

/// Distance along the unit ray (origin, direction) to the first crossing of a polygon
/// edge, or `max_range` if none is closer. An origin inside the polygon gives 0.
double ray_polygon_distance(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                            const std::vector<Eigen::Vector2d>& polygon, double max_range);

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon);

/// The thin rectangle around segment a-b, `thickness` wide (counter-clockwise).
std::vector<Eigen::Vector2d> thin_rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness);

}  // namespace protean::controllers::geometry
