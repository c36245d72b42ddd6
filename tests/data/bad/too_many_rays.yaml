# expect: too_many_rays.yaml:3:14: | sensor.ray_count | [1, 4096]
sensor:
  ray_count: 100000
version: 1
