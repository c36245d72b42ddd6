# The paper's figure 1 (effect of t_a): start (0.1, 4), goal (7.4, 4), one square FTO
# with vertices (2,2), (2,6), (6,6), (6,2), active from t = 0. Here t_a = 20 s is less
# than t_eps: the FTO vanishes while the robot is still going around it, and the robot
# heads straight for the goal across where it was. With t_a = 80 s (>= t_eps) it passes
# the whole square:  protean run worlds/fig1.yaml --set fto.scripted.0.active_s=80
version: 1
name: fig1
description: "Figure 1: a square FTO across the way; t_a decides whether it is passed whole"
# The paper starts the robot at x = 0.1 m; the workspace begins 1 m before, so that its
# body (0.15 m behind its centre) is inside it.
workspace: {min_m: [-1, 0], max_m: [8, 8]}
robot: {start: {position_m: [0.1, 4], yaw_deg: 0}}
fto:
  source: scripted
  scripted:
    - {polygon_m: [[2, 2], [6, 2], [6, 6], [2, 6]], start_s: 0, active_s: 20}
mission: {waypoints_m: [[7.4, 4]], loop: false, laps: 1, stuck_timeout_s: 120}
