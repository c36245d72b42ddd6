# expect: min_greater_than_max.yaml:3:16: | fto.t_a_range_s | min <= max
fto:
  t_a_range_s: [2.5, 0.3]
version: 1
