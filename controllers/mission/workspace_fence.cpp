#include "controllers/mission/workspace_fence.hpp"

#include <algorithm>
#include <cmath>

namespace protean::controllers {

void WorkspaceFence::apply(const FilterContext& context, RangeScan& scan) {
  const Eigen::Vector2d origin_W = sensor_origin_W(context.pose, scan);
  // Far from the border no ray reaches it.
  if (inside_distance_m(workspace_, origin_W) >= scan.max_range_m) return;
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double angle = context.pose.yaw_rad + scan.angle_rad[i];
    const double border = distance_to_border_m(workspace_, origin_W, {std::cos(angle), std::sin(angle)});
    if (border < scan.range_m[i]) scan.range_m[i] = std::max(scan.min_range_m, border);
  }
}

}  // namespace protean::controllers
