# expect: section_not_a_map.yaml:2:9: | sensor | a map
sensor: 72
version: 1
