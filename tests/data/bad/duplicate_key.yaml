# expect: duplicate_key.yaml:4:3: | sensor.ray_count | twice
sensor:
  ray_count: 10
  ray_count: 20
version: 1
