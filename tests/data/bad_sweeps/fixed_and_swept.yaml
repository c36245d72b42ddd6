# expect: fixed_and_swept.yaml:4: | set.fto.t_s_range_s | not also swept | parameters.fto
version: 1
scenario: ../../../worlds/paper_empty.yaml
set: {fto.t_s_range_s: [0, 7], mission.laps: 1}
parameters:
  fto: [{t_s_range_s: [2, 20]}, {t_s_range_s: [0, 10]}]
