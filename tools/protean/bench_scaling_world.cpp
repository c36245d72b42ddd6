#include "tools/protean/bench_scaling_world.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "controllers/core/angles.hpp"
#include "sim/bench/scenery.hpp"
#include "sim/engine/robot_world.hpp"
#include "sim/run/simulation.hpp"
#include "sim/sensor/range_sensor.hpp"
#include "sim/world/obstacle_shapes.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// One run: its speed and where it ended (the same end means the same path).
struct Measured {
  double real_time_factor = 0.0;
  double final_x_m = 0.0, final_y_m = 0.0;
};

Measured measure(const sim::Scenario& scenario, const fs::path& out_dir) {
  sim::Simulation simulation(scenario);
  sim::RunOptions run;
  run.out_dir = out_dir;
  const sim::RunResult result = simulation.run(run);
  const controllers::Pose2 end = simulation.engine().pose();
  return {result.real_time_factor(), end.x_m, end.y_m};
}

/// The median speed of `repeat` runs.
double median_speed(const sim::Scenario& scenario, int repeat, const fs::path& out_dir) {
  std::vector<double> rtf;
  for (int r = 0; r < repeat; ++r) rtf.push_back(measure(scenario, out_dir).real_time_factor);
  return median(rtf);
}

bool same_end(const Measured& a, const Measured& b) { return a.final_x_m == b.final_x_m && a.final_y_m == b.final_y_m; }

/// A building standing beside the first leg of the contour, its near face `gap_m` off
/// the leg, on the leg's left: as a box and as the same box made of many triangles.
struct Building {
  Eigen::Vector3d size_m{4.0, 2.0, 1.0};  ///< along the leg, across it, height
  Eigen::Vector2d centre_m;
  double yaw_deg = 0.0;
};

Building building_beside(const sim::Scenario& scenario, double gap_m) {
  const auto& w = scenario.mission.waypoints_m;
  Building b;
  const Eigen::Vector2d a = w.front();
  const Eigen::Vector2d d = w.size() > 1 ? Eigen::Vector2d((w[1] - a).normalized()) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d left(-d.y(), d.x());
  const double leg_m = w.size() > 1 ? (w[1] - a).norm() : 10.0;
  b.centre_m = a + 0.5 * leg_m * d + (gap_m + 0.5 * b.size_m.y()) * left;
  b.yaw_deg = controllers::rad_to_deg(std::atan2(d.y(), d.x()));
  return b;
}

sim::ObstacleConfig building_box(const Building& b) {
  sim::ObstacleConfig o;
  o.type = sim::ObstacleType::box;
  o.name = "building (box)";
  o.position_m = b.centre_m;
  o.yaw_deg = b.yaw_deg;
  o.size_m = b.size_m;
  return o;
}

sim::ObstacleConfig building_mesh(const Building& b, const fs::path& obj) {
  sim::ObstacleConfig o;
  o.type = sim::ObstacleType::mesh;
  o.name = "building (mesh)";
  o.position_m = b.centre_m;
  o.yaw_deg = b.yaw_deg;
  o.mesh_file = fs::absolute(obj).string();
  return o;
}

/// Microseconds a whole scan costs (median over the repeats) at poses along the
/// building's side: on the first leg, heading along it, every centimetre.
double scan_us_beside(const sim::Scenario& scenario, const Building& b, int repeat) {
  sim::RobotWorld bodies(scenario);
  const auto& w = scenario.mission.waypoints_m;
  const Eigen::Vector2d d = (w[1] - w[0]).normalized();
  const Eigen::Isometry3d start = bodies.robot().chassis_transform();
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::Vector2d centre_on_leg = w[0] + d * (b.centre_m - w[0]).dot(d);
  for (double s = -0.5 * b.size_m.x(); s <= 0.5 * b.size_m.x(); s += 0.01) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector2d p = centre_on_leg + s * d;
    X.translation() = Eigen::Vector3d(p.x(), p.y(), start.translation().z());
    poses.push_back(X);
  }
  sim::RangeSensor sensor(scenario.sensor, 1);
  controllers::RangeScan scan;
  std::vector<double> us;
  for (int r = 0; r < repeat; ++r) {
    const auto begin = Clock::now();
    for (const auto& X : poses) sensor.scan(bodies.physics().bullet(), X, 0.0, scan);
    us.push_back(seconds_since(begin) / static_cast<double>(poses.size()) * 1e6);
  }
  return median(us);
}

}  // namespace

