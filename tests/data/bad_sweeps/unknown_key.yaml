# expect: paramters | did you mean 'parameters'
version: 1
scenario: ../../../worlds/paper_empty.yaml
paramters: {ground.friction: [0.8]}
