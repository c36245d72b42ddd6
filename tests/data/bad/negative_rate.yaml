# expect: negative_rate.yaml:3:15: | physics.physics_hz | found '-240'
physics:
  physics_hz: -240
version: 1
