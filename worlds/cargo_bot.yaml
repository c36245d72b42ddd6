# The paper's case study 5.1 (paper_empty.yaml) driven by cargo_bot, a 4 kg base
# 0.49 m wide and 0.60 m long (robots/cargo_bot.urdf, ROS conventions: massless
# base_footprint root, wheel joints turned by rpy +1.5708 about x spinning about -z).
# A body this size needs more room: the laser at its front sees 1.5 m (so FTOs appear
# 1.5 m ahead) and TangentBug keeps 0.6 m from obstacles.
version: 1
name: cargo_bot
description: "Case study 5.1 with a 4 kg, 0.5 m wide base from a ROS-style URDF"
seed: 1
workspace: {min_m: [0, 0], max_m: [12, 12]}  # the paper's, open, as paper_empty.yaml
ground: {friction: 0.8}
robot:
  urdf: robots/cargo_bot.urdf
  start: {position_m: [1, 1], yaw_deg: 90}
sensor: {ray_count: 72, fov_deg: 360, min_range_m: 0.02, max_range_m: 1.5, rate_hz: 20,
         mount_position_m: [0.25, 0, 0.22]}
controller:
  avoider: tangent_bug
  rate_hz: 20
  cruise_speed_mps: 0.25
  tangent_bug: {clearance_m: 0.6}
  bug: {clearance_m: 0.6}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [2, 20], t_a_range_s: [0.3, 2.5],
      placement: centred, tie_rule: source, frame: world}  # as paper_empty.yaml
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 1}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x}
