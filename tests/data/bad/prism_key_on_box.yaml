# expect: prism_key_on_box.yaml:5:5: | obstacles[0].polygon_m | unknown key
obstacles:
  - type: box
    size_m: [1, 1, 1]
    polygon_m: [[0, 0], [1, 0], [0, 1]]
version: 1
