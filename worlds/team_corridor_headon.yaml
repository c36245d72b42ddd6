# The ring corridor of team_corridor_ring.yaml (1.2 m wide round a 9.6 m x 9.6 m block)
# patrolled by two robots going opposite ways round it, so that they meet head-on twice a
# lap: the team's long form (team.robots) gives robot 1 its own start and its own order of
# the waypoints. Robots 0.31 m wide in 1.2 m: to pass, each goes round the other as round
# an obstacle, or the following guard holds one while the other goes by (docs/
# controllers.md, "Teams"). Kinematic engine (physics.engine=bullet runs the same team
# with physics).
version: 1
name: team_corridor_headon
description: "Two robots patrolling a 1.2 m ring corridor in opposite directions, meeting head-on twice a lap (the team long form), kinematic engine"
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
  size: 2
  strategy: cyclic
  robots:
    - {}  # robot 0: the scenario as written, up the left side first
    - start_position_m: [[11.4, 11.4]]  # the opposite corner, along the top side first:
      start_yaw_deg: 180                 # the other way round the ring
      waypoints_m: [[0.6, 11.4], [0.6, 0.6], [11.4, 0.6], [11.4, 11.4]]
