# expect: unknown_key_nested.yaml:3:3: | sensor.raycount | did you mean 'ray_count'
sensor:
  raycount: 10
version: 1
