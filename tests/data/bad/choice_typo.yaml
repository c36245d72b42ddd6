# expect: choice_typo.yaml:3:11: | fto.source | did you mean 'cat_map'
fto:
  source: catmap
version: 1
