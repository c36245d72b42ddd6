# expect: robot.urdf | no_such_robot.urdf
robot: {urdf: assets/no_such_robot.urdf}
version: 1
