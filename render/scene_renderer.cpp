#include "render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "controllers/core/angles.hpp"
#include "controllers/core/body_footprint.hpp"
#include "controllers/geometry/polygon.hpp"
#include "render/font.hpp"
#include "render/gl_api.hpp"
#include "render/run_folder_plot.hpp"
#include "sim/world/mesh_loader.hpp"
#include "sim/world/obstacle_footprint.hpp"
#include "sim/world/workspace_walls.hpp"

namespace protean::render {

namespace {

void set_colour(Rgba c, float alpha_scale = 1.0f) {
  const GLfloat rgba[] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, alpha_scale * c.a / 255.0f};
  gl::api().Color4fv(rgba);
}

void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  gl::api().Normal3d(n.x(), n.y(), n.z());
  gl::api().Vertex3d(a.x(), a.y(), a.z());
  gl::api().Vertex3d(b.x(), b.y(), b.z());
  gl::api().Vertex3d(c.x(), c.y(), c.z());
}

/// A vertical prism from a footprint, as triangles.
void extruded(const std::vector<Eigen::Vector2d>& footprint, double z0, double z1) {
  gl::api().Begin(GL_TRIANGLES);
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const auto& a = footprint[i];
    const auto& b = footprint[(i + 1) % footprint.size()];
    const Eigen::Vector3d a0(a.x(), a.y(), z0), b0(b.x(), b.y(), z0), a1(a.x(), a.y(), z1), b1(b.x(), b.y(), z1);
    const bool ccw = controllers::geometry::signed_area2(footprint) > 0;
    if (ccw) {
      triangle(a0, b0, b1);
      triangle(a0, b1, a1);
    } else {
      triangle(a0, b1, b0);
      triangle(a0, a1, b1);
    }
  }
  for (const auto& t : controllers::geometry::triangulate(footprint)) {
    triangle({footprint[t[0]].x(), footprint[t[0]].y(), z1}, {footprint[t[1]].x(), footprint[t[1]].y(), z1},
             {footprint[t[2]].x(), footprint[t[2]].y(), z1});
  }
  gl::api().End();
}

void box(const Eigen::Isometry3d& X, const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  Eigen::Vector3d c[8];
  for (int i = 0; i < 8; ++i)
    c[i] = X * Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  gl::api().Begin(GL_TRIANGLES);
  for (const auto& f : faces) {
    triangle(c[f[0]], c[f[1]], c[f[2]]);
    triangle(c[f[0]], c[f[2]], c[f[3]]);
  }
  gl::api().End();
}

void cylinder(const Eigen::Isometry3d& X, double radius, double length, Rgba colour) {
  constexpr int kSides = 24;
  gl::api().Begin(GL_TRIANGLES);
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kSides;
    const double a1 = 2 * std::numbers::pi * (i + 1) / kSides;
    // One dark stripe makes the wheel's rotation visible.
    set_colour(i == 0 ? Rgba{240, 240, 240, 255} : colour);
    const Eigen::Vector3d p0 = X * Eigen::Vector3d(radius * std::cos(a0), radius * std::sin(a0), -0.5 * length);
    const Eigen::Vector3d p1 = X * Eigen::Vector3d(radius * std::cos(a1), radius * std::sin(a1), -0.5 * length);
    const Eigen::Vector3d q0 = X * Eigen::Vector3d(radius * std::cos(a0), radius * std::sin(a0), 0.5 * length);
    const Eigen::Vector3d q1 = X * Eigen::Vector3d(radius * std::cos(a1), radius * std::sin(a1), 0.5 * length);
    const Eigen::Vector3d c0 = X * Eigen::Vector3d(0, 0, -0.5 * length);
    const Eigen::Vector3d c1 = X * Eigen::Vector3d(0, 0, 0.5 * length);
    triangle(p0, p1, q1);
    triangle(p0, q1, q0);
    triangle(c1, q0, q1);
    triangle(c0, p1, p0);
  }
  gl::api().End();
}

