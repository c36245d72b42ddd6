# expect: seed_outside_unit_square.yaml:3:13: | fto.seed_xy[0] | (0, 1)
fto:
  seed_xy: [1.2, 0.3]
version: 1
