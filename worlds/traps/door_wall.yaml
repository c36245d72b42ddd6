# A closed workspace split from border to border by a wall with one 1 m door, 4 m off
# the straight line from start to goal: the only way is along the wall to the door.
version: 1
name: trap_door_wall
description: "A border-to-border wall with one door off the straight line"
workspace: {min_m: [0, 0], max_m: [12, 12], walls: true}
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[11, 6]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: wall south, position_m: [6, 4.75], size_m: [0.2, 9.5, 0.5]}
  - {type: box, name: wall north, position_m: [6, 11.25], size_m: [0.2, 1.5, 0.5]}
