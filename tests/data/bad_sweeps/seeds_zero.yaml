# expect: seeds | from 1 to 100000 | 0
version: 1
scenario: ../../../worlds/paper_empty.yaml
seeds: 0
parameters: {ground.friction: [0.8]}
