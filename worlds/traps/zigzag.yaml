# A closed workspace cut by three border walls with their openings at alternate ends:
# the way to the goal zig-zags across the whole workspace twice.
version: 1
name: trap_zigzag
description: "Three staggered walls: a corridor that zig-zags from start to goal"
workspace: {min_m: [0, 0], max_m: [12, 12], walls: true}
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[11, 6]], loop: false, laps: 1, stuck_timeout_s: 300}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: first, position_m: [3, 5.25], size_m: [0.2, 10.7, 0.5]}
  - {type: box, name: second, position_m: [6, 6.75], size_m: [0.2, 10.7, 0.5]}
  - {type: box, name: third, position_m: [9, 5.25], size_m: [0.2, 10.7, 0.5]}
