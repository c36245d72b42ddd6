# expect: one_wheel.urdf | robot.urdf | Two root links
robot: {urdf: assets/one_wheel.urdf}
version: 1