void load(const Eigen::Matrix4d& m) { gl::api().LoadMatrixd(m.data()); }

}  // namespace

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = (target_m - eye_m).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye_m);
  m(1, 3) = -u.dot(eye_m);
  m(2, 3) = f.dot(eye_m);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double n = 0.05;
  const double f = 200.0;
  const double t = 1.0 / std::tan(0.5 * controllers::deg_to_rad(fov_y_deg));
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& p, int width, int height) const {
  const Eigen::Vector4d clip = projection(static_cast<double>(width) / height) * view() * p.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height);
}

SceneRenderer::SceneRenderer(const sim::Scenario& scenario, int width_px, int height_px, CameraMode mode)
    : width_(width_px),
      height_(height_px),
      mode_(mode),
      scenario_(scenario),
      solids_(sim::solid_obstacles(scenario.workspace, scenario.obstacles)),
      context_(width_px * kSupersample, height_px * kSupersample) {
  for (std::size_t i = 0; i < solids_.size(); ++i) {
    const auto& o = solids_[i];
    StaticMesh mesh;
    if (o.type == sim::ObstacleType::mesh) {
      const auto loaded = sim::load_obj_mesh(o.mesh_file, o.mesh_scale, "obstacles[" + std::to_string(i) + "].file");
      const Eigen::Isometry3d X = Eigen::Translation3d(o.position_m.x(), o.position_m.y(), 0.0) *
                                  Eigen::AngleAxisd(controllers::deg_to_rad(o.yaw_deg), Eigen::Vector3d::UnitZ());
      for (const auto& v : loaded.vertices_m) mesh.vertices_m.push_back(X * v);
      mesh.triangles = loaded.triangles;
    }
    if (o.type == sim::ObstacleType::mesh) {
      // The outline from the mesh just read (as obstacle_footprint: its hull from above).
      std::vector<Eigen::Vector2d> plan;
      for (const auto& v : mesh.vertices_m) plan.emplace_back(v.x(), v.y());
      footprints_.push_back(sim::convex_hull(std::move(plan)));
    } else {
      footprints_.push_back(sim::obstacle_footprint(o, i));
    }
    obstacles_.push_back(std::move(mesh));
  }
}

SceneRenderer::~SceneRenderer() = default;

Camera SceneRenderer::camera_for(const sim::Simulation& simulation) const {
  const auto pose = simulation.engine().pose();
  const Eigen::Vector3d robot(pose.x_m, pose.y_m, 0.1);
  const Eigen::Vector3d heading(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad), 0.0);
  if (mode_ == CameraMode::chase)
    return {robot - 1.3 * heading + Eigen::Vector3d(0, 0, 0.9), robot + 0.5 * heading, 50.0};
  const Eigen::Vector2d lo = scenario_.workspace.min_m;
  const Eigen::Vector2d hi = scenario_.workspace.max_m;
  const Eigen::Vector3d centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.0);
  const double span = (hi - lo).maxCoeff();
  return {centre + Eigen::Vector3d(0.0, -0.85 * span, 0.95 * span), centre, 45.0};
}

Image SceneRenderer::draw(const sim::Simulation& simulation, const std::vector<Eigen::Vector2d>& trail_m) {
  const SceneRobot robot{&simulation, &trail_m, kChassis};
  return draw(std::span<const SceneRobot>(&robot, 1));
}

