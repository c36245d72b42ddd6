# expect: parameters | a map of key.path
version: 1
scenario: ../../../worlds/paper_empty.yaml
parameters: [ground.friction]
