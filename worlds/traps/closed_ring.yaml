# The goal inside a closed ring of walls: unreachable. A complete avoider must say so
# (status unreachable) after going round once, long before the stuck timeout.
version: 1
name: trap_closed_ring
description: "The goal inside a closed ring: unreachable"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[6, 6]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: west, position_m: [5, 6], size_m: [0.2, 2.2, 0.5]}
  - {type: box, name: east, position_m: [7, 6], size_m: [0.2, 2.2, 0.5]}
  - {type: box, name: south, position_m: [6, 5], size_m: [2.2, 0.2, 0.5]}
  - {type: box, name: north, position_m: [6, 7], size_m: [2.2, 0.2, 0.5]}
