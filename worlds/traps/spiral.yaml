# The goal at the heart of a square spiral whose way in starts on the far side: the
# robot must follow the outer arm round, then the inner one, always the same way.
version: 1
name: trap_spiral
description: "The goal at the centre of a two-turn spiral"
robot: {start: {position_m: [1, 6], yaw_deg: 0}}
fto: {enabled: false}
mission: {waypoints_m: [[6, 6]], loop: false, laps: 1, stuck_timeout_s: 300}
metrics: {compare_with_fto_free: false}
obstacles:
  - {type: box, name: outer south, position_m: [6, 3], size_m: [4.2, 0.2, 0.5]}
  - {type: box, name: outer east, position_m: [8, 6], size_m: [0.2, 6.2, 0.5]}
  - {type: box, name: outer north, position_m: [5.5, 9], size_m: [5.2, 0.2, 0.5]}
  - {type: box, name: outer west, position_m: [3, 6.6], size_m: [0.2, 5, 0.5]}
  - {type: box, name: inner south, position_m: [4.9, 4.2], size_m: [4, 0.2, 0.5]}
  - {type: box, name: inner east, position_m: [6.8, 6], size_m: [0.2, 3.8, 0.5]}
  - {type: box, name: inner north, position_m: [5.55, 7.8], size_m: [2.7, 0.2, 0.5]}
  - {type: box, name: inner west, position_m: [4.3, 6.65], size_m: [0.2, 2.5, 0.5]}