void bench_scaling_world(const BenchOptions& options, const std::string& world, const fs::path& out_dir) {
  std::vector<std::string> overrides = options.overrides;
  overrides.insert(overrides.end(), {"mission.laps=0", "duration_s=" + std::to_string(options.duration_s),
                                     "metrics.compare_with_fto_free=false", "output.render=false"});
  const sim::Scenario base = sim::scenario::load_scenario_file(world, overrides);
  const auto& contour = base.mission.waypoints_m;
  const std::string name = fs::path(world).filename().string();
  const fs::path runs = out_dir / "scaling-world";
  fs::create_directories(runs);

  std::printf("%s scaling-world: %.0f s simulated per run, no images, median of %d\n", name.c_str(), options.duration_s,
              options.repeat);
  std::printf("  Boxes of 0.2 m scattered at least 2 m off the patrol contour (never in the sensor's range).\n");
  std::printf("  'listed' keeps them in Bullet's object list, as Bullet's examples do (the reference).\n\n");
  std::printf("  | static boxes off the path | x real time | vs empty | listed: x real time | vs empty |\n");
  std::printf("  |---|---|---|---|---|\n");
  // Every world is built first; then the runs go round the worlds once per repeat, so
  // that the machine's drift over minutes falls on every world alike.
  const std::vector<std::int64_t> counts{0, 50, 400, 2000, 10000};
  std::vector<sim::Scenario> worlds;
  for (const std::int64_t count : counts) {
    sim::Scenario scenario = base;
    sim::bench::ScatteredBoxes spec;
    spec.count = count;
    for (auto& box : sim::bench::scattered_boxes(contour, base.mission.loop, spec))
      scenario.obstacles.push_back(std::move(box));
    // The workspace holds them all (it only bounds the robot; walls would move with it).
    if (!scenario.workspace.walls) {
      for (const auto& o : scenario.obstacles) {
        scenario.workspace.min_m = scenario.workspace.min_m.cwiseMin(o.position_m - Eigen::Vector2d::Constant(1.0));
        scenario.workspace.max_m = scenario.workspace.max_m.cwiseMax(o.position_m + Eigen::Vector2d::Constant(1.0));
      }
    }
    worlds.push_back(std::move(scenario));
  }
  // Every run of every world must end where the empty world's first run ended.
  const Measured reference = measure(worlds.front(), runs);
  bool same_path = true;
  auto measure_all = [&](bool listed) {
    std::vector<std::vector<double>> rtf(worlds.size());
    for (int r = 0; r < options.repeat; ++r) {
      for (std::size_t i = 0; i < worlds.size(); ++i) {
        sim::Scenario scenario = worlds[i];
        scenario.physics.scenery_in_object_list = listed;
        const Measured m = measure(scenario, runs);
        rtf[i].push_back(m.real_time_factor);
        same_path = same_path && same_end(m, reference);
      }
    }
    std::vector<double> medians;
    for (const auto& values : rtf) medians.push_back(median(values));
    return medians;
  };
  const std::vector<double> out = measure_all(false);
  const std::vector<double> listed = measure_all(true);
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    std::printf("  | %lld | %.0f | %.2f | %.0f | %.2f |\n", static_cast<long long>(counts[i]), out[i], out[i] / out[0],
                listed[i], listed[i] / listed[0]);
  }
  std::printf("\n  every run drove the same path as the empty world's: %s\n\n",
              same_path ? "yes" : "NO (boxes were seen, or the two ways differ)");
  std::fflush(stdout);

  // A large mesh obstacle against the same building as one box.
  const Building b = building_beside(base, 0.35);
  const fs::path obj = out_dir / "building.obj";
  const std::int64_t triangles = sim::bench::write_building_obj(obj, b.size_m, 100000);
  std::vector<double> load_s;
  for (int r = 0; r < options.repeat; ++r) {
    const auto start = Clock::now();
    const sim::ObstacleShape shape = sim::build_obstacle_shape(building_mesh(b, obj), 0);
    load_s.push_back(seconds_since(start));
  }
  std::printf("  A %.0f x %.0f x %.0f m building %.2f m beside the first leg: one box, or a mesh of %lld triangles\n",
              b.size_m.x(), b.size_m.y(), b.size_m.z(), 0.35, static_cast<long long>(triangles));
  std::printf("  (%s, %.1f MB). The mesh loads (OBJ read, BVH built) in %.3f s.\n\n", obj.filename().c_str(),
              static_cast<double>(fs::file_size(obj)) / 1e6, median(load_s));
  std::printf("  | building as | rays | x real time | a scan beside it (us) | vs the box |\n");
  std::printf("  |---|---|---|---|---|\n");
  for (const std::int64_t rays : {72, 360, 1440}) {
    sim::Scenario boxed = base;
    boxed.sensor.ray_count = rays;
    boxed.obstacles.push_back(building_box(b));
    sim::Scenario meshed = base;
    meshed.sensor.ray_count = rays;
    meshed.obstacles.push_back(building_mesh(b, obj));
    const double box_rtf = median_speed(boxed, options.repeat, runs);
    const double mesh_rtf = median_speed(meshed, options.repeat, runs);
    const double box_us = scan_us_beside(boxed, b, options.repeat);
    const double mesh_us = scan_us_beside(meshed, b, options.repeat);
    std::printf("  | box | %lld | %.0f | %.1f | 1.00 |\n", static_cast<long long>(rays), box_rtf, box_us);
    std::printf("  | %lld-triangle mesh | %lld | %.0f | %.1f | %.2f |\n", static_cast<long long>(triangles),
                static_cast<long long>(rays), mesh_rtf, mesh_us, mesh_us / box_us);
    std::fflush(stdout);
  }
  std::printf("\n");
}

}  // namespace protean::tools
