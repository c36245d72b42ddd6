# expect: top_level_list.yaml:2:1: | a map of scenario keys
- name: x
- seed: 2
version: 1
