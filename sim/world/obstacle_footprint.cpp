#include "sim/world/obstacle_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "controllers/core/angles.hpp"
#include "sim/world/mesh_loader.hpp"

namespace protean::sim {

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

ObstacleOutline obstacle_outline(const ObstacleConfig& o, std::size_t index) {
  ObstacleOutline outline;
  std::vector<Eigen::Vector2d> local;
  switch (o.type) {
    case ObstacleType::box: {
      const double hx = 0.5 * o.size_m.x();
      const double hy = 0.5 * o.size_m.y();
      local = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      outline.top_m = o.size_m.z();
      break;
    }
    case ObstacleType::prism:
      local = o.polygon_m;
      outline.top_m = o.height_m;
      break;
    case ObstacleType::mesh: {
      const auto mesh = load_obj_mesh(o.mesh_file, o.mesh_scale, "obstacles[" + std::to_string(index) + "].file");
      outline.bottom_m = mesh.vertices_m.front().z();
      outline.top_m = outline.bottom_m;
      for (const auto& v : mesh.vertices_m) {
        local.emplace_back(v.x(), v.y());
        outline.bottom_m = std::min(outline.bottom_m, v.z());
        outline.top_m = std::max(outline.top_m, v.z());
      }
      local = convex_hull(local);
      break;
    }
  }
  const double yaw = controllers::deg_to_rad(o.yaw_deg);
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  for (const auto& p : local) {
    outline.polygon_m.push_back(o.position_m + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
  }
  return outline;
}

std::vector<Eigen::Vector2d> obstacle_footprint(const ObstacleConfig& o, std::size_t index) {
  return obstacle_outline(o, index).polygon_m;
}

}  // namespace protean::sim
