# expect: patch_missing_friction.yaml:4:7: | ground.patches[0].friction | required
ground:
  patches:
    - min_m: [0, 0]
      max_m: [1, 1]
version: 1
