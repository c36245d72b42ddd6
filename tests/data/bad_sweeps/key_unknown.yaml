# expect: fiction | run-000000
version: 1
scenario: ../../../worlds/paper_empty.yaml
parameters:
  ground.fiction: [0.8]
