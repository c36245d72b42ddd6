# A long wall across the way (7 m: fourteen sensor ranges) with the goal behind its
# middle: the robot must follow it all the way to one end and round it.
version: 1
name: trap_long_wall
description: "A wall fourteen sensor ranges long across the path"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[7, 6.3]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: wall, position_m: [4, 6], size_m: [0.2, 7.0, 0.5]}
