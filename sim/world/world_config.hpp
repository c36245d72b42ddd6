#pragma once
// What the static world is made of: workspace, ground, obstacles, physics settings.
// Filled by the scenario loader; the world builder turns it into Bullet objects.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace protean::sim {

/// The rectangle the mission happens in (world frame, z up): the robot's footprint
/// never leaves it.
struct WorkspaceConfig {
  Eigen::Vector2d min_m{0.0, 0.0};    ///< lower-left corner (m)
  Eigen::Vector2d max_m{12.0, 12.0};  ///< upper-right corner (m)
  bool walls = false;                 ///< the border is a real wall (sensed, solid)
  bool fence = true;                  ///< the avoider knows the border (senses it as a wall when there is none)
};

/// An axis-aligned region of the ground with its own friction coefficient.
struct FrictionPatchConfig {
  std::string name;
  Eigen::Vector2d min_m{0.0, 0.0};  ///< lower-left corner (m)
  Eigen::Vector2d max_m{1.0, 1.0};  ///< upper-right corner (m)
  double friction = 0.1;            ///< Coulomb coefficient of the ground here
};

struct GroundConfig {
  double friction = 0.8;                     ///< Coulomb coefficient of the ground
  double rolling_friction = 0.0;             ///< Bullet rolling-friction coefficient of the ground
  std::vector<FrictionPatchConfig> patches;  ///< later patches win where they overlap
};

enum class ObstacleType { box, prism, mesh };

/// A static obstacle standing on the ground, placed by its reference point and yaw.
struct ObstacleConfig {
  ObstacleType type = ObstacleType::box;
  std::string name;
  Eigen::Vector2d position_m{0.0, 0.0};    ///< reference point in the world (m)
  double yaw_deg = 0.0;                    ///< rotation about z (deg, as a person writes it)
  Eigen::Vector3d size_m{1.0, 1.0, 0.5};   ///< box: full extents (m)
  std::vector<Eigen::Vector2d> polygon_m;  ///< prism: outline in its own frame (m)
  double height_m = 0.5;                   ///< prism: extrusion height (m)
  std::string mesh_file;                   ///< mesh: OBJ file (absolute once resolved)
  double mesh_scale = 1.0;                 ///< mesh: uniform scale of the OBJ
};

/// What moves the robot: Bullet's multibody on wheel torques, or the paper's idealised
/// unicycle (sim/engine/).
enum class EngineKind { bullet, kinematic };

struct PhysicsConfig {
  EngineKind engine = EngineKind::bullet;
  std::int64_t physics_hz = 240;  ///< fixed physics step rate (Hz)
  std::int64_t solver_iterations = 10;
  double gravity_mps2 = 9.81;  ///< magnitude, pointing -z (m/s^2)
  double max_speed_mps = 5.0;  ///< a robot body faster than this is a blow-up (m/s)
  /// Not a scenario key: true puts the ground and obstacles in Bullet's object list as
  /// Bullet's examples do, so every step visits each of them (see PhysicsWorld). The
  /// reference that a test and `protean bench --what scaling-world` compare against.
  bool scenery_in_object_list = false;
};

}  // namespace protean::sim
