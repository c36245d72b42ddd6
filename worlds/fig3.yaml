# The paper's figure 3 (an FTO overlapping a real obstacle): start (1.5, 0.5), goal
# (1.5, 7), a real triangular obstacle and a square FTO overlapping it (the paper gives
# no coordinates; these are ours). The robot must pass the compound obstacle, the union.
version: 1
name: fig3
description: "Figure 3: a square FTO overlapping a real triangle makes one compound obstacle"
workspace: {min_m: [0, 0], max_m: [6, 8]}
robot: {start: {position_m: [1.5, 0.5], yaw_deg: 90}}
obstacles:
  - {type: prism, name: triangle, position_m: [0, 0], polygon_m: [[0.5, 3.5], [2.5, 3.5], [1.5, 5]], height_m: 0.5}
fto:
  source: scripted
  scripted:
    - {polygon_m: [[1.8, 2.6], [3.4, 2.6], [3.4, 4.2], [1.8, 4.2]], start_s: 0, active_s: 200}
mission: {waypoints_m: [[1.5, 7]], loop: false, laps: 1, stuck_timeout_s: 120}
