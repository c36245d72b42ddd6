# A loading dock: a U standing on the east border of an open 12 m workspace, open toward
# the inside, its 1.3 m pocket across the right-hand side of the paper's contour; case-4
# FTOs (t_s 0-7 s, t_a 0.3-2.5 s). The robot must go round the dock, not into it nor
# along the border behind it.
version: 1
name: dock_on_border
description: "A dock on the border across the contour, open workspace, case-4 FTOs, 3 laps"
workspace: {min_m: [0, 0], max_m: [12, 12]}
physics: {physics_hz: 120}
robot: {start: {position_m: [1, 1], yaw_deg: 90}}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [0, 7], t_a_range_s: [0.3, 2.5]}
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 3}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x, compare_with_fto_free: false}
obstacles:
  - {type: box, name: back, position_m: [11.9, 6], size_m: [0.2, 1.5, 0.5]}
  - {type: box, name: upper arm, position_m: [11.2, 6.75], size_m: [1.4, 0.2, 0.5]}
  - {type: box, name: lower arm, position_m: [11.2, 5.25], size_m: [1.4, 0.2, 0.5]}
