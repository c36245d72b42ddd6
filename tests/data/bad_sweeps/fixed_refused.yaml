# expect: fixed_refused.yaml:4:19 | duration_s
version: 1
scenario: ../../../worlds/paper_empty.yaml
set: {duration_s: -5}
parameters: {ground.friction: [0.8]}
