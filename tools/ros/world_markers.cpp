#include "tools/ros/world_markers.hpp"

#include "sim/world/obstacle_footprint.hpp"
#include "tools/ros/ros_messages.hpp"

namespace protean::ros_bridge {

namespace {
using msg::Marker;

msg::ColorRGBA colour(float r, float g, float b, float a) {
  msg::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

msg::Point point(const Eigen::Vector2d& p, double z_m) {
  msg::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z_m;
  return q;
}

Marker base_marker(const std::string& ns, int id, int type, const std::string& frame_id, double t_s) {
  Marker m;
  m.header.frame_id = msg::text(frame_id);
  m.header.stamp = sim_stamp(t_s);
  m.ns = msg::text(ns);
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = 0.03;  // line width (m)
  m.scale.y = 1.0;
  m.scale.z = 1.0;
  m.frame_locked = true;
  return m;
}

/// A closed polygon as a line strip at height z.
void add_closed(Marker& m, const std::vector<Eigen::Vector2d>& polygon, double z_m) {
  for (const auto& p : polygon) m.points.push_back(point(p, z_m));
  if (!polygon.empty()) m.points.push_back(point(polygon.front(), z_m));
}
}  // namespace

msg::MarkerArray world_markers(const sim::Scenario& scenario, const std::string& frame_id) {
  msg::MarkerArray array;
  int id = 0;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const sim::ObstacleOutline outline = sim::obstacle_outline(scenario.obstacles[i], i);
    const auto& poly = outline.polygon_m;
    // The side walls, two triangles per edge (any outline, convex or not).
    Marker walls = base_marker("obstacles", id++, Marker::TRIANGLE_LIST, frame_id, 0.0);
    walls.color = colour(0.45f, 0.45f, 0.5f, 0.8f);
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d& a = poly[k];
      const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
      for (const auto& [p, z] :
           {std::pair{a, outline.bottom_m}, std::pair{b, outline.bottom_m}, std::pair{b, outline.top_m},
            std::pair{a, outline.bottom_m}, std::pair{b, outline.top_m}, std::pair{a, outline.top_m}})
        walls.points.push_back(point(p, z));
    }
    array.markers.push_back(std::move(walls));
    Marker edges = base_marker("obstacle_outlines", id++, Marker::LINE_LIST, frame_id, 0.0);
    edges.color = colour(0.2f, 0.2f, 0.25f, 1.0f);
    edges.scale.x = 0.02;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d& a = poly[k];
      const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
      for (const double z : {outline.bottom_m, outline.top_m}) {
        edges.points.push_back(point(a, z));
        edges.points.push_back(point(b, z));
      }
      edges.points.push_back(point(a, outline.bottom_m));
      edges.points.push_back(point(a, outline.top_m));
    }
    array.markers.push_back(std::move(edges));
  }
  const Eigen::Vector2d lo = scenario.workspace.min_m, hi = scenario.workspace.max_m;
  Marker border = base_marker("workspace", id++, Marker::LINE_STRIP, frame_id, 0.0);
  border.color = colour(0.1f, 0.1f, 0.1f, 1.0f);
  add_closed(border, {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, 0.0);
  array.markers.push_back(std::move(border));

  Marker contour = base_marker("contour", id++, Marker::LINE_STRIP, frame_id, 0.0);
  contour.color = colour(0.2f, 0.4f, 0.9f, 0.6f);
  if (scenario.mission.loop) {
    add_closed(contour, scenario.mission.waypoints_m, 0.0);
  } else {
    for (const auto& p : scenario.mission.waypoints_m) contour.points.push_back(point(p, 0.0));
  }
  array.markers.push_back(std::move(contour));

  // The cross-section: the line through P across the workspace (x = P.x or y = P.y).
  Marker section = base_marker("cross_section", id++, Marker::LINE_LIST, frame_id, 0.0);
  section.color = colour(0.8f, 0.1f, 0.7f, 0.8f);  // magenta, as trajectory.png draws it
  const Eigen::Vector2d P = scenario.metrics.cross_section_point_m;
  if (scenario.metrics.cross_section_axis == sim::CrossSectionAxis::x) {
    section.points.push_back(point({P.x(), lo.y()}, 0.0));
    section.points.push_back(point({P.x(), hi.y()}, 0.0));
  } else {
    section.points.push_back(point({lo.x(), P.y()}, 0.0));
    section.points.push_back(point({hi.x(), P.y()}, 0.0));
  }
  array.markers.push_back(std::move(section));
  return array;
}

msg::MarkerArray fto_markers(const std::vector<const controllers::FtoRecord*>& active, double t_s, double height_m,
                             const std::string& frame_id) {
  msg::MarkerArray array;
  Marker clear = base_marker("ftos", 0, Marker::LINE_STRIP, frame_id, t_s);
  clear.action = Marker::DELETEALL;
  array.markers.push_back(std::move(clear));
  for (const controllers::FtoRecord* fto : active) {
    Marker m = base_marker("ftos", static_cast<int>(fto->index), Marker::LINE_STRIP, frame_id, t_s);
    m.color = colour(1.0f, 0.55f, 0.0f, 1.0f);  // orange: RViz draws a robot without materials red
    m.scale.x = 0.01;
    add_closed(m, fto->polygon_m, height_m);
    array.markers.push_back(std::move(m));
  }
  return array;
}

}  // namespace protean::ros_bridge
