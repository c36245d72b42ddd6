# expect: polygon_two_points.yaml:4:16: | obstacles[0].polygon_m | 3 to 10000
obstacles:
  - type: prism
    polygon_m: [[0, 0], [1, 0]]
version: 1
