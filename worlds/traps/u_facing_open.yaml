# A U (1.4 m pocket, 2 m deep) on the bottom side of the paper's contour, its pocket facing
# the robot as it comes from (11, 1), in the open 12 m workspace, with frequent FTOs
# (t_s 0-10 s, t_a 0.3-2.5 s). FTOs appearing while TangentBug went round the U used to
# keep it circling in the pocket until stuck; they are held back while it does.
version: 1
name: u_facing_open
description: "A U facing the robot on the contour, open workspace, case-3 FTOs, 3 laps"
workspace: {min_m: [0, 0], max_m: [12, 12]}
physics: {physics_hz: 120}
robot: {start: {position_m: [1, 1], yaw_deg: 90}}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [0, 10], t_a_range_s: [0.3, 2.5]}
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 3, stuck_timeout_s: 200}
metrics: {cross_section_point_m: [8, 1], cross_section_axis: x, compare_with_fto_free: false}
obstacles:
  - {type: box, name: bottom, position_m: [4.4, 1], size_m: [0.2, 1.8, 0.5]}
  - {type: box, name: upper arm, position_m: [5.4, 1.8], size_m: [2.2, 0.2, 0.5]}
  - {type: box, name: lower arm, position_m: [5.4, 0.2], size_m: [2.2, 0.2, 0.5]}
