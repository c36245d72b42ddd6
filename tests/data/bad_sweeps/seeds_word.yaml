# expect: seeds | a whole number
version: 1
scenario: ../../../worlds/paper_empty.yaml
seeds: many
parameters: {ground.friction: [0.8]}
