# expect: unknown_key_top.yaml:3:1: | sensr | did you mean 'sensor'
name: x
sensr:
  rate_hz: 20
version: 1
