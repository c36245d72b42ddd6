# A U inside a U, both facing the robot: out of the inner pocket the robot lands in the
# outer one, and must follow its way out of both before going round.
version: 1
name: trap_nested_u
description: "Two nested U's facing the robot, the goal behind them"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[10, 6]], loop: false, laps: 1, stuck_timeout_s: 300}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: outer bottom, position_m: [7.5, 6], size_m: [0.2, 6.2, 0.5]}
  - {type: box, name: outer south arm, position_m: [5.25, 3], size_m: [4.7, 0.2, 0.5]}
  - {type: box, name: outer north arm, position_m: [5.25, 9], size_m: [4.7, 0.2, 0.5]}
  - {type: box, name: inner bottom, position_m: [6, 6], size_m: [0.2, 3.2, 0.5]}
  - {type: box, name: inner south arm, position_m: [5, 4.5], size_m: [2.2, 0.2, 0.5]}
  - {type: box, name: inner north arm, position_m: [5, 7.5], size_m: [2.2, 0.2, 0.5]}
