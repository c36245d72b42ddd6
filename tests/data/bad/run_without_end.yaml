# expect: run_without_end.yaml:4:9: | mission.laps | a run that ends
duration_s: 0
mission:
  laps: 0
version: 1