Image SceneRenderer::draw(std::span<const SceneRobot> robots) {
  set_up_view(camera_for(*robots.front().simulation));
  // The floor one metre beyond the workspace on every side.
  const Eigen::Vector2d lo = scenario_.workspace.min_m - Eigen::Vector2d(1, 1);
  const Eigen::Vector2d hi = scenario_.workspace.max_m + Eigen::Vector2d(1, 1);
  draw_ground(lo, hi);
  draw_grid(lo, hi);
  draw_shadows(robots);
  gl::api().Enable(GL_LIGHTING);
  draw_obstacles();
  for (const SceneRobot& r : robots) draw_robot(r.simulation->engine(), r.chassis);
  gl::api().Disable(GL_LIGHTING);
  for (const SceneRobot& r : robots) draw_rays(*r.simulation);
  for (const SceneRobot& r : robots) {
    if (r.trail_m != nullptr) draw_trail(*r.trail_m, r.trail);
  }
  for (const SceneRobot& r : robots) draw_active_ftos(*r.simulation, r.fto);
  gl::api().Finish();
  Image image = downsample_gl_buffer(context_.pixels(), width_ * kSupersample, height_ * kSupersample, kSupersample);
  draw_overlay(image, robots);
  return image;
}

void SceneRenderer::set_up_view(const Camera& camera) const {
  gl::api().Viewport(0, 0, width_ * kSupersample, height_ * kSupersample);
  gl::api().ClearColor(0.85f, 0.9f, 0.97f, 1.0f);
  gl::api().Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl::api().Enable(GL_DEPTH_TEST);
  gl::api().MatrixMode(GL_PROJECTION);
  load(camera.projection(static_cast<double>(width_) / height_));
  gl::api().MatrixMode(GL_MODELVIEW);
  load(camera.view());
  gl::api().Enable(GL_LIGHTING);
  gl::api().Enable(GL_LIGHT0);
  gl::api().Enable(GL_COLOR_MATERIAL);
  gl::api().ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl::api().Enable(GL_NORMALIZE);
  const GLfloat light_direction[] = {0.3f, -0.5f, 1.0f, 0.0f};  // w = 0: a directional light
  const GLfloat ambient[] = {0.35f, 0.35f, 0.35f, 1.0f};
  gl::api().Lightfv(GL_LIGHT0, GL_POSITION, light_direction);
  gl::api().LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  gl::api().LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

/// The ground and its friction patches, lit.
void SceneRenderer::draw_ground(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  set_colour({200, 200, 195, 255});
  gl::api().Begin(GL_QUADS);
  gl::api().Normal3d(0, 0, 1);
  gl::api().Vertex3d(lo.x(), lo.y(), 0);
  gl::api().Vertex3d(hi.x(), lo.y(), 0);
  gl::api().Vertex3d(hi.x(), hi.y(), 0);
  gl::api().Vertex3d(lo.x(), hi.y(), 0);
  for (const auto& patch : scenario_.ground.patches) {
    set_colour({120, 170, 240, 255});
    gl::api().Vertex3d(patch.min_m.x(), patch.min_m.y(), 0.002);
    gl::api().Vertex3d(patch.max_m.x(), patch.min_m.y(), 0.002);
    gl::api().Vertex3d(patch.max_m.x(), patch.max_m.y(), 0.002);
    gl::api().Vertex3d(patch.min_m.x(), patch.max_m.y(), 0.002);
  }
  gl::api().End();
}

/// A 1 m floor grid, for scale (unlit from here on).
void SceneRenderer::draw_grid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const {
  gl::api().Disable(GL_LIGHTING);
  set_colour({165, 165, 160, 255});
  gl::api().LineWidth(1.0f * kSupersample);
  gl::api().Begin(GL_LINES);
  for (double x = std::ceil(lo.x()); x <= hi.x(); x += 1.0) {
    gl::api().Vertex3d(x, lo.y(), 0.003);
    gl::api().Vertex3d(x, hi.y(), 0.003);
  }
  for (double y = std::ceil(lo.y()); y <= hi.y(); y += 1.0) {
    gl::api().Vertex3d(lo.x(), y, 0.003);
    gl::api().Vertex3d(hi.x(), y, 0.003);
  }
  gl::api().End();
}

/// Soft contact shadows under the obstacles and the robot: the footprint grown in steps,
/// each a faint dark layer, darkest where they all overlap.
void SceneRenderer::draw_shadows(std::span<const SceneRobot> robots) const {
  std::vector<std::vector<Eigen::Vector2d>> shadows;
  for (const SceneRobot& r : robots) {
    const auto& robot_engine = r.simulation->engine();
    const auto corners = controllers::footprint_corners_W(robot_engine.description().footprint(), robot_engine.pose());
    shadows.emplace_back(corners.begin(), corners.end());
  }
  for (std::size_t i = 0; i < solids_.size(); ++i) shadows.push_back(footprints_[i]);
  gl::api().Enable(GL_BLEND);
  gl::api().BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl::api().DepthMask(GL_FALSE);
  for (const auto& outline : shadows) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& p : outline) centre += p;
    centre /= static_cast<double>(outline.size());
    for (const double grow_m : {0.08, 0.05, 0.025, 0.0}) {
      set_colour({0, 0, 0, 255}, 0.10f);
      gl::api().Begin(GL_TRIANGLE_FAN);
      gl::api().Vertex3d(centre.x(), centre.y(), 0.004);
      for (std::size_t k = 0; k <= outline.size(); ++k) {
        const Eigen::Vector2d p = outline[k % outline.size()];
        const Eigen::Vector2d away =
            (p - centre).norm() > 1e-9 ? Eigen::Vector2d((p - centre).normalized()) : Eigen::Vector2d::Zero();
        const Eigen::Vector2d q = p + grow_m * away;
        gl::api().Vertex3d(q.x(), q.y(), 0.004);
      }
      gl::api().End();
    }
  }
  gl::api().DepthMask(GL_TRUE);
  gl::api().Disable(GL_BLEND);
}

