# The paper's case study 5.1 (paper_empty.yaml) driven by burger_bot, a robot with a
# TurtleBot3 Burger's dimensions and masses described in ROS conventions
# (robots/burger_bot.urdf: massless base_footprint root, wheel joints turned by
# rpy -1.5708 about x spinning about z, a box skid caster). Its wheels top out at
# 6.5 rad/s (0.21 m/s), so it patrols at 0.2 m/s; its laser sits 0.172 m up on the
# base's centre line. The wheel loops' gains are designed for its light wheels
# (docs/physics.md, "Motors"): the default patrol_bot gains would run away here.
version: 1
name: burger_bot
description: "Case study 5.1 with a TurtleBot3-Burger-sized robot from a ROS-style URDF"
seed: 1
workspace: {min_m: [0, 0], max_m: [12, 12]}  # the paper's, open, as paper_empty.yaml
ground: {friction: 0.8}
robot:
  urdf: robots/burger_bot.urdf
  start: {position_m: [1, 1], yaw_deg: 90}
sensor: {ray_count: 72, fov_deg: 360, min_range_m: 0.02, max_range_m: 0.5, rate_hz: 20,
         mount_position_m: [-0.032, 0, 0.172]}
controller: {avoider: tangent_bug, rate_hz: 20, cruise_speed_mps: 0.2}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [2, 20], t_a_range_s: [0.3, 2.5],
      placement: centred, tie_rule: source, frame: world}  # as paper_empty.yaml
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 1}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x}
