# The slip study's no-slip reference: the same runs as slip.yaml (paper_empty, case 1,
# 3 laps, 2 seeds, FTOs on and off) on the kinematic engine, the paper's idealised robot
# that does exactly what its limited command asks (no motors, no friction, no slip).
# The gap between these rows and slip.yaml's is what the wheels and the floor do.
#   build/bin/protean sweep worlds/sweeps/slip_reference.yaml --out runs/slip-reference
version: 1
scenario: ../paper_empty.yaml
seeds: 2
set:
  mission.laps: 3
  metrics.compare_with_fto_free: false
  physics.engine: kinematic
parameters:
  fto.enabled: [true, false]
