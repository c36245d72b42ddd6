# The goal inside a 3 m x 3 m room whose only door (1 m) is on the far side: the robot
# meets the room's back wall first and must go round it to the door and in.
version: 1
name: trap_room_door_away
description: "The goal in a room whose door faces away from the robot"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[6.5, 6]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: west wall, position_m: [5.1, 6], size_m: [0.2, 3.2, 0.5]}
  - {type: box, name: south wall, position_m: [6.5, 4.5], size_m: [3.0, 0.2, 0.5]}
  - {type: box, name: north wall, position_m: [6.5, 7.5], size_m: [3.0, 0.2, 0.5]}
  - {type: box, name: east wall south, position_m: [7.9, 5.0], size_m: [0.2, 1.2, 0.5]}
  - {type: box, name: east wall north, position_m: [7.9, 7.0], size_m: [0.2, 1.2, 0.5]}
