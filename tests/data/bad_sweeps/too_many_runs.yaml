# expect: at most 10 million runs
version: 1
scenario: ../../../worlds/paper_empty.yaml
seeds: 100000
parameters:
  ground.friction: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  controller.cruise_speed_mps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1]
