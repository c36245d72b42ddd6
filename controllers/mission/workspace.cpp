#include "controllers/mission/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace protean::controllers {

double inside_distance_m(const Workspace& workspace, const Eigen::Vector2d& p_W) {
  return std::min({p_W.x() - workspace.min_m.x(), workspace.max_m.x() - p_W.x(), p_W.y() - workspace.min_m.y(),
                   workspace.max_m.y() - p_W.y()});
}

bool on_border(const Workspace& workspace, const Eigen::Vector2d& p_W) {
  return inside_distance_m(workspace, p_W) < kOnBorderM;
}

double footprint_inside_distance_m(const Workspace& workspace, const BodyFootprint& body, const Pose2& pose) {
  const Eigen::Vector2d forward = pose.heading();
  const Eigen::Vector2d left(-forward.y(), forward.x());
  double least = std::numeric_limits<double>::infinity();
  for (const double along : {body.front_m, -body.back_m}) {
    for (const double across : {body.half_width_m, -body.half_width_m}) {
      least = std::min(least, inside_distance_m(workspace, pose.position_m() + along * forward + across * left));
    }
  }
  return least;
}

double reach_inside_m(const Workspace& workspace, const Eigen::Vector2d& p_W, const Eigen::Vector2d& dir_W,
                      double margin_m) {
  if (inside_distance_m(workspace, p_W) < margin_m) return -1.0;
  double reach = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    const double d = dir_W[axis];
    if (d > 0.0) reach = std::min(reach, (workspace.max_m[axis] - margin_m - p_W[axis]) / d);
    if (d < 0.0) reach = std::min(reach, (workspace.min_m[axis] + margin_m - p_W[axis]) / d);
  }
  return reach;
}

double distance_to_border_m(const Workspace& workspace, const Eigen::Vector2d& origin_W, const Eigen::Vector2d& dir_W) {
  if (inside_distance_m(workspace, origin_W) <= 0.0) return 0.0;
  return reach_inside_m(workspace, origin_W, dir_W, 0.0);
}

}  // namespace protean::controllers
