#pragma once
// Bullet collision filter groups: who collides with whom, and what the sensor rays see.

namespace protean::sim {

inline constexpr int kGroupGround = 1 << 0;
inline constexpr int kGroupObstacle = 1 << 1;
inline constexpr int kGroupRobot = 1 << 2;
inline constexpr int kGroupSensorRay = 1 << 3;

inline constexpr int kMaskGround = kGroupRobot;
inline constexpr int kMaskObstacle = kGroupRobot | kGroupSensorRay;
inline constexpr int kMaskRobot = kGroupGround | kGroupObstacle;
/// Rays see real obstacles only: never the robot's own bodies, never the ground.
inline constexpr int kMaskSensorRay = kGroupObstacle;

}  // namespace protean::sim
