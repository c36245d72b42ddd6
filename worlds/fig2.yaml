# The paper's figure 2 (an FTO covering the goal): start (0.1, 4), goal (4, 4) inside
# the square FTO (2,2), (2,6), (6,6), (6,2). The robot goes round the square until it
# vanishes (t_a = 60 s here), then heads for the goal.
version: 1
name: fig2
description: "Figure 2: the FTO covers the goal; the robot circles it until it vanishes"
# The paper starts the robot at x = 0.1 m; the workspace begins 1 m before, so that its
# body (0.15 m behind its centre) is inside it.
workspace: {min_m: [-1, 0], max_m: [8, 8]}
robot: {start: {position_m: [0.1, 4], yaw_deg: 0}}
fto:
  source: scripted
  scripted:
    - {polygon_m: [[2, 2], [6, 2], [6, 6], [2, 6]], start_s: 0, active_s: 60}
mission: {waypoints_m: [[4, 4]], loop: false, laps: 1, stuck_timeout_s: 120}
