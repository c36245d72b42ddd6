#pragma once
// What a viewer should draw of a run's world and its FTOs, as visualization_msgs markers
// in the `map` frame: RViz and Foxglove draw them as they are.

#include <string>
#include <vector>

#include "controllers/fto/fto_filter.hpp"
#include "sim/scenario/scenario.hpp"
#include "tools/ros/ros_message_types.hpp"

namespace protean::ros_bridge {

/// The real obstacles (side walls, and their outline at the bottom and the top), the
/// workspace border, the patrol contour and the cross-section line, one namespace each.
msg::MarkerArray world_markers(const sim::Scenario& scenario, const std::string& frame_id);

/// The FTOs active at `t_s`: a DELETEALL, then each one's outline (a closed line strip at
/// the sensor's height, its index as the marker id).
msg::MarkerArray fto_markers(const std::vector<const controllers::FtoRecord*>& active, double t_s, double height_m,
                             const std::string& frame_id);

}  // namespace protean::ros_bridge
