# The paper's case study 5.1 (Curiac & Volosencu 2015) patrolled by a team: three
# identical robots spaced evenly along the square contour, each with its own FTO stream
# (docs/controllers.md, "Teams"). Kinematic engine, as the team study
# runs it (physics.engine=bullet runs it with physics).
version: 1
name: team_paper
description: "The paper's case study 5.1 patrolled by a team of 3 (spacing strategy), kinematic engine"
seed: 1

# The paper's 144 square metre workspace (section 5), open (no walls): the robot's
# footprint never leaves it. The avoider knows its border (workspace.fence, the default)
# and every FTO's dodge is placed to keep inside it (fto.dodge_room); docs/controllers.md,
# "The mission comes first".
workspace:
  min_m: [0, 0]
  max_m: [12, 12]

ground:
  friction: 0.8

# patrol_bot meets every physics tolerance at 120 Hz (tests/sim/shipped_robots_test.cpp),
# half the default step rate: Table 1's 40-lap runs take half the time. Its wheel loop is
# then designed at 1.44 Hz instead of 2.5 Hz (the fastest a slipping wheel allows at
# this step; docs/physics.md, "Motor gains").
physics:
  engine: kinematic  # the team study's engine; bullet runs the same team with physics
  physics_hz: 120

robot:
  urdf: robots/patrol_bot.urdf
  start:
    position_m: [1, 1]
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
  # The readings the paper leaves open (docs/controllers.md, "Readings the paper leaves
  # open"): the segment enters the field of view at the sensor's range (the default of
  # appear_distance_m), centred on the heading; the tie between its two equally near ends
  # is broken by the chaotic generator itself (so allies can recompute the side too);
  # the segment stays where it appeared in the world, like a real obstacle.
  placement: centred
  tie_rule: source
  frame: world

mission:
  waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]]
  loop: true
  laps: 5

team:
  size: 3           # spaced a third of the loop apart from robot.start
  strategy: spacing # cyclic with headway control (docs/controllers.md, Teams)

metrics:
  cross_section_point_m: [4, 1]
  cross_section_axis: x
