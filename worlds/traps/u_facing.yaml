# A trap for local avoiders: a U whose pocket (1.6 m wide, 2 m deep, far wider than the
# robot plus twice its clearance) faces the robot, with the goal 3 m behind its bottom.
# Driving straight at the goal leads into the pocket; only following the boundary out
# of it and round an arm's end reaches the goal.
version: 1
name: trap_u_facing
description: "A roomy U facing the robot, the goal behind it"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[8.3, 6]], loop: false, laps: 1, stuck_timeout_s: 200}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: bottom, position_m: [5.2, 6], size_m: [0.2, 2.0, 0.5]}
  - {type: box, name: upper arm, position_m: [4.2, 6.9], size_m: [2.2, 0.2, 0.5]}
  - {type: box, name: lower arm, position_m: [4.2, 5.1], size_m: [2.2, 0.2, 0.5]}
