# expect: syntax_error.yaml:6: | valid YAML
version: 1
scenario: ../../../worlds/paper_empty.yaml
parameters:
  ground.friction: [0.8, 0.3
fto.enabled: [true]
