# expect: version | expected 1 | found 2
version: 2
scenario: ../../../worlds/paper_empty.yaml
parameters: {ground.friction: [0.8]}
