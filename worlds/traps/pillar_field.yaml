# A field of pillars (0.3 m square, 1.2 m apart) across the bottom and left edges of
# the paper's patrol contour, with case-1 FTOs: the robot threads the gaps (0.9 m)
# while FTOs push it about, 2 laps.
version: 1
name: trap_pillar_field
description: "Pillars on the patrol contour with case-1 FTOs, 2 laps"
workspace: {min_m: [0, 0], max_m: [12, 12], walls: true}
robot: {start: {position_m: [1, 1], yaw_deg: 90}}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [2, 20], t_a_range_s: [0.3, 2.5]}
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 2, stuck_timeout_s: 200}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x, compare_with_fto_free: false}
obstacles:
  - {type: box, name: pillar 1, position_m: [3.0, 0.4], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 2, position_m: [3.0, 1.6], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 3, position_m: [4.2, 1.0], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 4, position_m: [5.4, 0.4], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 5, position_m: [5.4, 1.6], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 6, position_m: [6.6, 1.0], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 7, position_m: [7.8, 0.4], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 8, position_m: [7.8, 1.6], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 9, position_m: [9.0, 1.0], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 10, position_m: [0.4, 3.0], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 11, position_m: [1.6, 3.0], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 12, position_m: [1.0, 4.2], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 13, position_m: [0.4, 5.4], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 14, position_m: [1.6, 5.4], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 15, position_m: [1.0, 6.6], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 16, position_m: [0.4, 7.8], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 17, position_m: [1.6, 7.8], size_m: [0.3, 0.3, 0.6]}
  - {type: box, name: pillar 18, position_m: [1.0, 9.0], size_m: [0.3, 0.3, 0.6]}
