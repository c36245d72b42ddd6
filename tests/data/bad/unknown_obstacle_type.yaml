# expect: unknown_obstacle_type.yaml:3:11: | obstacles[0].type | one of: box, prism, mesh
obstacles:
  - type: sphere
    position_m: [2, 2]
version: 1
