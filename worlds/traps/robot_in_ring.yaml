# The robot shut in a closed ring, the goal outside: unreachable from the start. The
# robot goes round the inside once and says so.
version: 1
name: trap_robot_in_ring
description: "The robot inside a closed ring, the goal outside: unreachable"
robot: {start: {position_m: [6, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[10, 6]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: south, position_m: [6, 4.5], size_m: [3.2, 0.2, 0.5]}
  - {type: box, name: east, position_m: [7.5, 6], size_m: [0.2, 3.2, 0.5]}
  - {type: box, name: north, position_m: [6, 7.5], size_m: [3.2, 0.2, 0.5]}
  - {type: box, name: west, position_m: [4.5, 6], size_m: [0.2, 3.2, 0.5]}
