# expect: wrong_version.yaml:2:10: | version | [1, 1]
version: 2
