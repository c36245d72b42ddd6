# expect: missing_robot.yaml:3:9: | robot.urdf | an existing file
robot:
  urdf: robots/nope.urdf
version: 1
