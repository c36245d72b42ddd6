# expect: quoted_number.yaml:3:16: | sensor.max_range_m | a finite number
sensor:
  max_range_m: "0.5"
version: 1
