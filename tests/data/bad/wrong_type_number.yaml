# expect: wrong_type_number.yaml:3:16: | sensor.max_range_m | found 'abc'
sensor:
  max_range_m: abc
version: 1
