# The paper's contour in the paper's 12 m workspace, open (no walls), with pillars between
# the contour and the border, and case-6 FTOs (t_s 0-15 s, t_a 0.3-5 s): dodges of up to
# 1.25 m toward a border 1 m away. Without the mission rules (workspace.fence false,
# fto.dodge_fit ignore) the robot leaves the workspace after the first dodges.
version: 1
name: bounded_pillars
description: "Open 12 m workspace, pillars outside the contour, case-6 FTOs, 3 laps"
workspace: {min_m: [0, 0], max_m: [12, 12]}
physics: {physics_hz: 120}
robot: {start: {position_m: [1, 1], yaw_deg: 90}}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [0, 15], t_a_range_s: [0.3, 5]}
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 3}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x, compare_with_fto_free: false}
obstacles:
  - {type: box, name: pillar west, position_m: [0.35, 4], size_m: [0.3, 0.3, 0.5]}
  - {type: box, name: pillar west 2, position_m: [0.4, 8], size_m: [0.3, 0.3, 0.5]}
  - {type: box, name: pillar north, position_m: [5, 11.6], size_m: [0.3, 0.3, 0.5]}
  - {type: box, name: pillar east, position_m: [11.6, 6], size_m: [0.3, 0.3, 0.5]}
  - {type: box, name: pillar south, position_m: [7, 0.4], size_m: [0.3, 0.3, 0.5]}
