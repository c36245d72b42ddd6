# expect: value_refused.yaml:5:26 | ground.friction | run-000001
version: 1
scenario: ../../../worlds/paper_empty.yaml
parameters:
  ground.friction: [0.8, -1]
