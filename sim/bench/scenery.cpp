#include "sim/bench/scenery.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace protean::sim::bench {

double distance_to_contour(const std::vector<Eigen::Vector2d>& waypoints_m, bool loop, const Eigen::Vector2d& point_m) {
  double best = std::numeric_limits<double>::infinity();
  if (waypoints_m.size() == 1) return (point_m - waypoints_m.front()).norm();
  const std::size_t segments = loop ? waypoints_m.size() : waypoints_m.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d a = waypoints_m[i];
    const Eigen::Vector2d b = waypoints_m[(i + 1) % waypoints_m.size()];
    const Eigen::Vector2d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((point_m - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (point_m - (a + t * ab)).norm());
  }
  return best;
}

std::vector<ObstacleConfig> scattered_boxes(const std::vector<Eigen::Vector2d>& waypoints_m, bool loop,
                                            const ScatteredBoxes& spec) {
  std::vector<ObstacleConfig> boxes;
  if (spec.count <= 0 || waypoints_m.empty()) return boxes;
  Eigen::Vector2d lo = waypoints_m.front(), hi = waypoints_m.front();
  for (const auto& w : waypoints_m) {
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  lo.array() -= spec.spread_m;
  hi.array() += spec.spread_m;
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y()), yaw(0.0, 90.0);
  boxes.reserve(static_cast<std::size_t>(spec.count));
  // The region is far larger than the band the clearance excludes, so rejection ends.
  while (static_cast<std::int64_t>(boxes.size()) < spec.count) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const double yaw_deg = yaw(rng);
    if (distance_to_contour(waypoints_m, loop, p) < spec.clearance_m) continue;
    ObstacleConfig box;
    box.type = ObstacleType::box;
    box.name = "scattered box " + std::to_string(boxes.size());
    box.position_m = p;
    box.yaw_deg = yaw_deg;
    box.size_m = {spec.size_m, spec.size_m, spec.height_m};
    boxes.push_back(std::move(box));
  }
  return boxes;
}

std::int64_t write_building_obj(const std::filesystem::path& file, const Eigen::Vector3d& size_m,
                                std::int64_t min_triangles) {
  // Faces are subdivided into squares of one edge length h: the six faces hold
  // 2 * area / h^2 triangles, so h follows from the total area.
  const double area = 2.0 * (size_m.x() * size_m.y() + size_m.x() * size_m.z() + size_m.y() * size_m.z());
  const double h = std::sqrt(2.0 * area / static_cast<double>(std::max<std::int64_t>(min_triangles, 12)));
  std::FILE* out = std::fopen(file.c_str(), "w");
  if (out == nullptr) throw std::runtime_error("cannot write " + file.string());
  std::fprintf(out, "# protean bench: a %.2f x %.2f x %.2f m building, faces in squares of %.4f m\n", size_m.x(),
               size_m.y(), size_m.z(), h);
  const Eigen::Vector3d lo(-0.5 * size_m.x(), -0.5 * size_m.y(), 0.0);
  const Eigen::Vector3d hi(0.5 * size_m.x(), 0.5 * size_m.y(), size_m.z());
  std::int64_t vertices = 0, triangles = 0;
  // One face: the plane where coordinate `axis` is lo or hi; u and v span it.
  auto face = [&](int axis, bool high) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::ceil((hi[u] - lo[u]) / h)));
    const int nv = std::max(1, static_cast<int>(std::ceil((hi[v] - lo[v]) / h)));
    const std::int64_t first = vertices + 1;  // OBJ indices count from 1
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) {
        Eigen::Vector3d p;
        p[axis] = high ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / nu;
        p[v] = lo[v] + (hi[v] - lo[v]) * j / nv;
        std::fprintf(out, "v %.6f %.6f %.6f\n", p.x(), p.y(), p.z());
        ++vertices;
      }
    }
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const std::int64_t a = first + j * (nu + 1) + i, b = a + 1, c = a + (nu + 1), d = c + 1;
        // Outward normals: counter-clockwise seen from outside.
        if (high) {
          std::fprintf(out, "f %lld %lld %lld\nf %lld %lld %lld\n", static_cast<long long>(a),
                       static_cast<long long>(b), static_cast<long long>(d), static_cast<long long>(a),
                       static_cast<long long>(d), static_cast<long long>(c));
        } else {
          std::fprintf(out, "f %lld %lld %lld\nf %lld %lld %lld\n", static_cast<long long>(a),
                       static_cast<long long>(d), static_cast<long long>(b), static_cast<long long>(a),
                       static_cast<long long>(c), static_cast<long long>(d));
        }
        triangles += 2;
      }
    }
  };
  for (int axis = 0; axis < 3; ++axis) {
    face(axis, false);
    face(axis, true);
  }
  const bool ok = std::fclose(out) == 0;
  if (!ok) throw std::runtime_error("cannot write " + file.string());
  return triangles;
}

}  // namespace protean::sim::bench
