# The paper's patrol contour and case-1 FTOs with a U (1.4 m pocket, 2 m deep) on the
# bottom edge, its pocket facing the robot as it comes from (11, 1) toward (1, 1).
version: 1
name: trap_u_on_contour
description: "A U facing the robot on the patrol contour, case-1 FTOs, 2 laps"
workspace: {min_m: [0, 0], max_m: [12, 12], walls: true}
robot: {start: {position_m: [1, 1], yaw_deg: 90}}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [2, 20], t_a_range_s: [0.3, 2.5]}
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 2, stuck_timeout_s: 200}
metrics: {cross_section_point_m: [8, 1], cross_section_axis: x, compare_with_fto_free: false}
obstacles:
  - {type: box, name: bottom, position_m: [4.4, 1], size_m: [0.2, 1.8, 0.5]}
  - {type: box, name: upper arm, position_m: [5.4, 1.8], size_m: [2.2, 0.2, 0.5]}
  - {type: box, name: lower arm, position_m: [5.4, 0.2], size_m: [2.2, 0.2, 0.5]}
