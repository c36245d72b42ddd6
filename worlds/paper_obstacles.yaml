# The paper's case study, section 5.2: the same contour and FTOs as paper_empty.yaml,
# with real obstacles on and near the contour (the paper gives no positions; these are
# ours): a box on the left edge, a concave L on the top edge whose inside corner faces
# the robot, a rotated box beside the right edge, and a mesh block on the bottom edge.
# (Traps such as a U whose pocket faces the robot are in worlds/traps/.)
version: 1
name: paper_obstacles
description: "Case study 5.2: square patrol contour with real obstacles, case-1 FTOs"
seed: 1
workspace: {min_m: [0, 0], max_m: [12, 12]}  # the paper's, open, as paper_empty.yaml
ground: {friction: 0.8}
physics: {physics_hz: 120}  # as paper_empty.yaml
robot:
  urdf: robots/patrol_bot.urdf
  start: {position_m: [1, 1], yaw_deg: 90}
obstacles:
  - {type: box, name: crate, position_m: [1, 6], size_m: [0.6, 0.6, 0.5]}
  - type: prism
    name: l_corner
    position_m: [6.6, 11.3]
    yaw_deg: 180
    polygon_m: [[0, 0], [0.8, 0], [0.8, 0.3], [0.3, 0.3], [0.3, 0.8], [0, 0.8]]
    height_m: 0.5
  - {type: box, name: pillar, position_m: [11.25, 5], yaw_deg: 30, size_m: [0.5, 0.4, 0.6]}
  - {type: mesh, name: block, file: meshes/unit_cube.obj, position_m: [7.8, 0.7], scale: 0.5}
sensor: {ray_count: 72, fov_deg: 360, min_range_m: 0.02, max_range_m: 0.5, rate_hz: 20}
controller: {avoider: tangent_bug, rate_hz: 20, cruise_speed_mps: 0.25}
fto: {enabled: true, source: cat_map, seed_xy: [0.18, 0.35], t_s_range_s: [2, 20], t_a_range_s: [0.3, 2.5],
      placement: centred, tie_rule: source, frame: world}  # as paper_empty.yaml
mission: {waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]], loop: true, laps: 1}
metrics: {cross_section_point_m: [4, 1], cross_section_axis: x}
