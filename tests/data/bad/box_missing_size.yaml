# expect: box_missing_size.yaml:3:5: | obstacles[0].size_m | required
obstacles:
  - type: box
    position_m: [2, 2]
version: 1
