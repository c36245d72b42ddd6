#pragma once
// 3D frames of a running simulation: a perspective view (chase camera behind the robot,
// or a fixed overview) with simple lighting of the ground and its friction patches, the
// obstacles, the robot's chassis, wheels (a stripe shows them turn) and caster at their
// simulated poses, the sensor's ray fan (hits in red), the active FTO as a translucent
// ghost wall, and the trail so far; a 1 m floor grid and soft contact shadows give
// scale and contact; drawn 2x supersampled (antialiased), with an overlay naming the
// simulated time, the lap and the FTO state. A team's frame draws every robot on duty,
// each with its chassis, trail and FTOs in a colour of its own (trajectory.png's), the
// camera on the first.

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "sim/run/simulation.hpp"

namespace protean::render {

enum class CameraMode { chase, overview };

struct Camera {
  Eigen::Vector3d eye_m;
  Eigen::Vector3d target_m;
  double fov_y_deg = 50.0;
  /// Pixel (x right, y down) of a world point on a width x height image; empty if behind.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_W, int width, int height) const;
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;
};

/// One robot in a frame: its run, its path so far and its colours.
struct SceneRobot {
  const sim::Simulation* simulation = nullptr;
  const std::vector<Eigen::Vector2d>* trail_m = nullptr;
  Rgba chassis{235, 120, 30, 255};
  Rgba trail{31, 119, 180, 255};
  Rgba fto{230, 40, 40, 255};
};

class SceneRenderer {
 public:
  SceneRenderer(const sim::Scenario& scenario, int width_px, int height_px, CameraMode mode);
  ~SceneRenderer();

  /// The camera for the robot's current pose.
  Camera camera_for(const sim::Simulation& simulation) const;
  /// Draws the simulation's current state; `trail_m` is the path so far.
  Image draw(const sim::Simulation& simulation, const std::vector<Eigen::Vector2d>& trail_m);
  /// Draws a team's state: every robot given, the camera on the first.
  Image draw(std::span<const SceneRobot> robots);

  static constexpr Rgba kChassis{235, 120, 30, 255};
  /// Each side drawn this many times larger, then averaged down: antialiasing.
  static constexpr int kSupersample = 2;

 private:
  struct StaticMesh {
    std::vector<Eigen::Vector3d> vertices_m;
    std::vector<std::array<int, 3>> triangles;
  };
  int width_;
  int height_;
  CameraMode mode_;
  sim::Scenario scenario_;
  std::vector<sim::ObstacleConfig> solids_;               ///< the obstacles and the workspace's walls
  std::vector<StaticMesh> obstacles_;                     ///< world-frame triangles of mesh solids
  std::vector<std::vector<Eigen::Vector2d>> footprints_;  ///< each solid's outline on the ground

  // The frame's layers, in drawing order (draw).
  void set_up_view(const Camera& camera) const;
  void draw_ground(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;
  void draw_grid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;
  void draw_shadows(std::span<const SceneRobot> robots) const;
  void draw_obstacles() const;
  void draw_robot(const sim::Engine& robot, Rgba chassis) const;
  void draw_rays(const sim::Simulation& simulation) const;
  void draw_trail(const std::vector<Eigen::Vector2d>& trail_m, Rgba colour) const;
  void draw_active_ftos(const sim::Simulation& simulation, Rgba colour) const;
  void draw_overlay(Image& image, std::span<const SceneRobot> robots) const;
  OffscreenContext context_;
};

}  // namespace protean::render
