# expect: no_torque.urdf | robot.motor.torque_limit_nm
robot: {urdf: assets/no_torque.urdf}
version: 1
