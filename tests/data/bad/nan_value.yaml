# expect: nan_value.yaml:3:13: | ground.friction | finite
ground:
  friction: .nan
version: 1
