# expect: scenario | no such file
version: 1
scenario: nowhere.yaml
parameters: {ground.friction: [0.8]}
