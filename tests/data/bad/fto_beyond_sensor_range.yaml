# expect: fto_beyond_sensor_range.yaml:3:22: | fto.appear_distance_m | at most sensor.max_range_m
fto:
  appear_distance_m: 0.6
version: 1
