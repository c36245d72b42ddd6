# A ring corridor 1.2 m wide round a 9.6 m x 9.6 m block, walled outside, patrolled by a
# team of 3 along its middle (docs/controllers.md, "Teams"). Robots 0.31 m wide in 1.2 m:
# an FTO's dodge and a robot ahead both have little room. Kinematic engine
# (physics.engine=bullet runs the same team with physics).
version: 1
name: team_corridor_ring
description: "A 1.2 m wide ring corridor patrolled by a team of 3 (spacing), kinematic engine"
seed: 1

workspace:
  min_m: [0, 0]
  max_m: [12, 12]
  walls: true

obstacles:
  - {type: box, name: block, position_m: [6, 6], size_m: [9.6, 9.6, 0.5]}

physics:
  engine: kinematic  # the team study's engine; bullet runs the same team with physics
  physics_hz: 120

robot:
  urdf: robots/patrol_bot.urdf
  start:
    position_m: [0.6, 0.6]
    yaw_deg: 90

sensor:
  ray_count: 72
  fov_deg: 360
  min_range_m: 0.02
  max_range_m: 0.5
  rate_hz: 20

controller:
  avoider: tangent_bug
  rate_hz: 20
  cruise_speed_mps: 0.25

fto:
  enabled: true
  source: cat_map
  seed_xy: [0.18, 0.35]
  t_s_range_s: [2, 20]
  t_a_range_s: [0.3, 2.5]

mission:
  waypoints_m: [[0.6, 0.6], [0.6, 11.4], [11.4, 11.4], [11.4, 0.6]]
  loop: true
  laps: 3

team:
  size: 3
  strategy: spacing
