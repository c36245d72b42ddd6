# Icy patches: the left edge of the contour crosses a patch whose friction goes from dry
# (0.8) to ice (0.01), with the top patch at 0.05 and the wet corner at 0.2 as in the
# world; FTOs on and off, 3 seeds: 30 runs of 3 laps.
#   build/bin/protean sweep worlds/sweeps/icy_patches.yaml --out runs/icy
version: 1
scenario: ../slip_icy_patches.yaml
seeds: 3
set:
  mission.laps: 3
  metrics.compare_with_fto_free: false
parameters:
  ground.patches.0.friction: [0.8, 0.2, 0.05, 0.02, 0.01]
  fto.enabled: [true, false]
