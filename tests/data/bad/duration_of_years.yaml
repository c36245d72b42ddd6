# expect: duration_of_years.yaml:2:13: | duration_s | 2592000
duration_s: 1e9
version: 1
