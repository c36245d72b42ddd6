# expect: four_wheels.urdf | robot.left_wheel_joint | rear_left_joint
robot: {urdf: assets/four_wheels.urdf}
version: 1
