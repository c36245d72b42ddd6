#pragma once
// Pure 2D polygon helpers used by obstacle building and FTO geometry.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers::geometry {

/// Twice the signed area: positive for counter-clockwise vertex order.
double signed_area2(const std::vector<Eigen::Vector2d>& polygon);

/// True if no two non-adjacent edges cross and no vertex repeats.
bool is_simple(const std::vector<Eigen::Vector2d>& polygon);

bool is_convex(const std::vector<Eigen::Vector2d>& polygon);

/// Triangles (vertex indices, counter-clockwise) covering a simple polygon, by ear
/// clipping. Works for convex and concave outlines in either vertex order.
std::vector<std::array<int, 3>> triangulate(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace protean::controllers::geometry
