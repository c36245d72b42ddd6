# expect: syntax_error.yaml:4: | valid YAML
workspace:
  min_m: [0, 0
  max_m: [12, 12]
version: 1
