#pragma once
// The workspace W as the mission knows it: the rectangle (world frame) the robot's
// footprint must stay inside, walls or no walls (the paper's "bounded two-dimensional
// workspace W"). Pure geometry: how far a point or the body is inside the border, and
// where a ray from inside meets it.

#include <Eigen/Core>

#include "controllers/core/body_footprint.hpp"
#include "controllers/core/types.hpp"

namespace protean::controllers {

struct Workspace {
  Eigen::Vector2d min_m{0.0, 0.0};    ///< lower-left corner (m)
  Eigen::Vector2d max_m{12.0, 12.0};  ///< upper-right corner (m)
};

/// A hit this near the border (inside W) is on the border: the fence or a wall along it.
inline constexpr double kOnBorderM = 0.03;

/// Distance from `p_W` to the nearest side of the border: positive inside, negative
/// outside (by how far it is beyond the side it crossed most).
double inside_distance_m(const Workspace& workspace, const Eigen::Vector2d& p_W);

/// Whether `p_W` is on the border (within kOnBorderM inside it) or beyond it.
bool on_border(const Workspace& workspace, const Eigen::Vector2d& p_W);

/// The least inside distance of the four corners of the body's rectangle at `pose`
/// (negative: part of the footprint is outside).
double footprint_inside_distance_m(const Workspace& workspace, const BodyFootprint& body, const Pose2& pose);

/// How far a point may move from `p_W` along `dir_W` and stay at least `margin_m` inside
/// W (in units of |dir_W|; infinity when for ever; negative when `p_W` itself is not).
double reach_inside_m(const Workspace& workspace, const Eigen::Vector2d& p_W, const Eigen::Vector2d& dir_W,
                      double margin_m);

/// Distance along the unit ray (origin_W, dir_W) from a point inside W to the border
/// (0 from a point outside).
double distance_to_border_m(const Workspace& workspace, const Eigen::Vector2d& origin_W, const Eigen::Vector2d& dir_W);

}  // namespace protean::controllers
