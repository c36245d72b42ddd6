#pragma once
// A whole scenario: everything one run needs, resolved (defaults filled in, paths
// absolute). Only the scenario loader reads YAML; everything else reads these structs.

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/core/controller_config.hpp"
#include "controllers/fto/fto_config.hpp"
#include "controllers/mission/mission_config.hpp"
#include "controllers/strategy/strategy_config.hpp"
#include "controllers/team/team_config.hpp"
#include "sim/robot/robot_config.hpp"
#include "sim/scenario/metrics_config.hpp"
#include "sim/scenario/output_config.hpp"
#include "sim/sensor/range_sensor_config.hpp"
#include "sim/world/world_config.hpp"

namespace protean::sim {

struct Scenario {
  std::int64_t version = 1;  ///< scenario format version
  std::string name = "unnamed";
  std::string description;
  std::int64_t seed = 1;    ///< master seed: sensor noise, non-chaotic FTO sources
  double duration_s = 0.0;  ///< simulated-time cap (s); 0: until the mission ends
  WorkspaceConfig workspace;
  GroundConfig ground;
  std::vector<ObstacleConfig> obstacles;
  PhysicsConfig physics;
  RobotConfig robot;
  RangeSensorConfig sensor;
  controllers::ControllerConfig controller;
  controllers::FtoConfig fto;
  controllers::StrategyConfig strategy;
  controllers::MissionConfig mission;
  controllers::TeamConfig team;
  std::vector<std::string> plugins;  ///< plugin libraries the run loads (absolute paths)
  MetricsConfig metrics;
  OutputConfig output;
};

}  // namespace protean::sim
