# expect: parameters.ground.friction | a list of one or more values
version: 1
scenario: ../../../worlds/paper_empty.yaml
parameters: {ground.friction: []}
