# expect: prism_self_crossing.yaml:4:16: | obstacles[0].polygon_m | a simple outline
obstacles:
  - type: prism
    polygon_m: [[0, 0], [1, 1], [1, 0], [0, 1]]
version: 1
