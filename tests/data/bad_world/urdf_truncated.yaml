# expect: truncated.urdf | robot.urdf | a valid URDF robot
robot: {urdf: assets/truncated.urdf}
version: 1
