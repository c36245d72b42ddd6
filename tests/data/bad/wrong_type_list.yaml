# expect: wrong_type_list.yaml:3:10: | workspace.min_m | a list of 2 numbers
workspace:
  min_m: 3
version: 1