void SceneRenderer::draw_obstacles() const {
  set_colour({110, 110, 120, 255});
  for (std::size_t i = 0; i < solids_.size(); ++i) {
    const auto& o = solids_[i];
    if (o.type == sim::ObstacleType::mesh) {
      gl::api().Begin(GL_TRIANGLES);
      for (const auto& t : obstacles_[i].triangles) {
        triangle(obstacles_[i].vertices_m[t[0]], obstacles_[i].vertices_m[t[1]], obstacles_[i].vertices_m[t[2]]);
      }
      gl::api().End();
    } else {
      extruded(footprints_[i], 0.0, o.type == sim::ObstacleType::box ? o.size_m.z() : o.height_m);
    }
  }
}

/// The robot's links at their simulated poses.
void SceneRenderer::draw_robot(const sim::Engine& robot, Rgba chassis) const {
  const auto& links = robot.description().links;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Eigen::Isometry3d X_WL = robot.link_transform(static_cast<int>(i));
    for (const auto& shape : links[i].shapes) {
      const Eigen::Isometry3d X = X_WL * shape.X_LS;
      switch (shape.kind) {
        case sim::ShapeDescription::Kind::box:
          set_colour(chassis);
          box(X, shape.box_size_m);
          break;
        case sim::ShapeDescription::Kind::cylinder:
          cylinder(X, shape.radius_m, shape.length_m, {40, 40, 45, 255});
          break;
        case sim::ShapeDescription::Kind::sphere:
          set_colour({60, 60, 60, 255});
          box(X, Eigen::Vector3d::Constant(1.6 * shape.radius_m));
          break;
        case sim::ShapeDescription::Kind::mesh:
          set_colour(chassis);
          gl::api().Begin(GL_TRIANGLES);
          for (const auto& t : shape.triangles) {
            triangle(X * shape.vertices_m[t[0]], X * shape.vertices_m[t[1]], X * shape.vertices_m[t[2]]);
          }
          gl::api().End();
          break;
      }
    }
  }
}

