# expect: inf_value.yaml:4:14: | robot.start.yaw_deg | finite
robot:
  start:
    yaw_deg: .inf
version: 1
