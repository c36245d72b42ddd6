# expect: fto_seed_periodic.yaml:3:12: | fto.seed_xy | short periodic orbits | period 3
fto:
  seed_xy: [0.5, 0.5]
version: 1