/// The sensed ray fan: red where a ray hits (real or fictive), green where it is free.
void SceneRenderer::draw_rays(const sim::Simulation& simulation) const {
  const sim::Engine& robot = simulation.engine();
  const auto& scan = simulation.sensed_scan();
  if (!scan.range_m.empty()) {
    const Eigen::Isometry3d X = robot.chassis_transform();
    const Eigen::Vector3d origin = X * simulation.scenario().sensor.mount_position_m;
    const double yaw = robot.pose().yaw_rad;
    gl::api().LineWidth(1.0f * kSupersample);
    gl::api().Begin(GL_LINES);
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
      const double a = yaw + scan.angle_rad[i];
      const Eigen::Vector3d end = origin + scan.range_m[i] * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      set_colour(scan.hit(i) ? Rgba{230, 30, 30, 255} : Rgba{40, 180, 60, 255});
      gl::api().Vertex3d(origin.x(), origin.y(), origin.z());
      gl::api().Vertex3d(end.x(), end.y(), end.z());
    }
    gl::api().End();
  }
}

void SceneRenderer::draw_trail(const std::vector<Eigen::Vector2d>& trail_m, Rgba colour) const {
  set_colour(colour);
  gl::api().LineWidth(2.0f * kSupersample);
  gl::api().Begin(GL_LINE_STRIP);
  for (const auto& p : trail_m) gl::api().Vertex3d(p.x(), p.y(), 0.005);
  gl::api().End();
}

/// The active FTO as a translucent ghost wall.
void SceneRenderer::draw_active_ftos(const sim::Simulation& simulation, Rgba colour) const {
  gl::api().Enable(GL_BLEND);
  gl::api().BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl::api().DepthMask(GL_FALSE);
  set_colour(colour, 0.35f);
  for (const auto* fto : simulation.injector().active()) extruded(fto->polygon_m, 0.0, 0.35);
  gl::api().DepthMask(GL_TRUE);
  gl::api().Disable(GL_BLEND);
}

void SceneRenderer::draw_overlay(Image& image, std::span<const SceneRobot> robots) const {
  // What a person watching needs to read: the simulated time, the lap, the FTO state (for
  // a team: each robot's laps done and how many FTOs are up).
  const sim::Simulation& simulation = *robots.front().simulation;
  const auto active = simulation.injector().active_index();
  char line[160];
  bool any_active = active.has_value();
  if (robots.size() == 1) {
    std::snprintf(line, sizeof line, "t = %.1f s    lap %lld    %s", simulation.engine().time_s(),
                  static_cast<long long>(simulation.laps_completed() + 1),
                  active ? ("FTO " + std::to_string(*active) + " active").c_str() : "no FTO");
  } else {
    std::string laps;
    std::size_t ftos = 0;
    for (const SceneRobot& r : robots) {
      laps += (laps.empty() ? "" : " ") + std::to_string(r.simulation->laps_completed());
      ftos += r.simulation->injector().active().size();
    }
    any_active = ftos > 0;
    std::snprintf(line, sizeof line, "t = %.1f s    %zu robots, laps done %s    %zu FTO%s active",
                  simulation.engine().time_s(), robots.size(), laps.c_str(), ftos, ftos == 1 ? "" : "s");
  }
  const Font& font = Font::sans();
  const double em = std::max(11.0, 0.032 * height_);
  const double pad = 0.5 * em;
  const double w = font.width_px(line, em) + 2 * pad;
  const double h = font.cap_height_px(em) + 2 * pad;
  // A translucent white box under the text.
  for (int y = 0; y < static_cast<int>(std::ceil(h)) && y + 4 < image.height; ++y) {
    for (int x = 0; x < static_cast<int>(std::ceil(w)) && x + 4 < image.width; ++x) {
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y + 4) * static_cast<std::size_t>(image.width) +
                                     static_cast<std::size_t>(x + 4)) *
                                    4];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((p[k] + 3 * 255) / 4);
    }
  }
  font.draw(image, 4 + pad, 4 + pad + font.cap_height_px(em), line,
            any_active ? Rgba{200, 30, 30, 255} : Rgba{30, 30, 30, 255}, em);
}

}  // namespace protean::render
