# expect: rate_not_dividing.yaml:5:12: | sensor.rate_hz | divides physics.physics_hz
physics:
  physics_hz: 240
sensor:
  rate_hz: 7
version: 1
