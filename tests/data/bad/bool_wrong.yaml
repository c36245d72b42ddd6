# expect: bool_wrong.yaml:3:12: | fto.enabled | true or false
fto:
  enabled: yes-please
version: 1
