# The wheel-slip study: how floor friction changes the zig-zags FTOs ask for.
# 6 frictions x FTOs on/off x 2 seeds = 24 runs of 3 laps (about 25 s on 2 cores).
#   build/bin/protean sweep worlds/sweeps/slip.yaml --out runs/slip
# On a cluster: SWEEP=worlds/sweeps/slip.yaml OUT=runs/slip sbatch --array=1-4 tools/slurm/sweep.sbatch
version: 1
scenario: ../paper_empty.yaml
seeds: 2
set:
  mission.laps: 3
  metrics.compare_with_fto_free: false
parameters:
  ground.friction: [0.8, 0.3, 0.1, 0.05, 0.02, 0.01]
  fto.enabled: [true, false]
