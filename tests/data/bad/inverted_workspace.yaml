# expect: inverted_workspace.yaml:4:10: | workspace.max_m | above and right
workspace:
  min_m: [5, 5]
  max_m: [1, 1]
version: 1
