# expect: fractional_integer.yaml:3:14: | sensor.ray_count | an integer
sensor:
  ray_count: 72.5
version: 1
